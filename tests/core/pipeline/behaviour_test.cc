// The behaviour's state machine driven with synthetic frames and perfect motors (each frame's
// joints are the previous target), so the sequence of states is checked without rendering.
#include "core/pipeline/behaviour.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "core/geometry/rotation.h"

namespace ag {
namespace {

std::vector<std::string> StateSequence(const std::vector<EngineEvent>& events) {
  std::vector<std::string> out;
  for (const auto& e : events)
    if (e.name.rfind("state:", 0) == 0) out.push_back(e.name.substr(6));
  return out;
}

TEST(BehaviourTest, TracksTheHeadSearchesOnSteadyGazeShowsAndReturns) {
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();
  world_from_base.translation() = Eigen::Vector3d(0, 1.2, 0);
  const HeadKinematics kin(HeadGeometry::Default(), world_from_base);
  BehaviourOptions options;
  options.show_s = 0.5;
  for (SearchMethod method : {SearchMethod::kFast, SearchMethod::kStepping}) {
    options.search = method;
    Behaviour b(kin, DefaultZoomCamera(), options);
    cv::Mat image(240, 320, CV_8UC3);
    cv::randu(image, 0, 255);
    StereoFrame frame;
    frame.left = image;
    frame.right = image;
    const Eigen::Vector3d face(0.0, 1.22, 1.15);
    const Eigen::Vector3d gaze = GazeDirectionFromYawPitch(DegToRad(10), DegToRad(-40));
    std::optional<JointTarget> target;
    double t = 0;
    for (int n = 0; n < 30 * 12; ++n, t = n / 30.0) {
      std::vector<GazeSample> samples;
      for (int k = 0; k < 2; ++k) samples.push_back({t + k / 60.0, face, gaze, 0.9});
      frame.index = n;
      frame.t_s = t;
      if (target) frame.joints = target->joints;  // perfect motors: settled on every frame
      target = b.OnFrame(frame, samples);
      ASSERT_TRUE(n == 0 || target.has_value()) << "frame " << n;
    }
    const auto states = StateSequence(b.Events());
    // The gaze is steady from the start: the search begins as soon as the window is full; after
    // the return the window is full and steady but the fixation was searched: WaitSteadyGaze.
    const std::vector<std::string> expected = {"TrackHead",     "ToLineStart",  "SearchLine",
                                               "ShowObject",    "ReturnToFace", "TrackHead",
                                               "WaitSteadyGaze"};
    std::string all;
    for (const auto& e : b.Events()) all += e.name + "@" + std::to_string(e.t_s) + " ";
    ASSERT_GE(states.size(), expected.size()) << SearchMethodName(method) << ": " << all;
    EXPECT_TRUE(std::equal(expected.begin(), expected.end(), states.begin()))
        << SearchMethodName(method);
    // One search only: the same fixation is not searched again until the gaze moves.
    ASSERT_EQ(b.Searches().size(), 1u);
    const SearchRecord& r = b.Searches()[0];
    EXPECT_TRUE(r.completed);
    EXPECT_NEAR(r.t_steady_s, 2.95, 0.05);  // the 3 s window fills (98%) at t = 2.94 s
    EXPECT_GE(r.found_d_m, options.line_start_m);
    EXPECT_LE(r.found_d_m, options.line_end_m);
    EXPECT_TRUE(r.line.direction_in_world.isApprox(gaze, 1e-9));
    if (method == SearchMethod::kStepping) {
      EXPECT_EQ(r.ncc_curve.size(), 67u);
    }
  }
}

// Steady on line A, a burst of gaze noise after the search (gaze from the images drops out while
// the head looks away), steady on A again, then on line B: A is searched once, B once.
std::vector<SearchRecord> SearchesWithANoiseBurst(double repeat_search_deg,
                                                  std::vector<EngineEvent>* events) {
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();
  world_from_base.translation() = Eigen::Vector3d(0, 1.2, 0);
  const HeadKinematics kin(HeadGeometry::Default(), world_from_base);
  BehaviourOptions options;
  options.show_s = 0.5;
  options.repeat_search_deg = repeat_search_deg;
  Behaviour b(kin, DefaultZoomCamera(), options);
  cv::Mat image(240, 320, CV_8UC3);
  cv::randu(image, 0, 255);
  StereoFrame frame;
  frame.left = frame.right = image;
  const Eigen::Vector3d face(0.0, 1.22, 1.15);
  const Eigen::Vector3d a = GazeDirectionFromYawPitch(DegToRad(10), DegToRad(-40));
  const Eigen::Vector3d c = GazeDirectionFromYawPitch(DegToRad(-25), DegToRad(-35));
  std::optional<JointTarget> target;
  for (int n = 0; n < 30 * 24; ++n) {
    const double t = n / 30.0;
    Eigen::Vector3d g = t < 11.0 ? a : c;
    if (t >= 5.0 && t < 6.0)  // the noise burst
      g = GazeDirectionFromYawPitch(DegToRad(n % 2 ? 40 : -20), DegToRad(n % 3 ? -10 : -60));
    frame.index = n;
    frame.t_s = t;
    if (target) frame.joints = target->joints;
    target = b.OnFrame(frame, {{t, face, g, 0.9}});
  }
  *events = b.Events();
  return b.Searches();
}

TEST(BehaviourTest, TheSameFixationIsSearchedOnce) {
  std::vector<EngineEvent> events;
  const auto searches = SearchesWithANoiseBurst(5.0, &events);
  ASSERT_EQ(searches.size(), 2u);
  EXPECT_GT(searches[1].t_steady_s, 11.0);  // the second search is line B's
  EXPECT_TRUE(std::any_of(events.begin(), events.end(),
                          [](const EngineEvent& e) { return e.name == "search_skipped"; }));
  // Without the rule, A is searched again after the burst.
  EXPECT_EQ(SearchesWithANoiseBurst(0.0, &events).size(), 3u);
}

TEST(BehaviourTest, IdleWithoutGaze) {
  const HeadKinematics kin;
  Behaviour b(kin, DefaultZoomCamera(), BehaviourOptions());
  StereoFrame frame;
  frame.left = frame.right = cv::Mat(240, 320, CV_8UC3, cv::Scalar(100, 100, 100));
  frame.joints.pan_rad = 0.1;
  // Idle holds the head at its default pose: where it was on the first frame.
  const auto target = b.OnFrame(frame, {});
  ASSERT_TRUE(target.has_value());
  EXPECT_EQ(target->joints.AsVector(), frame.joints.AsVector());
  EXPECT_EQ(b.State(), BehaviourState::kIdle);
  BehaviourOptions bad;
  bad.line_end_m = 0.1;  // before the start
  EXPECT_THROW(Behaviour(kin, DefaultZoomCamera(), bad), std::runtime_error);
}

}  // namespace
}  // namespace ag
