// Eye gaze on the simulator: the eyeball model fitted inside the tracked eye openings, eyeball
// centres and iris sizes calibrated while the person looks at the head, and the combined gaze
// direction compared with the simulator's (both eyes' true directions averaged), frame by frame
// while the face is tracked.
#include <algorithm>
#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/vision/eye_gaze.h"
#include "core/vision/face_tracker.h"
#include "tests/support/sim_face_scene.h"

namespace ag {
namespace {

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

struct GazeStats {
  int frames = 0, measured = 0;
  double median_deg = 0, p90_deg = 0;
  std::vector<std::pair<double, double>> errors;  // (t_s, deg)
  double MedianBetween(double t0, double t1) const {
    std::vector<double> e;
    for (const auto& [t, deg] : errors)
      if (t >= t0 && t < t1) e.push_back(deg);
    if (e.empty()) return 1e9;
    std::sort(e.begin(), e.end());
    return e[e.size() / 2];
  }
};

GazeStats RunGaze(const std::string& scenario, double seconds, bool calibrate, double zoom = 3.0,
                  const EyeGazeOptions& options = {}) {
  if (const char* z = std::getenv("AG_ZOOM")) zoom = std::atof(z);
  testing::SimFaceScene scene(scenario, zoom);
  static const FaceLandmarkDetector detector;
  const testing::SimFaceScene::Frame first = scene.At(0);
  FaceAcquisition a =
      AcquireFaceModel(first.images.left, first.images.right, first.cameras, detector);
  GazeStats st;
  if (!a.model) {
    ADD_FAILURE() << a.error;
    return st;
  }
  if (calibrate) {
    // At t = 0 the person looks at the head.
    EXPECT_TRUE(CalibrateEyeballs(&*a.model, ToGrey(first.images.left), ToGrey(first.images.right),
                                  first.cameras, a.world_from_model, scene.World().RobotHeadPoint(),
                                  options));
  }
  FaceTracker tracker(*a.model);
  tracker.StartAt(a.world_from_model);
  std::vector<double> errors;
  const bool verbose = std::getenv("AG_VERBOSE") != nullptr;
  for (int i = 1; i < scene.Frames(seconds); ++i) {
    const testing::SimFaceScene::Frame f = scene.At(i);
    const FaceTrackResult r = tracker.Process(f.images.left, f.images.right, f.cameras);
    ++st.frames;
    if (!r.pose_valid) continue;
    const GazeMeasurement g = MeasureGaze(ToGrey(f.images.left), ToGrey(f.images.right), f.cameras,
                                          tracker.Model(), r.world_from_model, options);
    if (!g.valid) continue;
    ++st.measured;
    const Eigen::Vector3d truth =
        (f.state.person.right_eye_gaze.normalized() + f.state.person.left_eye_gaze.normalized())
            .normalized();
    errors.push_back(AngleDeg(g.direction, truth));
    st.errors.emplace_back(i / 30.0, errors.back());
    if (verbose)
      std::cout << "frame " << i << " gaze err " << errors.back() << " deg, eyes "
                << AngleDeg(g.eyes[0].direction, f.state.person.right_eye_gaze) << " "
                << AngleDeg(g.eyes[1].direction, f.state.person.left_eye_gaze) << "\n";
  }
  if (!errors.empty()) {
    std::sort(errors.begin(), errors.end());
    st.median_deg = errors[errors.size() / 2];
    st.p90_deg = errors[errors.size() * 9 / 10];
  }
  std::cout << scenario << (calibrate ? " (calibrated)" : " (uncalibrated)") << ": gaze on "
            << st.measured << "/" << st.frames << " frames, median error " << st.median_deg
            << " deg, 90th percentile " << st.p90_deg << " deg\n";
  return st;
}

TEST(EyeGazeTest, LookAtCupGaze) {
  // The person looks at the head for 2 s, then at the cup: the eyes turn ~30 deg down in the head
  // and the iris sinks half under the simulated lower lid (the simulator's eye openings do not
  // follow the gaze as real lids do); the eyeball-model fit only uses the visible part.
  const GazeStats st = RunGaze("look_at_cup.json", 6.0, true);
  EXPECT_GT(st.measured, st.frames * 9 / 10);
  const double at_head = st.MedianBetween(0.0, 2.0), at_cup = st.MedianBetween(2.5, 6.0);
  std::cout << "median error looking at the head " << at_head << " deg, at the cup " << at_cup
            << " deg\n";
  EXPECT_LT(at_head, 2.0);  // measured 0.5 deg; the issue asks 5
  EXPECT_LT(at_cup, 5.0);   // measured 2.5 deg (the dark-disc method: 9.9 deg)
}

TEST(EyeGazeTest, ModelFitBeatsTheDarkDisc) {
  // The same downward gaze with the older method (the darkest iris-sized disc in the opening,
  // its ray cast onto the eyeball): measured 9.9 deg at the cup against the fit's 2.5 deg.
  EyeGazeOptions disc;
  disc.fit_eye_model = false;
  const GazeStats old = RunGaze("look_at_cup.json", 6.0, true, 3.0, disc);
  const GazeStats fit = RunGaze("look_at_cup.json", 6.0, true);
  EXPECT_LT(fit.MedianBetween(2.5, 6.0) + 3.0, old.MedianBetween(2.5, 6.0));
}

TEST(EyeGazeTest, HeadPoseSweepGaze) {
  // +-30 deg yaw, +-20 deg pitch, the eyes doing a fifth of each shift; no gaze while a hand
  // covers the face. Measured median 1.1 deg (90th percentile 5.6); the issue asks <= 5 deg.
  const GazeStats st = RunGaze("head_pose_sweep.json", 16.0, true);
  EXPECT_GT(st.measured, st.frames * 9 / 10);
  EXPECT_LT(st.median_deg, 3.0);
}

TEST(EyeGazeTest, CalibrationHelps) {
  // Eyeball centres guessed 11 mm behind the corners are ~2 mm off and the iris size is the
  // default: measured median 10.8 deg uncalibrated, 1.1 deg calibrated.
  const GazeStats raw = RunGaze("head_pose_sweep.json", 16.0, false);
  const GazeStats cal = RunGaze("head_pose_sweep.json", 16.0, true);
  EXPECT_LT(cal.median_deg, raw.median_deg);
}

TEST(EyeGazeTest, NoIrisNoPupil) {
  // A flat grey eye region has no dark disc.
  const cv::Mat flat(240, 320, CV_8UC1, cv::Scalar(128));
  EXPECT_FALSE(LocatePupil(flat, {100, 100}, {130, 100}, 4.0).found);
  // A dark disc between the corners is found at its centre.
  cv::Mat eye = flat.clone();
  cv::circle(eye, cv::Point(117, 101), 4, cv::Scalar(30), -1);
  const PupilFix fix = LocatePupil(eye, {100, 100}, {130, 100}, 4.0);
  ASSERT_TRUE(fix.found);
  EXPECT_NEAR(fix.px.x(), 117.0, 0.5);
  EXPECT_NEAR(fix.px.y(), 101.0, 0.5);
  // Too narrow an eye is not measured.
  EXPECT_FALSE(LocatePupil(eye, {115, 100}, {119, 100}, 4.0).found);
}

}  // namespace
}  // namespace ag
