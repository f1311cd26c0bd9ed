// The device dialog, used as an engineer bringing up a head would: the servo emulator's and the
// zoom camera emulator's pseudo-terminals listed beside the machine's ports, the servos pinged,
// the zoom moved and back, a frame grabbed from a video file; a port that is not there named.
// Waits for each test's result by its signal (testFinished), never by time.
#include <QSignalSpy>

#include <cstdlib>

#include "core/dynamixel/servo_emulator.h"
#include "core/serial/pty_device.h"
#include "core/util/clock.h"
#include "core/visca/visca_emulator.h"
#include "tests/widgets/qtest_support.h"
#include "widgets/device_dialog.h"

namespace ag {

class DeviceDialogTest : public QObject {
  Q_OBJECT

 private:
  // Clicks and waits for the result (a test is bounded by its own timeouts, ~10 s at most).
  static QList<QVariant> ClickAndWait(DeviceDialog& dialog, QPushButton* button) {
    QSignalSpy finished(&dialog, &DeviceDialog::testFinished);
    QTest::mouseClick(button, Qt::LeftButton);
    if (finished.isEmpty()) finished.wait(30000);
    return finished.isEmpty() ? QList<QVariant>{} : finished.takeFirst();
  }

 private slots:
  void PingsServosAndMovesTheZoomOnEmulators() {
    PtyDevice servo_link, camera_link;
    RealTimeClock clock;
    dxl::ServoEmulator servos({1, 2, 3, 4}, &clock);
    servos.Start(&servo_link);
    ViscaEmulator camera(camera_link, &clock);
    camera.Start();
    const QString servo_port = QString::fromStdString(servo_link.SlavePath());
    const QString camera_port = QString::fromStdString(camera_link.SlavePath());
    DeviceDialog dialog({servo_port, camera_port});
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    QVERIFY(!dialog.Ports()->findItems(servo_port, Qt::MatchExactly).isEmpty());
    QVERIFY(!dialog.PingButton()->isEnabled());  // no port chosen yet
    dialog.Ports()->setCurrentItem(dialog.Ports()->findItems(servo_port, Qt::MatchExactly)[0]);
    QCOMPARE(dialog.PortEdit()->text(), servo_port);
    QList<QVariant> r = ClickAndWait(dialog, dialog.PingButton());
    QVERIFY2(!r.isEmpty() && r[0].toBool(), qPrintable(dialog.ResultText()));
    QVERIFY(r[1].toString().contains("4 of 4 servos answered"));
    QVERIFY(dialog.ResultText().contains("servo 3: XM430-W350 (model 1020)"));

    dialog.Ports()->setCurrentItem(dialog.Ports()->findItems(camera_port, Qt::MatchExactly)[0]);
    QCOMPARE(dialog.ZoomBaudBox()->currentData().toInt(), 9600);
    r = ClickAndWait(dialog, dialog.ZoomButton());
    QVERIFY2(!r.isEmpty() && r[0].toBool(), qPrintable(dialog.ResultText()));
    QVERIFY(r[1].toString().contains("zoomed 1.00x -> 2.0x"));
    // For the docs: AG_SCREENSHOT_DIR=DIR saves the dialog as a user sees it after both tests.
    if (const char* dir = std::getenv("AG_SCREENSHOT_DIR"))
      QVERIFY(dialog.grab().save(QString(dir) + "/device_dialog.png"));
    servos.Stop();
  }

  void GrabsAFrameAndNamesWhatIsMissing() {
    DeviceDialog dialog;
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    dialog.CameraEdit()->setText(QString(AG_TEST_DATA_DIR) + "/video/vtest_384x288.avi");
    QList<QVariant> r = ClickAndWait(dialog, dialog.GrabButton());
    QVERIFY2(!r.isEmpty() && r[0].toBool(), qPrintable(dialog.ResultText()));
    QVERIFY(r[1].toString().contains("384x288"));
    dialog.PortEdit()->setText("/dev/ttyUSB_not_here");
    r = ClickAndWait(dialog, dialog.PingButton());
    QVERIFY(!r.isEmpty() && !r[0].toBool());
    QVERIFY2(r[1].toString().contains("/dev/ttyUSB_not_here"), qPrintable(r[1].toString()));
    QVERIFY(dialog.ResultText().contains("FAILED"));
  }
};

}  // namespace ag

AG_QTEST_MAIN(ag::DeviceDialogTest)
#include "device_dialog_test.moc"
