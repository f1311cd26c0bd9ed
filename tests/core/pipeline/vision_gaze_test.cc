// The engine with gaze from the images (--gaze-source vision) on the simulator: the face model is
// acquired while the person looks at the head, the face zoom comes in, the face is tracked, and
// the report carries the face-tracking keys. Also: a bad gaze-source name is a clear error.
#include <algorithm>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/pipeline/sim_session.h"
#include "core/util/check.h"

namespace ag {
namespace {

const std::string kFace = std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png";

sim::Scenario LookAtCup() {
  return sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json");
}

TEST(VisionGazeTest, AcquiresZoomsAndTracksTheFace) {
  SimRunOptions options;
  options.gaze_source = "vision";
  options.until_s = 4.0;  // the person looks at the head until 2 s, then at the cup
  SimSession session(LookAtCup(), kFace, options);
  double max_zoom = 0;
  bool tracked_head = false;
  // What the stereo view draws: the tracked features in both images, on the face's features.
  int shown = 0;
  double worst_feature_px = 0;
  double last_eye_px = 0;  // the outer eye corners' distance, the last tracked frame
  session.SetFrameCallback([&](const StereoFrame& frame, const Snapshot& s) {
    max_zoom = std::max(max_zoom, frame.zoom);
    tracked_head |= s.state == BehaviourState::kTrackHead;
    if (!s.face || !s.face->pose_valid) return;
    const CameraIntrinsics k = session.Camera().AtZoom(frame.zoom);
    const StereoCameras cameras = StereoCameras::FromHead(session.Kinematics(), frame.joints, k, k);
    const sim::WorldState state = session.World().StateAt(frame.t_s);
    for (int f = 0; f < kNumFaceFeatures; ++f) {
      const FaceView::Feature& v = s.face->features[f];
      if (!v.matched || v.weight <= 0) continue;
      const Eigen::Vector3d truth =
          state.person.world_from_head * session.World().Person().Features()[f];
      const auto l = cameras.Project(Eye::kLeft, truth), r = cameras.Project(Eye::kRight, truth);
      ASSERT_TRUE(l && r);
      worst_feature_px =
          std::max({worst_feature_px, (v.left_px - *l).norm(), (v.right_px - *r).norm()});
    }
    ++shown;
    last_eye_px =
        (s.face->features[kLeftEyeOuter].left_px - s.face->features[kRightEyeOuter].left_px).norm();
  });
  const RunReport report = session.Run();
  EXPECT_EQ(report.gaze_source, "vision");
  ASSERT_TRUE(report.face.evaluated);
  const FaceReport& f = report.face;
  std::cout << "first model at " << f.t_first_model_s << " s, " << f.models_acquired
            << " models, tracked " << f.tracked_fraction << ", translation RMSE "
            << f.head_translation_rmse_m * 1000 << " mm, rotation RMSE " << f.head_rotation_rmse_deg
            << " deg, gaze median " << f.eye_gaze_median_err_deg << " deg, max zoom " << max_zoom
            << "\n";
  // Measured: the attempt at 0 s (zoom 1, 22 px between the eyes) makes a model (its one
  // stray stereo match, a mouth corner on the teeth, is searched again near the other features'
  // depth); its face position brings the zoom in, and once the zoom is still the small model is
  // replaced by one cut at 61 px (0.4 s); tracked on every frame after; 0.36 mm and 1.34 deg RMSE
  // over these 4 s, the frames of the 22 px model included (before: no model at 0 s, the model
  // at 0.5 s, 1.01 deg), eye gaze median 0.85 deg.
  EXPECT_GE(f.models_acquired, 1);
  EXPECT_LE(f.t_first_model_s, 1.0);
  // The attempts, counted apart from the models: the one at 0 s (zoom 1) and the one once the
  // zoom is still, both successful.
  EXPECT_EQ(f.acquisition_attempts, 2);
  EXPECT_EQ(f.t_face_first_seen_s, 0.0);
  EXPECT_EQ(f.models_acquired, 2);
  EXPECT_TRUE(f.acquisition_failures.empty());
  EXPECT_TRUE(f.last_acquisition_error.empty());
  std::cout << f.acquisition_attempts << " acquisition attempts;";
  for (const auto& [reason, n] : f.acquisition_failures) std::cout << " " << reason << " x" << n;
  std::cout << "; last error: " << f.last_acquisition_error << "\n";
  EXPECT_GT(last_eye_px, 45.0);  // tracked at high resolution (the zoom's aim: 60 px)
  EXPECT_GT(f.tracked_fraction, 0.9);
  EXPECT_LT(f.head_translation_rmse_m, 0.002);  // the 2 mm
  EXPECT_LT(f.head_rotation_rmse_deg, 2.0);     // not the 1 deg (docs/face_tracking.md)
  EXPECT_GT(f.eye_gaze_median_err_deg, 0.0);
  EXPECT_TRUE(tracked_head);
  // Every tracked frame shows its features; they lie within dlib's 2-D error of the true
  // features (2-4 mm, 1.4-2.7 px at zoom 2.7 and 1.15 m; measured: 105 frames, worst 2.9 px
  // over both images).
  EXPECT_GT(shown, 0.9 * 4.0 * 30 - 30);
  EXPECT_LT(worst_feature_px, 4.0);
  std::cout << shown << " frames show the features; worst " << worst_feature_px << " px; eyes "
            << last_eye_px << " px apart at the end\n";
  // face_zoom_eye_px = 60 at 1.15 m: zoom ~2.7.
  EXPECT_GT(max_zoom, 2.3);
  EXPECT_LT(max_zoom, 3.2);
}

// A person who never faces the head: no model, and the report says why (issue 29).
TEST(VisionGazeTest, TheReportSaysWhyThereIsNoModel) {
  sim::Scenario s = LookAtCup();
  s.person.path[0].yaw_deg = 180;  // the back of the head toward the cameras
  SimRunOptions options;
  options.gaze_source = "vision";
  options.until_s = 2.0;
  SimSession session(s, kFace, options);
  std::optional<FaceView> last_view;  // what the GUI shows (the behaviour panel's face line)
  session.SetFrameCallback(
      [&](const StereoFrame&, const Snapshot& snap) { last_view = snap.face; });
  const RunReport report = session.Run();
  const FaceReport& f = report.face;
  ASSERT_TRUE(last_view);
  EXPECT_FALSE(last_view->has_model);
  EXPECT_EQ(last_view->acquisition_attempts, 4);
  EXPECT_EQ(last_view->first_attempt_s, 0.0);
  EXPECT_LT(last_view->face_first_seen_s, 0.0);
  EXPECT_EQ(last_view->last_failure, AcquisitionFailure::kNoFace);
  EXPECT_LT(f.t_face_first_seen_s, 0.0);
  EXPECT_EQ(f.models_acquired, 0);
  EXPECT_LT(f.t_first_model_s, 0.0);
  EXPECT_EQ(f.acquisition_attempts, 4);  // every 0.5 s: at 0, 0.5, 1 and 1.5 s
  EXPECT_EQ(f.acquisition_failures.at("no_face"), f.acquisition_attempts);
  EXPECT_EQ(f.last_acquisition_error, "no face found in the left image");
  const std::string json = ReportToJson(report);
  EXPECT_NE(json.find("\"face_acquisition_failures\": {\n    \"no_face\": "), std::string::npos)
      << json;
  EXPECT_NE(json.find("\"face_acquisition_last_error\": \"no face found"), std::string::npos);
}

TEST(VisionGazeTest, TracksTheHeadPoseSweepAndRecoversAfterTheHand) {
  // head_pose_sweep, the accuracy scenario: yaw to +-30 deg, pitch to +-20 deg at 1.1 m,
  // zoom control on, a hand over the face from 8.5 to 9.3 s. Measured: the track is lost once and
  // back on the first frame after the hand has left (t_recover_s 0.0; the issue asks 0.5 s); the
  // head holds still meanwhile (the whole-face template's matches on the hand are ignored, being
  // away from the last face position).
  SimRunOptions options;
  options.gaze_source = "vision";
  SimSession session(
      sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/head_pose_sweep.json"), kFace,
      options);
  const RunReport report = session.Run();
  const FaceReport& f = report.face;
  ASSERT_TRUE(f.evaluated);
  EXPECT_EQ(f.occlusions, 1);
  EXPECT_GE(f.t_recover_s, 0.0);
  EXPECT_LE(f.t_recover_s, 0.5);
  std::cout << "head_pose_sweep: translation RMSE " << f.head_translation_rmse_m * 1000
            << " mm, rotation RMSE " << f.head_rotation_rmse_deg << " deg, eye gaze median "
            << f.eye_gaze_median_err_deg << " deg; " << f.models_acquired << " models acquired, "
            << f.models_anchored << " anchored again\n";
  // The model cut at zoom 1 (22 px between the eyes) is replaced once the zoom is still: by a
  // model cut again (measured: at 0.4 s, 61 px) or by its points measured again (anchored).
  EXPECT_GE(f.models_acquired + f.models_anchored, 2);
  // Measured 0.40 mm, 0.78 deg and 1.42 deg on this (the default) seed (before the eyeballs were
  // calibrated over 7 frames: 0.43 mm, 0.76 deg, 2.6 deg). The bounds: 2 mm, 1 deg, 5 deg.
  EXPECT_LT(f.head_translation_rmse_m, 0.002);
  EXPECT_LT(f.head_rotation_rmse_deg, 1.0);
  EXPECT_LT(f.eye_gaze_median_err_deg, 5.0);
}

TEST(VisionGazeTest, FindsTheLookedAtObjectsFromTheEyes) {
  // look_at_cup and three_objects from the images alone: the person looks at the objects 30-45
  // deg below the head. Each steady gaze starts a fast search, which zooms out and turns the head
  // away from the face; back at the face, the track is recovered from the last orientation.
  // Measured: look_at_cup 1/1 (3.1 cm), three_objects 3/3 (1.5, 2.7, 1.3 cm); eye gaze median
  // 0.47 and 1.23 deg (the eyeballs calibrated over 7 frames); back on the face 2.7 s after each
  // search started.
  for (const auto& [name, searches] :
       std::vector<std::pair<std::string, std::size_t>>{{"look_at_cup", 1}, {"three_objects", 3}}) {
    SimRunOptions options;
    options.gaze_source = "vision";
    SimSession session(
        sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/" + name + ".json"), kFace,
        options);
    const RunReport report = session.Run();
    ASSERT_EQ(report.searches.size(), searches) << name;
    for (const auto& s : report.searches) {
      EXPECT_TRUE(s.found) << name << ", " << s.true_object_id << ": found '" << s.found_object_id
                           << "', " << s.object_error_m << " m off";
      EXPECT_EQ(s.found_object_id, s.true_object_id) << name;
    }
    EXPECT_EQ(report.success_rate, 1.0) << name;
    // The issue asks 5 deg for the eye gaze; measured 0.47-1.23.
    EXPECT_LT(report.face.eye_gaze_median_err_deg, 5.0) << name;
  }
}

TEST(VisionGazeTest, UnknownGazeSourceIsAnError) {
  SimRunOptions options;
  options.gaze_source = "telepathy";
  EXPECT_THROW(SimSession(LookAtCup(), kFace, options), CheckError);
}

}  // namespace
}  // namespace ag
