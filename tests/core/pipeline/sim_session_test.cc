// A simulated session on a calibration that is not the truth (`run --camera/--kinematics`): the
// engine estimates with the calibration's camera and head, while the simulator renders, the motors
// move and the scoring measures with the scenario's.
#include "core/pipeline/sim_session.h"

#include <memory>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "core/sim/stereo_rig.h"
#include "core/util/check.h"

namespace ag {
namespace {

const std::string kFace = std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png";

sim::Scenario ShortLookAtCup(double duration_s) {
  sim::Scenario s = sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json");
  s.person.gaze.back().t_s = 0.5;  // look at the cup from 0.5 s: steady at ~3.5 s, found by ~4.5 s
  s.duration_s = duration_s;
  return s;
}

// The scenario's camera with both focal lengths 3 % long: what a calibration a little off gives.
ZoomCameraModel LongFocalCamera(const sim::Scenario& s) {
  ZoomCameraModel c = sim::ScenarioCamera(s);
  c.fx_intercept_px *= 1.03;
  c.fx_slope_px *= 1.03;
  c.fy_intercept_px *= 1.03;
  c.fy_slope_px *= 1.03;
  return c;
}

// Per frame: the images the engine was given, and the joints and zoom they were rendered at.
struct Seen {
  cv::Mat left, right;
  JointState joints;
  double zoom = 0;
};

std::vector<Seen> Record(SimSession* session) {
  auto seen = std::make_shared<std::vector<Seen>>();
  session->SetFrameCallback([seen](const StereoFrame& f, const Snapshot&) {
    seen->push_back({f.left.clone(), f.right.clone(), f.joints, f.zoom});
  });
  session->Run();
  return *seen;
}

bool Same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

TEST(SimSessionTest, TheEngineGetsTheCalibratedCameraAndTheSimulatorKeepsTheTruth) {
  const sim::Scenario scenario = ShortLookAtCup(3.0);
  const ZoomCameraModel truth = sim::ScenarioCamera(scenario);
  SimRunOptions options;
  options.calibration.camera = LongFocalCamera(scenario);
  options.calibration.camera_origin = "long_focal.yml";
  SimSession calibrated(scenario, kFace, options);
  SimSession plain(scenario, kFace, SimRunOptions());

  // The engine (and Camera(), which the GUI draws with) has the calibration's camera; the truth
  // stays the scenario's.
  EXPECT_DOUBLE_EQ(calibrated.GetEngine().Camera().fx_slope_px, truth.fx_slope_px * 1.03);
  EXPECT_DOUBLE_EQ(calibrated.Camera().fy_slope_px, truth.fy_slope_px * 1.03);
  EXPECT_DOUBLE_EQ(calibrated.TrueCamera().fx_slope_px, truth.fx_slope_px);
  EXPECT_DOUBLE_EQ(plain.GetEngine().Camera().fx_slope_px, truth.fx_slope_px);
  EXPECT_DOUBLE_EQ(plain.Camera().fx_slope_px, truth.fx_slope_px);

  // The images are rendered with the truth: wherever the two runs' heads stood at the same joints
  // and zoom, the images are identical (same seed, same time). Rendered with the engine's 3 %
  // longer focal length they would be magnified by 3 %.
  const std::vector<Seen> a = Record(&calibrated);
  const std::vector<Seen> b = Record(&plain);
  ASSERT_EQ(a.size(), b.size());
  int compared = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].joints.AsVector() != b[i].joints.AsVector() || a[i].zoom != b[i].zoom) continue;
    EXPECT_TRUE(Same(a[i].left, b[i].left)) << "frame " << i;
    EXPECT_TRUE(Same(a[i].right, b[i].right)) << "frame " << i;
    ++compared;
  }
  EXPECT_GE(compared, 80);  // of 90 frames in 3 s: the head holds on the face in both runs
  const RunReport report = calibrated.Report();
  EXPECT_EQ(report.engine_camera, "long_focal.yml");
  EXPECT_EQ(report.engine_kinematics, "scenario");
  EXPECT_EQ(plain.Report().engine_camera, "scenario");
}

TEST(SimSessionTest, TheEngineGetsTheCalibratedHeadWhereTheScenarioPutsIt) {
  const sim::Scenario scenario = ShortLookAtCup(6.0);
  const HeadKinematics truth = sim::ScenarioKinematics(scenario);
  HeadGeometry g = HeadGeometry::Default();
  g.baseline_m = 0.309;  // 3 % long
  g.left_camera_rotation = {0.0, 0.002, 0.0};
  SimRunOptions options;
  options.calibration.geometry = g;
  SimSession calibrated(scenario, kFace, options);
  SimSession plain(scenario, kFace, SimRunOptions());
  EXPECT_EQ(calibrated.GetEngine().Kinematics().Geometry().baseline_m, 0.309);
  EXPECT_EQ(calibrated.Kinematics().Geometry().left_camera_rotation, g.left_camera_rotation);
  EXPECT_TRUE(calibrated.GetEngine().Kinematics().WorldFromBase().isApprox(truth.WorldFromBase()));
  EXPECT_EQ(calibrated.TrueKinematics().Geometry().baseline_m, truth.Geometry().baseline_m);
  EXPECT_TRUE(calibrated.TrueKinematics().Geometry().left_camera_rotation.isZero(0));
  // The engine locates what it fixates through its own kinematics: the same search ends at
  // another point (a 3 % longer baseline puts a fixation ~3 % farther away), and the scoring
  // measures that point against the true object.
  const RunReport a = calibrated.Run();
  const RunReport b = plain.Run();
  ASSERT_EQ(a.searches.size(), 1u);
  ASSERT_EQ(b.searches.size(), 1u);
  ASSERT_TRUE(a.searches[0].record.completed);
  ASSERT_TRUE(b.searches[0].record.completed);
  const Eigen::Vector3d head = truth.WorldFromBase().translation();
  const double ra = (a.searches[0].record.found_point_m - head).norm();
  const double rb = (b.searches[0].record.found_point_m - head).norm();
  EXPECT_GT(std::abs(ra - rb), 0.005 * rb) << ra << " vs " << rb;
  EXPECT_EQ(a.engine_kinematics, "given");
  EXPECT_EQ(a.engine_camera, "scenario");
}

TEST(SimSessionTest, ACameraOfAnotherResolutionIsRefusedNamingItsFile) {
  const sim::Scenario scenario = ShortLookAtCup(0.5);
  SimRunOptions options;
  options.calibration.camera = DefaultZoomCamera().Scaled(2.0);  // 640x480 for a 320x240 scenario
  options.calibration.camera_origin = "big_camera.yml";
  try {
    SimSession session(scenario, kFace, options);
    ADD_FAILURE() << "a 640x480 camera model was accepted for 320x240 images";
  } catch (const CheckError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("big_camera.yml"), std::string::npos) << what;
    EXPECT_NE(what.find("640x480"), std::string::npos) << what;
    EXPECT_NE(what.find("320x240"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace ag
