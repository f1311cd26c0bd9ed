// The stereo face tracker on the simulator: acquire a model at the first frame, then track with
// the head fixating the true face (an ideal head controller, zoom 3) and compare the tracked pose
// with the simulator's ground truth, relative to the acquisition (the model frame is the
// tracker's own: truth_t * head_from_model with head_from_model fixed at acquisition). Also: the
// tracker finds the face by itself with the whole-face template, and reports a lost face.
#include <cstdlib>

#include <gtest/gtest.h>

#include "core/util/check.h"
#include "core/vision/face_tracker.h"
#include "tests/support/sim_face_scene.h"

namespace ag {
namespace {

struct PoseError {
  double translation_m = 0, rotation_deg = 0;
};

PoseError Compare(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth) {
  return {(estimate.translation() - truth.translation()).norm(),
          Eigen::AngleAxisd(truth.linear().transpose() * estimate.linear()).angle() * 180 / M_PI};
}

const FaceLandmarkDetector& Detector() {
  static const FaceLandmarkDetector detector;
  return detector;
}

struct TrackStats {
  int frames = 0, tracked = 0;
  int uncovered = 0, tracked_uncovered = 0;  // frames without a hand over the face
  double recover_s = -1.0;                   // after an occlusion: face back -> tracked (worst)
  double translation_rmse_m = 0, rotation_rmse_deg = 0, max_rotation_deg = 0;
};

TrackStats RunTracker(const std::string& scenario, double seconds,
                      const FaceTrackerOptions& options = {}) {
  testing::SimFaceScene scene(scenario, 3.0);
  const testing::SimFaceScene::Frame first = scene.At(0);
  const FaceAcquisition a =
      AcquireFaceModel(first.images.left, first.images.right, first.cameras, Detector());
  TrackStats st;
  if (!a.model) {
    ADD_FAILURE() << "acquisition: " << a.error;
    return st;
  }
  FaceTracker tracker(*a.model, options);
  tracker.StartAt(a.world_from_model);
  tracker.AnchorModel(first.images.left, first.images.right, first.cameras);  // as the engine does
  const Eigen::Isometry3d head_from_model =
      first.state.person.world_from_head.inverse() * a.world_from_model;
  double sum_t2 = 0, sum_r2 = 0;
  const bool verbose = std::getenv("AG_VERBOSE") != nullptr;
  bool covered = false;
  double reappeared = -1.0;
  for (int i = 1; i < scene.Frames(seconds); ++i) {
    const testing::SimFaceScene::Frame f = scene.At(i);
    const FaceTrackResult r = tracker.Process(f.images.left, f.images.right, f.cameras);
    ++st.frames;
    const double t = i / 30.0;
    if (covered && !f.state.person.face_covered) reappeared = t;
    covered = f.state.person.face_covered;
    if (!covered) ++st.uncovered;
    if (!r.pose_valid) continue;
    ++st.tracked;
    if (!covered) ++st.tracked_uncovered;
    if (reappeared >= 0) {
      st.recover_s = std::max(st.recover_s, t - reappeared);
      reappeared = -1.0;
    }
    const PoseError e =
        Compare(r.world_from_model, f.state.person.world_from_head * head_from_model);
    sum_t2 += e.translation_m * e.translation_m;
    sum_r2 += e.rotation_deg * e.rotation_deg;
    st.max_rotation_deg = std::max(st.max_rotation_deg, e.rotation_deg);
    if (verbose)
      std::cout << "frame " << i << " err " << e.translation_m * 1000 << " mm " << e.rotation_deg
                << " deg reliability " << r.reliability << "\n";
  }
  if (st.tracked > 0) {
    st.translation_rmse_m = std::sqrt(sum_t2 / st.tracked);
    st.rotation_rmse_deg = std::sqrt(sum_r2 / st.tracked);
  }
  std::cout << scenario << ": " << st.tracked << "/" << st.frames
            << " frames tracked, translation RMSE " << st.translation_rmse_m * 1000
            << " mm, rotation RMSE " << st.rotation_rmse_deg << " deg (max " << st.max_rotation_deg
            << ")\n";
  ::testing::Test::RecordProperty("translation_rmse_mm",
                                  std::to_string(st.translation_rmse_m * 1000));
  ::testing::Test::RecordProperty("rotation_rmse_deg", std::to_string(st.rotation_rmse_deg));
  return st;
}

TEST(FaceTrackerTest, FollowsAGazeShiftToTheCup) {
  // look_at_cup's first 6 s: at 2 s the person looks down at the cup, the head pitching ~20 deg
  // and the eyes turning further (the eye-corner patches leave the eye opening out).
  const TrackStats st = RunTracker("look_at_cup.json", 6.0);
  EXPECT_EQ(st.tracked, st.frames);
  // Measured 0.17 mm and 0.29 deg (max 0.58; before the model was anchored on its acquisition
  // frame and the stereo match refined by Lucas-Kanade: 0.20 mm, 0.62 deg); the issue asks 2 mm
  // and 1 deg.
  EXPECT_LT(st.translation_rmse_m, 0.002);
  EXPECT_LT(st.rotation_rmse_deg, 1.0);
}

TEST(FaceTrackerTest, FollowsTheHeadPoseSweep) {
  // head_pose_sweep: +-30 deg yaw, +-20 deg pitch, a hand over the face from 8.5 to 9.3 s.
  // Measured 0.60 mm and 0.82 deg RMSE over the tracked frames (max 2.1 deg): the 2 mm
  // and 1 deg (0.55 mm, 0.76 deg before the anchoring and the Lucas-Kanade stereo step, which
  // help the engine, where the zoom changes, more than this fixed-zoom run; docs/face_tracking.md).
  // Tracking resumes on the frame the hand has left the face (the issue: within 0.5 s).
  const TrackStats st = RunTracker("head_pose_sweep.json", 16.0);
  std::cout << "tracked " << st.tracked_uncovered << "/" << st.uncovered
            << " frames without the hand; recovered " << st.recover_s << " s after it left\n";
  EXPECT_GE(st.tracked_uncovered, st.uncovered - 15);  // 0.5 s after the hand leaves, at most
  EXPECT_GE(st.recover_s, 0.0);
  EXPECT_LE(st.recover_s, 0.5);
  EXPECT_LT(st.translation_rmse_m, 0.002);
  EXPECT_LT(st.rotation_rmse_deg, 1.0);
  // The spring fit alone (no refinement on the pixels) measured 0.96 mm and 1.71 deg (max 7.3
  // deg while a turned-away eye corner is dropped): the refinement is what meets the issue.
  FaceTrackerOptions spring_only;
  spring_only.refine_on_pixels = false;
  const TrackStats spring = RunTracker("head_pose_sweep.json", 16.0, spring_only);
  EXPECT_GT(spring.rotation_rmse_deg, 1.5 * st.rotation_rmse_deg);
}

TEST(FaceTrackerTest, FindsTheFaceWithTheWholeFaceTemplate) {
  testing::SimFaceScene scene("look_at_cup.json", 3.0);
  const testing::SimFaceScene::Frame first = scene.At(0);
  const FaceAcquisition a =
      AcquireFaceModel(first.images.left, first.images.right, first.cameras, Detector());
  ASSERT_TRUE(a.model.has_value()) << a.error;
  const Eigen::Isometry3d head_from_model =
      first.state.person.world_from_head.inverse() * a.world_from_model;
  // Never started: the tracker is initialising and searches on its own.
  FaceTracker tracker(*a.model);
  EXPECT_EQ(tracker.State(), FaceTrackState::kInitialising);
  const testing::SimFaceScene::Frame f = scene.At(5);
  FaceTrackResult r = tracker.Process(f.images.left, f.images.right, f.cameras);
  ASSERT_TRUE(r.pose_valid) << FaceTrackStateName(r.state) << " reliability " << r.reliability;
  EXPECT_TRUE(r.recovered);
  EXPECT_EQ(r.state, FaceTrackState::kTracking);
  PoseError e = Compare(r.world_from_model, f.state.person.world_from_head * head_from_model);
  // The recovered pose is refined by a tracking step on the same frame: as good as tracking.
  EXPECT_LT(e.translation_m, 0.002);
  EXPECT_LT(e.rotation_deg, 1.5);

  // A frame without the face: lost, searching, no pose; then the face again: recovered at once.
  const cv::Mat blank(f.images.left.size(), CV_8UC3, cv::Scalar(110, 100, 90));
  r = tracker.Process(blank, blank, f.cameras);
  EXPECT_FALSE(r.pose_valid);
  EXPECT_EQ(tracker.State(), FaceTrackState::kSearching);
  r = tracker.Process(blank, blank, f.cameras);
  EXPECT_FALSE(r.pose_valid);
  EXPECT_EQ(r.state, FaceTrackState::kSearching);
  const testing::SimFaceScene::Frame g = scene.At(8);
  r = tracker.Process(g.images.left, g.images.right, g.cameras);
  ASSERT_TRUE(r.pose_valid);
  EXPECT_TRUE(r.recovered);
  e = Compare(r.world_from_model, g.state.person.world_from_head * head_from_model);
  EXPECT_LT(e.translation_m, 0.002);
  EXPECT_LT(e.rotation_deg, 1.5);
}

TEST(FaceTrackerTest, AnchoringTracksTheAcquisitionFrameAtItsOwnPose) {
  // The acquisition's epipolar search and the tracker's stereo match locate a feature with
  // different sub-pixel errors, so tracking the very frame a model was cut from does not return
  // the acquisition's pose; once the model is anchored on that frame it does.
  for (const double zoom : {2.7, 3.0}) {
    testing::SimFaceScene scene("head_pose_sweep.json", zoom);
    const testing::SimFaceScene::Frame first = scene.At(0);
    const FaceAcquisition a =
        AcquireFaceModel(first.images.left, first.images.right, first.cameras, Detector());
    ASSERT_TRUE(a.model.has_value()) << a.error;
    FaceTracker plain(*a.model);
    plain.StartAt(a.world_from_model);
    const FaceTrackResult before =
        plain.Process(first.images.left, first.images.right, first.cameras);
    FaceTracker anchored(*a.model);
    anchored.StartAt(a.world_from_model);
    EXPECT_EQ(anchored.AnchorModel(first.images.left, first.images.right, first.cameras),
              kNumFaceFeatures);
    double moved_max = 0.0;
    for (int f = 0; f < kNumFaceFeatures; ++f)
      moved_max = std::max(
          moved_max,
          (anchored.Model().features[f].position_m - a.model->features[f].position_m).norm());
    const FaceTrackResult after =
        anchored.Process(first.images.left, first.images.right, first.cameras);
    ASSERT_TRUE(before.pose_valid && after.pose_valid);
    const double e_before = Compare(before.world_from_model, a.world_from_model).rotation_deg;
    const double e_after = Compare(after.world_from_model, a.world_from_model).rotation_deg;
    std::cout << "zoom " << zoom << ": the acquisition frame tracked " << e_before
              << " deg from its pose, anchored " << e_after << " deg; points moved up to "
              << moved_max * 1000 << " mm\n";
    // Measured 0.91 / 0.34 deg before (zoom 2.7 / 3), 0.09 / 0.05 after; points moved by up to
    // 1.7 mm. What is left: the triangulated points sit between rays that miss each other by up
    // to a few tenths of a mm, and the pose refinement fits the pixels, not the points (a second
    // anchoring measured the same).
    EXPECT_LT(e_after, 0.15) << zoom;
    EXPECT_GT(e_before, 0.2) << zoom;
    EXPECT_LT(moved_max, 0.005) << zoom;
  }
  // Anchoring needs the pose of the frame: before StartAt it is an error.
  testing::SimFaceScene scene("head_pose_sweep.json", 3.0);
  const testing::SimFaceScene::Frame first = scene.At(0);
  const FaceAcquisition a =
      AcquireFaceModel(first.images.left, first.images.right, first.cameras, Detector());
  ASSERT_TRUE(a.model.has_value());
  FaceTracker tracker(*a.model);
  EXPECT_THROW(tracker.AnchorModel(first.images.left, first.images.right, first.cameras),
               CheckError);
}

TEST(FaceTrackerTest, RejectsBadInput) {
  testing::SimFaceScene scene("look_at_cup.json", 3.0);
  const testing::SimFaceScene::Frame first = scene.At(0);
  const FaceAcquisition a =
      AcquireFaceModel(first.images.left, first.images.right, first.cameras, Detector());
  ASSERT_TRUE(a.model.has_value()) << a.error;
  FaceTracker tracker(*a.model);
  EXPECT_THROW(tracker.Process(cv::Mat(), first.images.right, first.cameras), CheckError);
  FaceModel broken = *a.model;
  broken.features[kMouthLeft].patch = cv::Mat();
  EXPECT_THROW(FaceTracker{broken}, CheckError);
  FaceTrackerOptions bad;
  bad.lost_reliability = 2.0;
  EXPECT_THROW(FaceTracker(*a.model, bad), CheckError);
}

}  // namespace
}  // namespace ag
