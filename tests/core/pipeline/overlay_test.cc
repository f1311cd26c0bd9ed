// The stereo overlay lands where the cameras see things; parameters are validated by descriptor.
#include <set>

#include <gtest/gtest.h>

#include "core/geometry/head_ik.h"
#include "core/pipeline/engine_parameters.h"
#include "core/pipeline/overlay.h"

namespace ag {
namespace {

TEST(OverlayTest, AFixatedPointIsAtBothImageCentresAndOnTheGazeLine) {
  const HeadKinematics kin(HeadGeometry::Default());
  const ZoomCameraModel camera = DefaultZoomCamera();
  const Eigen::Vector3d p(0.1, -0.2, 0.9);
  const auto ik = SolveFixationIk(kin, p);
  ASSERT_EQ(ik.status, IkStatus::kOk);
  Snapshot s;
  s.joints = ik.joints;
  s.fixation_target_m = p;
  const GazeLine line = GazeLine::FromPoints(Eigen::Vector3d(0.0, 0.0, 1.4), p);
  s.search_line = line;
  const double d = (p - line.origin_in_world).norm();
  s.ncc_curve = {{d - 0.1, 0.2}, {d, 0.9}, {d + 0.1, 0.4}};
  s.found_points_m = {p};
  const StereoOverlay o = ComputeOverlay(s, kin, camera, ZdfOptions(), 0.0, 1.0);
  for (const ImageOverlay* eye : {&o.left, &o.right}) {
    ASSERT_TRUE(eye->fixation_px.has_value());
    // IK converges to ~1e-9 rad; 0.01 px is far above that and far below anything visible.
    EXPECT_NEAR((*eye->fixation_px - Eigen::Vector2d(160, 120)).norm(), 0.0, 0.01);
    ASSERT_EQ(eye->candidates_px.size(), 3u);
    EXPECT_NEAR((eye->candidates_px[1].first - *eye->fixation_px).norm(), 0.0, 0.01);
    ASSERT_EQ(eye->found_px.size(), 1u);
    EXPECT_FALSE(eye->gaze_line_px.empty());
    EXPECT_DOUBLE_EQ(eye->fovea_radius_px, 100.0);  // the paper's 100 px at 320 px
  }
  EXPECT_DOUBLE_EQ(o.score_min, 0.2);
  EXPECT_DOUBLE_EQ(o.score_max, 0.9);
}

TEST(OverlayTest, PointsBehindTheCamerasAreLeftOut) {
  const HeadKinematics kin(HeadGeometry::Default());
  Snapshot s;
  s.fixation_target_m = Eigen::Vector3d(0, 0, -1.0);  // behind the head
  s.found_points_m = {Eigen::Vector3d(0, 0, -2.0), Eigen::Vector3d(0, 0, 1.0)};
  const StereoOverlay o = ComputeOverlay(s, kin, DefaultZoomCamera(), ZdfOptions());
  EXPECT_FALSE(o.left.fixation_px.has_value());
  EXPECT_EQ(o.left.found_px.size(), 1u);
  EXPECT_FALSE(o.left.face_px.has_value());  // no face seen yet (NaN)
}

TEST(OverlayTest, EachImageShowsItsOwnFaceMatchesAndPupils) {
  const HeadKinematics kin(HeadGeometry::Default());
  Snapshot s;
  FaceView face;
  face.pose_valid = true;
  face.features[kLeftEyeOuter] = {true, {100, 110}, {90, 111}, 0.8};
  face.features[kMouthLeft] = {true, {120, 150}, {108, 151}, 0.0};            // not used by the fit
  face.pupils_px[1] = {Eigen::Vector2d(104, 110), Eigen::Vector2d(94, 110)};  // the left eye's
  s.face = face;
  const StereoOverlay o = ComputeOverlay(s, kin, DefaultZoomCamera(), ZdfOptions());
  ASSERT_EQ(o.left.face_features_px.size(), 2u);  // unmatched features are not drawn
  ASSERT_EQ(o.right.face_features_px.size(), 2u);
  EXPECT_EQ(o.left.face_features_px[0].first, Eigen::Vector2d(100, 110));
  EXPECT_EQ(o.right.face_features_px[0].first, Eigen::Vector2d(90, 111));
  EXPECT_DOUBLE_EQ(o.left.face_features_px[0].second, 0.8);
  EXPECT_DOUBLE_EQ(o.right.face_features_px[1].second, 0.0);
  ASSERT_EQ(o.left.pupils_px.size(), 1u);
  EXPECT_EQ(o.left.pupils_px[0], Eigen::Vector2d(104, 110));
  EXPECT_EQ(o.right.pupils_px[0], Eigen::Vector2d(94, 110));
  EXPECT_TRUE(o.left.face_tracked);
  // Without gaze from the images: nothing of the face tracker.
  const StereoOverlay none = ComputeOverlay(Snapshot(), kin, DefaultZoomCamera(), ZdfOptions());
  EXPECT_TRUE(none.left.face_features_px.empty());
  EXPECT_TRUE(none.left.pupils_px.empty());
}

TEST(EngineParametersTest, KeysAreUniqueAndDefaultsLieInTheirRanges) {
  const EngineOptions defaults;
  std::set<std::string> keys;
  for (const auto& d : EngineParameters()) {
    EXPECT_TRUE(keys.insert(d.key).second) << d.key;
    const double v = GetEngineParameter(defaults, d.key);
    EXPECT_GE(v, d.min) << d.key;
    EXPECT_LE(v, d.max) << d.key;
  }
}

TEST(EngineParametersTest, RejectsOutOfRangeNanUnknownAndInconsistentValues) {
  EngineOptions o;
  std::string error;
  EXPECT_TRUE(SetEngineParameter(&o, "behaviour.steady.window_s", 2.0, &error)) << error;
  EXPECT_DOUBLE_EQ(o.behaviour.steady.window_s, 2.0);
  EXPECT_FALSE(SetEngineParameter(&o, "behaviour.steady.window_s", 100.0, &error));
  EXPECT_NE(error.find("outside"), std::string::npos) << error;
  EXPECT_FALSE(SetEngineParameter(&o, "behaviour.steady.window_s", std::nan(""), &error));
  EXPECT_FALSE(SetEngineParameter(&o, "no.such.key", 1.0, &error));
  EXPECT_NE(error.find("unknown"), std::string::npos);
  // In range on its own, but the segment would end before it starts.
  EXPECT_FALSE(SetEngineParameter(&o, "behaviour.line_end_m", 0.1, &error));
  EXPECT_NE(error.find("inconsistent"), std::string::npos);
  EXPECT_DOUBLE_EQ(o.behaviour.line_end_m, EngineOptions().behaviour.line_end_m);
  EXPECT_DOUBLE_EQ(o.behaviour.steady.window_s, 2.0);  // failures changed nothing
}

}  // namespace
}  // namespace ag
