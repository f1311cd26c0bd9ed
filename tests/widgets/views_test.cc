// The views update from synthetic snapshots: the stereo view draws the overlay where the geometry
// says, the plots take the history's points and mark the maximum, the 3-D view shows candidates,
// found objects and the gaze line, and the panels behave (jogging only under manual control,
// parameters validated and persisted).
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>

#include "core/geometry/head_ik.h"
#include "tests/widgets/qtest_support.h"
#include "widgets/attention_plot.h"
#include "widgets/behaviour_panel.h"
#include "widgets/motor_panel.h"
#include "widgets/ncc_plot.h"
#include "widgets/parameter_panel.h"
#include "widgets/scene_view.h"
#include "widgets/sigma_plot.h"
#include "widgets/stereo_view.h"

namespace ag {

namespace {

// A snapshot of a search: the head fixates p, the gaze line runs from the person through p, and
// the NCC curve peaks at p.
std::shared_ptr<Snapshot> SearchSnapshot(const HeadKinematics& kin, Eigen::Vector3d* p_out) {
  const Eigen::Vector3d p(0.05, -0.25, 0.8);
  auto s = testing::MakeSnapshot(42, 5.0, BehaviourState::kSearchLine, 0.8);
  s->joints = SolveFixationIk(kin, p).joints;
  s->fixation_target_m = p;
  const GazeLine line = GazeLine::FromPoints(Eigen::Vector3d(0.0, 0.0, 1.3), p);
  s->search_line = line;
  const double d_peak = (p - line.origin_in_world).norm();
  for (int i = -10; i <= 10; ++i)
    s->ncc_curve.emplace_back(d_peak + 0.02 * i, 0.8 - 0.03 * std::abs(i));
  s->found_points_m = {p};
  *p_out = p;
  return s;
}

}  // namespace

class ViewsTest : public QObject {
  Q_OBJECT

 private slots:
  void StereoViewDrawsTheOverlayOfTheFrame() {
    const HeadKinematics kin(HeadGeometry::Default());
    StereoView view;
    view.resize(700, 300);
    view.SetGeometry(kin, DefaultZoomCamera(), ZdfOptions());
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    Eigen::Vector3d p;
    view.ShowSnapshot(SearchSnapshot(kin, &p));
    QCOMPARE(view.Left()->Image().width(), 320);
    // The white square of the synthetic left image is there, converted BGR -> RGB.
    QCOMPARE(view.Left()->Image().pixelColor(110, 110), QColor(255, 255, 255));
    const ImageOverlay& o = view.Left()->Overlay();
    QVERIFY(o.fixation_px.has_value());
    // The fixated point is at the image centre (IK to ~1e-9 rad; 0.01 px is far below a pixel).
    QVERIFY((*o.fixation_px - Eigen::Vector2d(160, 120)).norm() < 0.01);
    QCOMPARE(static_cast<int>(o.candidates_px.size()), 21);
    QCOMPARE(static_cast<int>(o.found_px.size()), 1);
    QVERIFY(view.Caption().contains("42"));
    // What is painted: the fixation cross (red) at the widget position of the image centre.
    const QImage painted = view.Left()->grab().toImage();
    const QPointF c = view.Left()->ToWidget(QPointF(160, 120));
    bool red_cross = false;  // antialiased: look for a saturated red pixel on the cross's arm
    for (int dx = 2; dx <= 6; ++dx)
      for (int dy = -2; dy <= 2; ++dy) {
        const QColor at = painted.pixelColor(c.toPoint() + QPoint(dx, dy));
        red_cross |= at.red() > 200 && at.green() < 100 && at.blue() < 100;
      }
    QVERIFY(red_cross);
  }

  void ImageViewZoomsAndResets() {
    ImageView view;
    view.resize(320, 240);
    view.SetImage(cv::Mat(240, 320, CV_8UC3, cv::Scalar(1, 2, 3)));
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QWheelEvent wheel(QPointF(160, 120), view.mapToGlobal(QPoint(160, 120)), QPoint(),
                      QPoint(0, 480), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &wheel);
    QVERIFY(view.ViewZoom() > 1.5);
    // The pixel under the cursor stays under it.
    QVERIFY((view.ToWidget(QPointF(160, 120)) - QPointF(160, 120)).manhattanLength() < 1.0);
    QTest::mouseDClick(&view, Qt::LeftButton);
    QCOMPARE(view.ViewZoom(), 1.0);
  }

  void NccPlotTakesTheChartAndMarksTheMaximum() {
    NccPlot plot;
    std::deque<ChartSample> chart;
    for (int i = 0; i < 30; ++i)
      chart.push_back({i / 30.0, i % 3 ? std::optional<double>(0.4) : std::nullopt, 1, 1, false,
                       BehaviourState::kTrackHead});
    const HeadKinematics kin(HeadGeometry::Default());
    Eigen::Vector3d p;
    const auto search = SearchSnapshot(kin, &p);
    plot.ShowChart(chart, search);
    QCOMPARE(plot.TimePoints(), 20);  // 20 of the 30 have an NCC
    QCOMPARE(plot.DistancePoints(), 21);
    QVERIFY(plot.Maximum().has_value());
    QCOMPARE(plot.Maximum()->y(), 0.8);
    QVERIFY(std::abs(plot.Maximum()->x() - search->ncc_curve[10].first) < 1e-12);
    plot.Clear();
    QCOMPARE(plot.TimePoints(), 0);
  }

  void SigmaPlotShadesTheSteadyPeriods() {
    SigmaPlot plot;
    std::deque<ChartSample> chart;
    for (int i = 0; i < 90; ++i)
      chart.push_back(
          {i / 30.0, 0.3, i < 60 ? 8.0 : 2.0, 1.0, i >= 60, BehaviourState::kWaitSteadyGaze});
    plot.ShowChart(chart);
    QCOMPARE(plot.Points(), 90);
    QCOMPARE(plot.SteadyPoints(), 30);
  }

  void AttentionPlotShowsPoAndTheTrackingPeriods() {
    AttentionPlot plot;
    std::deque<ChartSample> chart;
    for (int i = 0; i < 90; ++i) {
      ChartSample c{i / 30.0,
                    std::nullopt,
                    0,
                    0,
                    false,
                    i < 30 ? BehaviourState::kIdle : BehaviourState::kTrackPerson,
                    std::nullopt,
                    std::nullopt};
      if (i >= 10) {  // no attention pipeline for the first 10 frames: no points
        c.p_o_left = 0.05 + 0.005 * i;
        c.p_o_right = 0.4;
      }
      chart.push_back(c);
    }
    plot.ShowChart(chart);
    QCOMPARE(plot.Points(), 80);
    QCOMPARE(plot.TrackingPoints(), 60);
    plot.Clear();
    QCOMPARE(plot.Points(), 0);
  }

  // The evidence layers replace the camera images with the p_s or p_m grid, colour-mapped at the
  // image size: a cell of 1 is bright, a cell of 0 is dark; without attention data the camera
  // images stay.
  void StereoViewShowsTheSkinAndMotionLayers() {
    const HeadKinematics kin(HeadGeometry::Default());
    StereoView view;
    view.SetGeometry(kin, DefaultZoomCamera(), ZdfOptions());
    Eigen::Vector3d p;
    auto s = SearchSnapshot(kin, &p);
    QVERIFY(StereoView::LayerImage(*s, StereoView::Layer::kSkin, true).empty());
    PersonTrack track;
    track.left_skin = cv::Mat::zeros(60, 80, CV_32F);
    track.left_skin(cv::Rect(10, 10, 5, 5)).setTo(1.0f);  // px 40-59 of the 320x240 image
    track.right_skin = cv::Mat::zeros(60, 80, CV_32F);
    track.left_motion = cv::Mat::ones(60, 80, CV_32F);
    track.right_motion = cv::Mat::zeros(60, 80, CV_32F);
    s->person = track;
    view.ShowSnapshot(s);
    QCOMPARE(view.Left()->Image().pixelColor(110, 110), QColor(255, 255, 255));  // the image
    view.SetLayer(StereoView::Layer::kSkin);
    QCOMPARE(view.CurrentLayer(), StereoView::Layer::kSkin);
    const QImage skin = view.Left()->Image();
    QCOMPARE(skin.width(), 320);
    QVERIFY(qGray(skin.pixel(50, 50)) > 200);   // p_s = 1
    QVERIFY(qGray(skin.pixel(110, 110)) < 30);  // p_s = 0
    view.SetLayer(StereoView::Layer::kMotion);
    QVERIFY(qGray(view.Left()->Image().pixel(110, 110)) > 200);
    QVERIFY(qGray(view.Right()->Image().pixel(110, 110)) < 30);
    view.SetLayer(StereoView::Layer::kImages);
    QCOMPARE(view.Left()->Image().pixelColor(110, 110), QColor(255, 255, 255));
  }

  void SceneViewShowsTheSearch() {
    const HeadKinematics kin(HeadGeometry::Default());
    SceneView view;
    view.resize(400, 300);
    view.SetGeometry(kin, DefaultZoomCamera());
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    Eigen::Vector3d p;
    view.ShowSnapshot(SearchSnapshot(kin, &p));
    QCOMPARE(view.CandidateCount(), 21);
    QCOMPARE(view.FoundCount(), 1);
    QVERIFY(view.GazeLineVisible());
    QCOMPARE(view.TrueObjectCount(), 0);  // no ground truth given
    // Something was rendered: the frame is not a single flat background colour.
    const QImage image = view.grab().toImage();
    QSet<QRgb> colours;
    for (int y = 40; y < image.height(); y += 7)
      for (int x = 0; x < image.width(); x += 7) colours.insert(image.pixel(x, y));
    QVERIFY2(colours.size() > 5, qPrintable(QString::number(colours.size())));
  }

  void BehaviourPanelLogsEvents() {
    BehaviourPanel panel;
    panel.SetState(BehaviourState::kSearchLine);
    QCOMPARE(panel.StateText(), QString("Searching the gaze line"));
    panel.AddEvent({5.8, "object_found", "d = 0.61 m"});
    panel.AddEvent({5.8, "state:ShowObject", ""});
    QCOMPARE(panel.EventCount(), 2);
    panel.Clear();
    QCOMPARE(panel.EventCount(), 0);
  }

  void BehaviourPanelSaysWhyThereIsNoFaceModel() {
    BehaviourPanel panel;
    panel.ShowFace(std::nullopt, 1.0);
    QVERIFY(panel.FaceText().isEmpty());  // the simulated gaze sensor: no face line
    FaceView face;
    face.acquisition_attempts = 3;
    face.first_attempt_s = 0.0;
    face.last_failure = AcquisitionFailure::kNoFace;
    panel.ShowFace(face, 1.3);
    QCOMPARE(panel.FaceText(), QString("Face: no model yet; no face found in 1.3 s, 3 attempts"));
    face.face_first_seen_s = 0.5;
    face.last_failure = AcquisitionFailure::kStereo;
    face.last_error = "mouth_right: no stereo match";
    panel.ShowFace(face, 1.5);
    QCOMPARE(panel.FaceText(), QString("Face: no model yet; a face in view for 1.0 s, 3 attempts, "
                                       "last: stereo match failed"));
    face.has_model = true;
    face.pose_valid = true;
    panel.ShowFace(face, 2.0);
    QCOMPARE(panel.FaceText(), QString("Face: tracked"));
    panel.Clear();
    QVERIFY(panel.FaceText().isEmpty());
  }

  void JoggingNeedsManualControl() {
    MotorPanel panel;
    QSignalSpy jog(&panel, &MotorPanel::jogRequested);
    QSignalSpy manual(&panel, &MotorPanel::manualRequested);
    panel.SetEnabledForRun(true);
    QVERIFY(!panel.JogEnabled());  // the engine drives
    panel.ManualBox()->click();
    QCOMPARE(manual.count(), 1);
    QVERIFY(panel.JogEnabled());
    panel.JogButton(Joint::kPan, true)->click();
    QCOMPARE(jog.count(), 1);
    QCOMPARE(qvariant_cast<Joint>(jog.at(0).at(0)), Joint::kPan);
    QVERIFY(std::abs(jog.at(0).at(1).toDouble() - M_PI / 180.0) < 1e-12);  // 1 deg default
    panel.SetManual(false);  // the engine took the head back
    QVERIFY(!panel.JogEnabled());
    QVERIFY(panel.StopButton()->isEnabled());  // stop always works while a run is open
    panel.ShowJoints(JointState{M_PI / 18, 0, 0, 0}, 2.0);
    QCOMPARE(panel.Readout(Joint::kPan), QString("10.00 °"));
  }

  void ParametersAreValidatedAndPersisted() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("ag.ini"), QSettings::IniFormat);
    {
      ParameterPanel panel(&settings);
      QSignalSpy applied(&panel, &ParameterPanel::optionsApplied);
      panel.Editor("behaviour.steady.window_s")->setValue(2.5);
      QVERIFY(panel.Apply().isEmpty());
      QCOMPARE(applied.count(), 1);
      QCOMPARE(panel.Options().behaviour.steady.window_s, 2.5);
      // Each in range, but the segment would end before it starts: refused, nothing changes.
      panel.Editor("behaviour.line_start_m")->setValue(0.9);
      panel.Editor("behaviour.line_end_m")->setValue(0.3);
      QVERIFY(panel.Apply().contains("inconsistent"));
      QCOMPARE(applied.count(), 1);
      QCOMPARE(panel.Options().behaviour.line_end_m, EngineOptions().behaviour.line_end_m);
    }
    {
      ParameterPanel again(&settings);  // a new session reads what was saved
      QCOMPARE(again.Options().behaviour.steady.window_s, 2.5);
    }
    settings.setValue("parameters/behaviour.steady.window_s", "garbage");
    settings.setValue("parameters/control.watchdog_s", 1e9);
    ParameterPanel corrupt(&settings);  // corrupt or out-of-range values fall back to defaults
    QCOMPARE(corrupt.Options().behaviour.steady.window_s,
             EngineOptions().behaviour.steady.window_s);
    QCOMPARE(corrupt.Options().control.watchdog_s, EngineOptions().control.watchdog_s);
  }
};

}  // namespace ag

AG_QTEST_MAIN(ag::ViewsTest)
#include "views_test.moc"
