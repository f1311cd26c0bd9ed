// Ties the simulator to real detectors: dlib's HOG face detector and 68-landmark predictor, run on
// the rendered left image of look_at_cup, must find the face and put the four eye corners and two
// mouth corners near the simulator's projected ground truth.
#include <gtest/gtest.h>

#include "core/sim/ground_truth.h"
#include "core/sim/stereo_rig.h"
#include "core/vision/face_landmarks.h"

namespace ag::sim {
namespace {

double MaxFeatureErrorPx(int width, int upsample) {
  Scenario s = LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json");
  s.width = width;
  s.height = width * 3 / 4;
  const World world(s, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
  const HeadKinematics kin = ScenarioKinematics(s);
  StereoRig rig(world, kin, ScenarioCamera(s));
  const JointState q = InitialJoints(world, kin);
  const StereoImages images = rig.Render(0.0, q, 1.0, 0);
  const CameraIntrinsics k = rig.Intrinsics(1.0);
  const FrameTruth truth = ComputeTruth(world, world.StateAt(0.0), 0, kin, q, 1.0, k, k);
  static const FaceLandmarkDetector detector;
  const auto faces = detector.Detect(images.left, upsample);
  EXPECT_EQ(faces.size(), 1u) << "at " << width;
  if (faces.empty()) return 1e9;
  double worst = 0;
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    EXPECT_TRUE(truth.left.features[f].in_image);
    const Eigen::Vector2d found = faces[0].landmarks[FaceFeatureIbugIndex(f)];
    const double err = (found - truth.left.features[f].pixel).norm();
    ::testing::Test::RecordProperty(
        std::string(FaceFeatureName(f)) + "_err_px_" + std::to_string(width), std::to_string(err));
    worst = std::max(worst, err);
  }
  return worst;
}

TEST(FaceRenderTest, DlibFindsTheRenderedFeaturesAt640x480) {
  // The face is ~60 px wide at 1.15 m, under dlib HOG's ~80 px minimum: one 2x upsample.
  // Tolerance 3 px (the issue's); measured about 1.2 px at worst.
  EXPECT_LT(MaxFeatureErrorPx(640, 1), 3.0);
}

TEST(FaceRenderTest, DlibFindsTheRenderedFeaturesAt320x240) {
  // The same scene at half the resolution with two 2x upsamples. Tolerance 1.5 px (half of the 3 px
  // at 640x480 in the same angular units); measured about 0.8 px.
  EXPECT_LT(MaxFeatureErrorPx(320, 2), 1.5);
}

}  // namespace
}  // namespace ag::sim
