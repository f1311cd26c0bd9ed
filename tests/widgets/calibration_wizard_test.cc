// The calibration wizard, driven through every page on the simulated head of the calibration
// scenario with a reduced plan (two zooms, ten stations, a six-step sweep): the live views show
// the corners found, the coverage grows with every view, the results page shows an RMS per zoom
// and charts with points, Save writes camera files that read back, and Apply hands over the left
// camera, which the main window's scenario then restarts on (the engine's camera, named in the
// status bar by the file it was saved as). A bad board spec says what is wrong and blocks Next;
// closing the wizard during the capture or the calibration is clean. Waits by signals, never by
// time.
#include <QSignalSpy>
#include <QTemporaryDir>

#include <algorithm>
#include <cstdlib>
#include <memory>

#include <QMenuBar>
#include <QSettings>
#include <QTimer>

#include "app/gui/main_window.h"
#include "core/geometry/camera_io.h"
#include "core/geometry/kinematics_io.h"
#include "core/pipeline/sim_session.h"
#include "core/sim/sim_calibration_capture.h"
#include "core/sim/stereo_rig.h"
#include "tests/widgets/qtest_support.h"
#include "widgets/calibration_capture_page.h"
#include "widgets/calibration_results.h"
#include "widgets/calibration_wizard.h"

namespace ag {
namespace {

// The simulated head and board of resources/scenarios/calibration.json.
struct SimSource {
  SimSource()
      : world(sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/calibration.json"),
              std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png"),
        capture(world, sim::InitialJoints(world, sim::ScenarioKinematics(world.GetScenario()))) {}
  CalibrationWizardOptions Options() const {
    CalibrationWizardOptions o;
    o.board = QString::fromStdString(world.GetScenario().calibration_board->board);
    o.source = "calibration.json";
    o.automatic = true;
    o.can_move = true;
    return o;
  }
  sim::World world;
  sim::SimCalibrationCapture capture;
};

// For the docs' screenshots (AG_SCREENSHOT_DIR) four zooms, so that the charts show a model;
// else two, to keep the test short.
bool Screenshots() { return std::getenv("AG_SCREENSHOT_DIR") != nullptr; }
int ZoomCount() { return Screenshots() ? 4 : 2; }

void ReducePlan(CalibrationWizard& wizard) {
  wizard.Board()->ZoomsEdit()->setText(Screenshots() ? "1, 1.58, 2.51, 3.98" : "1, 2");
  // Near stations overflow the narrow zooms and far ones are too small at the wide ones: the
  // screenshots' plan takes every station.
  wizard.Board()->StationsEdit()->setText(Screenshots() ? "all" : "0-9");
  wizard.Board()->SweepStepsBox()->setValue(6);
  // The kinematic calibration at the scenario's three head-motion stations.
  wizard.Board()->MovesEdit()->setText("0, 5, 6");
}
int MoveStations() { return 3; }
// The kinematic check's zooms (calib::KinematicCheckZooms of the plan's): 1.41x for 1, 2; 1.26x,
// 1.99x and 3.16x for the screenshots' four zooms.
int CheckZooms() { return Screenshots() ? 3 : 1; }

// Pixels of the corner overlay's green (the board and the scene are grey) in a widget's picture.
int OverlayPixels(QWidget* w) {
  const QImage image = w->grab().toImage();
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      n += c.green() > 170 && c.red() < 90 && c.blue() < 150;
    }
  return n;
}

void Shot(QWidget* w, const char* name) {
  // For the docs: AG_SCREENSHOT_DIR=DIR saves every page as a user sees it.
  if (const char* dir = std::getenv("AG_SCREENSHOT_DIR")) {
    QCoreApplication::processEvents();  // the layouts the last changes asked for, as a user sees
    QVERIFY(w->grab().save(QString(dir) + "/calibration_wizard_" + name + ".png"));
  }
}

}  // namespace

class CalibrationWizardTest : public QObject {
  Q_OBJECT

 private slots:
  void ParsesStationsAndZooms() {
    QCOMPARE(ParseStationList("all", 3), (std::vector<int>{0, 1, 2}));
    QCOMPARE(ParseStationList("0-3, 7", 10), (std::vector<int>{0, 1, 2, 3, 7}));
    QVERIFY_EXCEPTION_THROWN(ParseStationList("3-1", 10), std::invalid_argument);
    QVERIFY_EXCEPTION_THROWN(ParseStationList("10", 10), std::invalid_argument);
    QVERIFY_EXCEPTION_THROWN(ParseStationList("1,1", 10), std::invalid_argument);
    QVERIFY_EXCEPTION_THROWN(ParseStationList("1.5", 10), std::invalid_argument);
    QCOMPARE(ParseZoomList("1, 2,4"), (std::vector<double>{1, 2, 4}));
    QVERIFY_EXCEPTION_THROWN(ParseZoomList("2,1"), std::invalid_argument);
    QVERIFY_EXCEPTION_THROWN(ParseZoomList("1,,2"), std::invalid_argument);
    WizardPlan plan;
    plan.zooms = {1, 2};
    plan.stations = {4, 0};
    plan.sweep_station = 0;
    plan.sweep_steps = 3;
    const std::vector<CaptureStep> steps = PlanSteps(plan);
    QCOMPARE(steps.size(), std::size_t(2 + 2 + 3));
    QCOMPARE(steps[0].station, 4);
    QCOMPARE(steps[4].kind, CaptureStep::Kind::kSweep);
    QCOMPARE(steps[6].zoom, 2.0);
    // The head's moves at a head-motion station, then its check at new joint states and zooms.
    plan.sweep_station = -1;
    plan.move_stations = {0};
    plan.moves_per_station = 3;
    plan.check_zooms = {1.41, 1.8};
    plan.checks_per_zoom = 2;
    const std::vector<CaptureStep> moves = PlanSteps(plan);
    QCOMPARE(moves.size(), std::size_t(2 + 2 + 3 + 2 * 2));
    QCOMPARE(moves[4].kind, CaptureStep::Kind::kMove);
    QCOMPARE(moves[7].kind, CaptureStep::Kind::kCheck);
    QCOMPARE(moves[7].zoom, 1.41);
    QCOMPARE(moves[10].zoom, 1.8);
    QCOMPARE(moves[10].zoom_index, 1);
  }

  void BadBoardSpecShowsAnErrorAndBlocksNext() {
    SimSource source;
    CalibrationWizard wizard(source.capture, source.Options());
    wizard.show();
    QVERIFY(QTest::qWaitForWindowExposed(&wizard));
    QAbstractButton* next = wizard.button(QWizard::NextButton);
    QVERIFY(next->isEnabled());
    QVERIFY(wizard.Board()->ErrorText().isEmpty());
    wizard.Board()->BoardEdit()->setText("charuco:11x8:0.045:0.05:4X4_50");
    QVERIFY(!next->isEnabled());
    QVERIFY2(wizard.Board()->ErrorText().contains("marker side"),
             qPrintable(wizard.Board()->ErrorText()));
    wizard.Board()->BoardEdit()->setText("chessboard:9x");
    QVERIFY(!next->isEnabled());
    QVERIFY(!wizard.Board()->ErrorText().isEmpty());
    wizard.Board()->BoardEdit()->setText("chessboard:9x6:0.025");
    QVERIFY(next->isEnabled());
    wizard.Board()->ZoomsEdit()->setText("2, 1");
    QVERIFY(!next->isEnabled());
    QVERIFY(wizard.Board()->ErrorText().contains("increasing"));
    wizard.Board()->ZoomsEdit()->setText("1, 2");
    wizard.Board()->StationsEdit()->setText("0-99");
    QVERIFY(!next->isEnabled());
    wizard.Board()->StationsEdit()->setText("0-3");
    QVERIFY(next->isEnabled());
    wizard.Board()->MovesEdit()->setText("0, 0");
    QVERIFY(!next->isEnabled());
    QVERIFY2(wizard.Board()->ErrorText().contains("Head-motion"),
             qPrintable(wizard.Board()->ErrorText()));
    wizard.Board()->MovesEdit()->setText("none");
    QVERIFY(next->isEnabled());
  }

  void AFixedLensOffersOneTimesOnly() {
    SimSource source;
    CalibrationWizardOptions options = source.Options();
    options.zooms = "1";
    options.zoom_max = 1.0;
    options.can_move = false;
    CalibrationWizard wizard(source.capture, options);
    QCOMPARE(wizard.Board()->ZoomsEdit()->text(), QString("1"));
    QVERIFY(!wizard.Board()->MovesEdit()->isEnabled());
    QCOMPARE(wizard.Board()->MovesEdit()->text(), QString("none"));
    wizard.Board()->ZoomsEdit()->setText("1, 2");
    QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());
    QVERIFY2(wizard.Board()->ErrorText().contains("1x only"),
             qPrintable(wizard.Board()->ErrorText()));
  }

  void DrivesEveryPage() {
    SimSource source;
    CalibrationWizard wizard(source.capture, source.Options());
    wizard.show();
    QVERIFY(QTest::qWaitForWindowExposed(&wizard));
    ReducePlan(wizard);
    Shot(&wizard, "board");
    CalibrationCapturePage* capture = wizard.Capture();
    // Coverage at 1x after each view taken there.
    std::vector<calib::Coverage> at_1x;
    connect(capture, &CalibrationCapturePage::viewTaken, this, [&](int zoom_index) {
      if (zoom_index == 0) at_1x.push_back(wizard.Views().CoverageAt(0, 0));
    });
    QSignalSpy done(capture, &CalibrationCapturePage::captureDone);
    QSignalSpy finished(&wizard, &CalibrationWizard::calibrationFinished);
    QSignalSpy frames(capture, &CalibrationCapturePage::frameShown);
    std::vector<double> detect_ms;
    connect(capture, &CalibrationCapturePage::frameShown, this,
            [&] { detect_ms.push_back(capture->LastDetectMs()); });
    wizard.next();
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::kCapturePage));
    QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());
    QCOMPARE(capture->StepCount(), ZoomCount() * (Screenshots() ? 38 : 10) + 6 +
                                       (45 + 4 * CheckZooms()) * MoveStations());
    // The first frames: the board at station 0, its corners drawn on both views.
    while (frames.count() < 2 || capture->LeftView()->Overlay().board_corners_px.empty())
      QVERIFY(frames.wait(20000));
    QVERIFY(capture->LeftView()->Overlay().board_found);
    QVERIFY(capture->LeftView()->Overlay().board_corners_px.size() >= 6);
    QVERIFY2(OverlayPixels(capture->LeftView()) > 50, "no corners drawn on the left view");
    QVERIFY(OverlayPixels(capture->RightView()) > 50);
    while (at_1x.size() < 5 && done.isEmpty()) QVERIFY(frames.wait(20000));
    Shot(&wizard, "capture");
    if (done.isEmpty()) QVERIFY(done.wait(120000));
    QVERIFY(capture->Done());
    QCOMPARE(capture->Progress()->value(), capture->StepCount());
    // Every view taken at 1x added to the coverage; the first board pose alone covers no range.
    QVERIFY(at_1x.size() >= 8);
    for (std::size_t i = 0; i < at_1x.size(); ++i) QCOMPARE(at_1x[i].views, int(i) + 1);
    const auto sum = [](const calib::Coverage& c) { return c.x + c.y + c.size + c.skew; };
    QVERIFY(sum(at_1x.back()) > sum(at_1x.front()) + 0.5);
    QCOMPARE(capture->Bars()->Shown().views, wizard.Views().ViewCount(0, ZoomCount() - 1));
    QVERIFY(capture->LastDetectMs() > 0);
    // Reported, not tested (speed belongs in benchmarks): DetectBoard on both 320x240 images.
    std::sort(detect_ms.begin(), detect_ms.end());
    qInfo("DetectBoard, both images: median %.1f ms, max %.1f ms over %d frames",
          detect_ms[detect_ms.size() / 2], detect_ms.back(), int(detect_ms.size()));
    QVERIFY(wizard.button(QWizard::NextButton)->isEnabled());

    wizard.next();
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::kCentrePage));
    if (finished.isEmpty()) QVERIFY(finished.wait(120000));
    QVERIFY2(finished.first().first().toBool(), qPrintable(wizard.Problems().join("\n")));
    ZoomCentrePage* centre = wizard.Centre();
    QVERIFY(centre->CentreShown());
    QVERIFY(centre->OrbitPoints() > 4 * 3);
    QVERIFY(centre->ResidualPoints() >= 4);
    QVERIFY2(centre->StatusText().contains("Zoom centre"), qPrintable(centre->StatusText()));
    Shot(&wizard, "centre");

    wizard.next();
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::kResultsPage));
    CalibrationResultsPage* results = wizard.Results();
    QCOMPARE(results->RmsTable()->rowCount(), ZoomCount());
    for (int row = 0; row < ZoomCount(); ++row)
      for (int column : {2, 5}) {
        bool ok = false;
        const double rms = results->RmsTable()->item(row, column)->text().toDouble(&ok);
        QVERIFY2(ok && rms > 0 && rms < 1.0,
                 qPrintable(results->RmsTable()->item(row, column)->text()));
      }
    QCOMPARE(results->FocalPoints(), 2 * ZoomCount());
    QCOMPARE(results->K1Points(), ZoomCount());
    QCOMPARE(results->ResidualPoints(), 2 * ZoomCount());
    QVERIFY2(results->StereoText().contains("baseline 0.3"), qPrintable(results->StereoText()));
    // The head kinematics from the three head-motion stations: every joint state's view kept (the
    // board fixated, all 45 in view at each), fitted within the RMS bound, near the true mounts.
    QVERIFY2(results->StereoText().contains("Head kinematics"), qPrintable(results->StereoText()));
    QCOMPARE(wizard.Views().MoveCount(), 45 * MoveStations());
    QVERIFY(wizard.Outcome()->kinematics.has_value());
    // Checked at new joint states and zooms: every check view kept, and the epipolar error with
    // the extrinsics recomputed from the joints within the bound the wizard refuses above.
    QCOMPARE(wizard.Views().CheckCount(), 4 * CheckZooms() * MoveStations());
    QCOMPARE(int(wizard.Outcome()->kinematics->zoom_checks.size()), CheckZooms());
    for (const calib::ZoomCheckResult& z : wizard.Outcome()->kinematics->zoom_checks) {
      qInfo("kinematic check at %.3gx: %d pairs, epipolar %.3f px", z.zoom, z.check.pairs,
            z.check.epipolar_rms_px);
      QCOMPARE(z.check.pairs, 4 * MoveStations());
      QVERIFY2(calib::ZoomCheckPasses(z, 1.0, 1.0), qPrintable(QString::number(z.check.epipolar_rms_px)));
    }
    QVERIFY2(results->StereoText().contains("new joint states"), qPrintable(results->StereoText()));
    QVERIFY(wizard.Outcome()->kinematics->result.rms_px < 1.0);
    for (Eye eye : {Eye::kLeft, Eye::kRight}) {
      const calib::MountError e = calib::CameraMountError(
          wizard.Outcome()->kinematics->result.geometry, source.capture.TrueGeometry(), eye);
      qInfo("mount error: %.3f deg, %.2f mm", e.rotation_deg, 1000 * e.translation_m);
      // The targets, 0.1 deg and 1 mm: measured 0.034 deg and 0.72 mm (the cameras from
      // this reduced plan: 10 stations at 1x and 2x).
      QVERIFY2(e.rotation_deg < 0.1, qPrintable(QString::number(e.rotation_deg)));
      QVERIFY2(e.translation_m < 1e-3, qPrintable(QString::number(e.translation_m)));
    }
    QVERIFY(results->SaveButton()->isEnabled());
    Shot(&wizard, "results");

    QTemporaryDir dir;
    results->RosBox()->setChecked(true);
    QVERIFY2(results->SaveInto(dir.path()), qPrintable(results->SaveStatus()));
    const ZoomCameraModel saved = ReadZoomCameraYaml(dir.filePath("left_camera.yml").toStdString());
    const ZoomCameraModel& got = wizard.Outcome()->cameras[0]->zoom.model;
    QCOMPARE(saved.zoom_centre_x, got.zoom_centre_x);
    QCOMPARE(saved.fx_slope_px, got.fx_slope_px);
    // Against the simulator's true camera: within 2 px of its zoom centre (measured ~0.5 px).
    QVERIFY(std::hypot(saved.zoom_centre_x - source.capture.TrueCamera().zoom_centre_x,
                       saved.zoom_centre_y - source.capture.TrueCamera().zoom_centre_y) < 2.0);
    QVERIFY(QFile::exists(dir.filePath("right_camera.yml")));
    const HeadGeometry head = ReadHeadGeometryYaml(dir.filePath("head_kinematics.yml").toStdString());
    QCOMPARE(head.baseline_m, wizard.Outcome()->kinematics->result.geometry.baseline_m);
    QVERIFY(QFile::exists(dir.filePath("left_zoom1.00.yaml")));
    QCOMPARE(wizard.SavedLeftCameraPath(), QDir(dir.path()).absoluteFilePath("left_camera.yml"));

    // Apply: the main window's scenario restarts with the engine on the left camera's model (the
    // simulator keeps the scenario's camera), and the status bar names the file it was saved as.
    QTemporaryDir settings_dir;
    QSettings settings(settings_dir.filePath("ag.ini"), QSettings::IniFormat);
    LanguageManager languages;
    MainWindow window(AG_RESOURCE_DIR, &languages, &settings);
    window.OpenScenario(QString(AG_RESOURCE_DIR) + "/scenarios/look_at_cup_offset_head.json",
                        false);
    QTRY_VERIFY_WITH_TIMEOUT(
        window.Controller()->CurrentSession() && !window.Controller()->Loading(), 30000);
    window.FollowWizard(&wizard);
    auto sim = [&] { return dynamic_cast<SimSession*>(window.Controller()->CurrentSession()); };
    QVERIFY(sim()->Camera().zoom_centre_x != got.zoom_centre_x);
    QSignalSpy opened(window.Controller(), &SessionController::sessionOpened);
    QSignalSpy applied(&wizard, &CalibrationWizard::cameraApplied);
    QTest::mouseClick(results->ApplyButton(), Qt::LeftButton);
    QCOMPARE(applied.count(), 1);
    QVERIFY(opened.wait(30000));
    QCOMPARE(sim()->Camera().zoom_centre_x, got.zoom_centre_x);
    QCOMPARE(sim()->Camera().fx_slope_px, got.fx_slope_px);
    QVERIFY(sim()->TrueCamera().zoom_centre_x != got.zoom_centre_x);
    QVERIFY2(window.CalibrationStatusText().startsWith("camera: " + wizard.SavedLeftCameraPath()),
             qPrintable(window.CalibrationStatusText()));
    QCOMPARE(window.AppliedCamera()->zoom_centre_x, got.zoom_centre_x);
  }

  void TheMainWindowOpensItFromTheFileMenu() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("ag.ini"), QSettings::IniFormat);
    LanguageManager languages;
    MainWindow window(AG_RESOURCE_DIR, &languages, &settings);
    QAction* action = window.CalibrateAction();
    QVERIFY(window.menuBar()->actions().first()->menu()->actions().contains(action));
    QString board;
    QTimer::singleShot(0, &window, [&] {
      auto* wizard = qobject_cast<CalibrationWizard*>(QApplication::activeModalWidget());
      if (!wizard) return;
      board = wizard->Board()->BoardEdit()->text();
      wizard->reject();
    });
    action->trigger();  // returns when the wizard is closed
    QCOMPARE(board, QString("charuco:11x8:0.045:0.034:4X4_50"));  // the scenario's board
    QVERIFY(languages.SetLanguage("de"));
    QCoreApplication::processEvents();  // LanguageChange is posted to the window
    QCOMPARE(action->text(), QString("Kameras kalibrieren..."));
    QVERIFY(languages.SetLanguage("en"));
  }

  void ALiveHeadIsCalibratedOnItsOwnDevices() {
    // A head file with emulated servos and lens (in this process, through the real drivers) and
    // OpenCV's real chessboard pairs as its cameras (image sequences, 5 rounds of the 13 pairs).
    QTemporaryDir dir;
    const QString data = QString(AG_TEST_DATA_DIR) + "/stereo_calibration/";
    const QStringList names = QDir(data).entryList({"left*.jpg"}, QDir::Files, QDir::Name);
    QCOMPARE(names.size(), 13);
    for (int i = 0; i < 5 * names.size(); ++i) {
      const QString left = names[i % names.size()];
      const QString n = QString("%1").arg(i, 3, 10, QChar('0'));
      QVERIFY(QFile::copy(data + left, dir.filePath("left_" + n + ".jpg")));
      QVERIFY(QFile::copy(data + QString(left).replace("left", "right"),
                          dir.filePath("right_" + n + ".jpg")));
    }
    QFile head(dir.filePath("head.yml"));
    QVERIFY(head.open(QIODevice::WriteOnly));
    head.write(QString("%YAML:1.0\n---\nname: \"bench head\"\nmotors:\n  driver: dynamixel\n"
                       "  port: \"emulated\"\n"
                       "  pan: { id: 1, direction: 1, offset_deg: 0.0 }\n"
                       "  tilt: { id: 2, direction: 1, offset_deg: 0.0 }\n"
                       "  left_vergence: { id: 3, direction: 1, offset_deg: 0.0 }\n"
                       "  right_vergence: { id: 4, direction: 1, offset_deg: 0.0 }\n"
                       "zoom:\n  driver: visca\n  port: \"emulated\"\ncameras:\n"
                       "  left: { device: \"%1\" }\n  right: { device: \"%2\" }\n")
                   .arg(dir.filePath("left_%03d.jpg"), dir.filePath("right_%03d.jpg"))
                   .toUtf8());
    head.close();
    QSettings settings(dir.filePath("ag.ini"), QSettings::IniFormat);
    LanguageManager languages;
    MainWindow window(AG_RESOURCE_DIR, &languages, &settings);
    QSignalSpy opened(window.Controller(), &SessionController::sessionOpened);
    window.OpenHead(dir.filePath("head.yml"), false);
    QVERIFY(opened.wait(30000));
    QString source;
    bool can_apply = true;
    int corners = 0;
    QString moves, stopped;
    QTimer::singleShot(0, &window, [&] {
      auto* wizard = qobject_cast<CalibrationWizard*>(QApplication::activeModalWidget());
      if (!wizard) return;
      source = wizard->Options().source;
      can_apply = wizard->Options().can_apply;
      QSignalSpy frames(wizard->Capture(), &CalibrationCapturePage::frameShown);
      wizard->next();
      while (frames.count() < 20 &&
             wizard->Capture()->LeftView()->Overlay().board_corners_px.empty())
        if (!frames.wait(20000)) break;
      corners = static_cast<int>(wizard->Capture()->LeftView()->Overlay().board_corners_px.size());
      Shot(wizard, "live");
      moves = wizard->Board()->MovesEdit()->text();
      // The sequence's 65 frames run out (the live view grabs on): the capture stops, saying why.
      while (!wizard->Capture()->InstructionText().contains("The capture stopped"))
        if (!frames.wait(20000)) break;
      stopped = wizard->Capture()->InstructionText();
      wizard->reject();
    });
    window.CalibrateAction()->trigger();  // returns when the wizard is closed
    QVERIFY2(source.contains("live head bench head"), qPrintable(source));
    QVERIFY2(source.contains("VISCA zoom"), qPrintable(source));
    QVERIFY(!can_apply);  // the head's files are named in its head file
    QCOMPARE(corners, 54);  // 9x6: the whole board found in a real image, through the live head
    QCOMPARE(moves, QString("0, 1, 2"));  // the head has motors: the kinematic calibration
    QVERIFY2(stopped.contains("stream ended"), qPrintable(stopped));
    // The head's session opens again once the wizard has let go of the devices.
    QVERIFY(opened.count() >= 2 || opened.wait(30000));
    QVERIFY(window.Controller()->CurrentSession() != nullptr);
  }

  void ClosingDuringTheCaptureIsClean() {
    SimSource source;
    auto wizard = std::make_unique<CalibrationWizard>(source.capture, source.Options());
    wizard->show();
    ReducePlan(*wizard.get());
    QSignalSpy taken(wizard->Capture(), &CalibrationCapturePage::viewTaken);
    wizard->next();
    QVERIFY(taken.wait(20000));
    // A frame is in flight on the capture thread (the next one is asked for at once).
    wizard->reject();
    wizard.reset();  // waits for that grab, drops its delivery
    QCoreApplication::processEvents();
  }

  void ClosingDuringTheCalibrationIsClean() {
    SimSource source;
    auto wizard = std::make_unique<CalibrationWizard>(source.capture, source.Options());
    wizard->show();
    ReducePlan(*wizard.get());
    QSignalSpy done(wizard->Capture(), &CalibrationCapturePage::captureDone);
    wizard->next();
    QVERIFY(done.wait(60000));
    int delivered = 0;
    connect(wizard.get(), &CalibrationWizard::calibrationFinished, this, [&] { ++delivered; });
    // Start again and close at once: no event is processed in between, so the job is running.
    wizard->StartCalibration();
    QVERIFY(wizard->CalibrationRunning());
    wizard->reject();
    wizard.reset();      // does not wait for the calibration
    JoinDetachedJobs();  // the job ends by itself, delivering to nobody
    QCoreApplication::processEvents();
    QCOMPARE(delivered, 0);
  }
};

}  // namespace ag

AG_QTEST_MAIN(ag::CalibrationWizardTest)
#include "calibration_wizard_test.moc"
