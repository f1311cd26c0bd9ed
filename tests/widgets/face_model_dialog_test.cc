// The manual face-model dialog, driven like an operator: a frozen simulator frame (look_at_cup,
// zoom 3), the six features clicked in the left image at the simulator's true positions, each one
// stereo-matched at once near its true right-image position, a point dragged and put back, and the
// model saved and loaded again. Saving before all six are placed says so.
#include <QTemporaryDir>

#include "core/vision/face_model.h"
#include "tests/support/sim_face_scene.h"
#include "tests/widgets/qtest_support.h"
#include "widgets/face_model_dialog.h"

namespace ag {

class FaceModelDialogTest : public QObject {
  Q_OBJECT

 private slots:
  void ClickDragAndSave() {
    testing::SimFaceScene scene("look_at_cup.json", 3.0);
    const testing::SimFaceScene::Frame f = scene.At(0);
    FaceModelDialog dialog(f.images.left, f.images.right, f.cameras);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    FeaturePickView* view = dialog.LeftView();
    std::array<Eigen::Vector2d, kNumFaceFeatures> truth_right;
    for (int i = 0; i < kNumFaceFeatures; ++i) {
      const Eigen::Vector3d p =
          f.state.person.world_from_head * scene.World().Person().Features()[i];
      const Eigen::Vector2d l = *f.cameras.Project(Eye::kLeft, p);
      truth_right[i] = *f.cameras.Project(Eye::kRight, p);
      QCOMPARE(dialog.Current(), i);  // the dialog moves on to the next missing feature
      QTest::mouseClick(view, Qt::LeftButton, {}, view->ToWidget(QPointF(l.x(), l.y())).toPoint());
      QVERIFY(dialog.Match(i).has_value());
    }
    // With all six placed (the eye corners' masks need both corners of an eye): a click lands
    // within half a view pixel (a quarter image pixel at 2x) of the truth, and every stereo match
    // shown lies within 2 px of the true right position (measured at most ~1 px).
    for (int i = 0; i < kNumFaceFeatures; ++i) {
      QVERIFY2(dialog.Match(i)->right_ncc > 0.5, FaceFeatureName(i));
      QVERIFY2((dialog.Match(i)->right_px - truth_right[i]).norm() < 2.0, FaceFeatureName(i));
    }
    // AG_SCREENSHOT=FILE.png keeps a picture of the dialog for the docs.
    if (const char* shot = std::getenv("AG_SCREENSHOT")) dialog.grab().save(shot);
    // Drag the first point 5 image px right, then back.
    const Eigen::Vector2d first = dialog.Match(0)->left_px;
    const QPoint at = view->ToWidget(QPointF(first.x(), first.y())).toPoint();
    QTest::mousePress(view, Qt::LeftButton, {}, at);
    QMouseEvent move(QEvent::MouseMove, at + QPoint(10, 0), Qt::LeftButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(view, &move);
    QTest::mouseRelease(view, Qt::LeftButton, {}, at + QPoint(10, 0));
    QVERIFY(std::abs(dialog.Match(0)->left_px.x() - (first.x() + 5.0)) < 0.6);
    QTest::mousePress(view, Qt::LeftButton, {}, at + QPoint(10, 0));
    QMouseEvent back(QEvent::MouseMove, at, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view, &back);
    QTest::mouseRelease(view, Qt::LeftButton, {}, at);
    QVERIFY(std::abs(dialog.Match(0)->left_px.x() - first.x()) < 0.6);

    QTemporaryDir dir;
    const QString path = dir.filePath("clicked.yml");
    QString error;
    QVERIFY2(dialog.SaveTo(path, &error), qPrintable(error));
    const FaceModel model = LoadFaceModel(path.toStdString());
    QCOMPARE(QString::fromStdString(model.acquisition), QString("manual"));
    QVERIFY(model.Check());
  }

  void SavingNeedsAllSix() {
    testing::SimFaceScene scene("look_at_cup.json", 3.0);
    const testing::SimFaceScene::Frame f = scene.At(0);
    FaceModelDialog dialog(f.images.left, f.images.right, f.cameras);
    dialog.SetFeature(0, QPointF(150, 110));
    QTemporaryDir dir;
    QString error;
    QVERIFY(!dialog.SaveTo(dir.filePath("x.yml"), &error));
    QVERIFY(error.contains("six"));
    QVERIFY(!QFile::exists(dir.filePath("x.yml")));
  }
};

}  // namespace ag

AG_QTEST_MAIN(ag::FaceModelDialogTest)
#include "face_model_dialog_test.moc"
