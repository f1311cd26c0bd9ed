// Model acquisition on the simulator: dlib finds the face in the rendered left image, every
// feature is stereo-matched along its epipolar line, and the triangulated features and eyeball
// centres land near the simulator's ground truth; clicked points give the same; bad input is a
// clear error.
#include <iostream>

#include <gtest/gtest.h>

#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>
#include "core/geometry/head_ik.h"
#include "core/sim/evaluation_scenes.h"
#include "core/sim/stereo_rig.h"
#include "core/vision/face_acquisition.h"

namespace ag {
namespace {

struct SimFrame {
  sim::StereoImages images;
  StereoCameras cameras;
  sim::WorldState state;
};

class FaceAcquisitionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { detector_ = new FaceLandmarkDetector(); }
  static void TearDownTestSuite() { delete detector_; }

  // look_at_cup at t = 0 (the person looks at the head, 1.15 m away), the head fixating the face.
  // `person_m` and `seed`, when given, move the person and reseed the sensor noise.
  SimFrame Render(double zoom, const Eigen::Vector3d* person_m = nullptr, unsigned seed = 0,
                  double image_sigma = -1) {
    sim::Scenario s =
        sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json");
    if (person_m) s.person.path[0].position_m = *person_m;
    if (seed) s.seed = seed;
    if (image_sigma >= 0) s.noise.image_sigma = image_sigma;
    world_ = std::make_unique<sim::World>(s, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
    const HeadKinematics kin = sim::ScenarioKinematics(s);
    sim::StereoRig rig(*world_, kin, sim::ScenarioCamera(s));
    SimFrame f;
    f.state = world_->StateAt(0.0);
    const IkResult ik = SolveFixationIk(kin, f.state.person.HeadOrigin());
    f.images = rig.Render(0.0, ik.joints, zoom, 0);
    f.cameras = StereoCameras::FromHead(kin, ik.joints, rig.Intrinsics(zoom), rig.Intrinsics(zoom));
    return f;
  }
  Eigen::Vector3d TrueFeature(const SimFrame& f, int feature) const {
    return f.state.person.world_from_head * world_->Person().Features()[feature];
  }

  static FaceLandmarkDetector* detector_;
  std::unique_ptr<sim::World> world_;
};
FaceLandmarkDetector* FaceAcquisitionTest::detector_ = nullptr;

TEST_F(FaceAcquisitionTest, AutomaticAcquisitionAtZoom3MatchesGroundTruth) {
  // Zoom 3: the outer eye corners ~65 px apart, 21 px patches.
  const SimFrame f = Render(3.0);
  const FaceAcquisition a = AcquireFaceModel(f.images.left, f.images.right, f.cameras, *detector_);
  ASSERT_TRUE(a.model.has_value()) << a.error;
  EXPECT_EQ(a.model->acquisition, "automatic");
  for (int i = 0; i < kNumFaceFeatures; ++i) {
    const StereoFeature& m = a.features[i];
    SCOPED_TRACE(FaceFeatureName(i));
    // Measured 0.90 (mouth) to 0.99 (eye corners) with the slanted, masked patches.
    EXPECT_GT(m.right_ncc, 0.85);
    // dlib's landmark lies up to ~1.8 px from the simulator's feature, and the stereo match finds
    // that same spot: compare the disparity, not the position. Measured at most 0.67 px; 1 px is
    // 2.4 mm of depth here.
    const Eigen::Vector3d truth = TrueFeature(f, i);
    const Eigen::Vector2d tl = *f.cameras.Project(Eye::kLeft, truth);
    const Eigen::Vector2d tr = *f.cameras.Project(Eye::kRight, truth);
    EXPECT_LT(std::abs((m.right_px - tr).x() - (m.left_px - tl).x()), 1.0);
    // 3-D: dlib's 2-D error (2.5 mm per 1.8 px here) plus depth; measured at most 4.1 mm.
    EXPECT_LT((m.point_m - truth).norm(), 0.005);
  }
  // Eyeball centres: 11 mm behind the corners' midpoint; measured 2.7 mm from the simulator's.
  const Eigen::Vector3d eye = f.state.person.world_from_head * world_->Person().RightEyeCentre();
  EXPECT_LT((a.world_from_model * a.model->right_eyeball_m - eye).norm(), 0.005);
  const Eigen::Vector3d eye_l = f.state.person.world_from_head * world_->Person().LeftEyeCentre();
  EXPECT_LT((a.world_from_model * a.model->left_eyeball_m - eye_l).norm(), 0.005);
  // The model frame's origin is the eye corners' mean, its x axis toward the person's left.
  EXPECT_GT(a.world_from_model.linear().col(0).dot(f.state.person.world_from_head.linear().col(0)),
            0.99);
  EXPECT_TRUE(a.model->Check()) << a.model->Problem();
}

TEST_F(FaceAcquisitionTest, ClickedPointsGiveAManualModel) {
  // Points clicked exactly on the features: only the stereo match remains, off by up to ~1 px of
  // disparity on the curved mouth corners. Measured 0.06-4.0 mm, mostly in depth.
  const SimFrame f = Render(3.0);
  std::array<Eigen::Vector2d, kNumFaceFeatures> clicks;
  for (int i = 0; i < kNumFaceFeatures; ++i)
    clicks[i] = *f.cameras.Project(Eye::kLeft, TrueFeature(f, i));
  const FaceAcquisition a =
      AcquireFaceModelAt(f.images.left, f.images.right, f.cameras, clicks, cv::Rect(), "manual");
  ASSERT_TRUE(a.model.has_value()) << a.error;
  EXPECT_EQ(a.model->acquisition, "manual");
  for (int i = 0; i < kNumFaceFeatures; ++i) {
    EXPECT_LT((a.features[i].point_m - TrueFeature(f, i)).norm(), 0.005) << FaceFeatureName(i);
  }
  EXPECT_GT(a.face_box_left.area(), 0);
}

TEST_F(FaceAcquisitionTest, AtZoom1TheModelIsCoarse) {
  // Zoom 1: the eyes ~22 px apart, 9 px patches found by dlib after a 4x upsample. Each pixel is
  // 4 mm on the face: measured 2.6-5.9 mm from the truth, so 8 mm. The engine zooms in to
  // acquire; this is the fallback.
  const SimFrame wide = Render(1.0);
  const FaceAcquisition a =
      AcquireFaceModel(wide.images.left, wide.images.right, wide.cameras, *detector_);
  ASSERT_TRUE(a.model.has_value()) << a.error;
  for (int i = 0; i < kNumFaceFeatures; ++i)
    EXPECT_LT((a.features[i].point_m - TrueFeature(wide, i)).norm(), 0.008) << FaceFeatureName(i);
}

// A frontal face 1.26 m away at zoom 1 (a 31 px detector box) scores just under dlib's threshold
// of 0 even at 4x, whatever the frame (its sub-pixel placement decides, issue 29): without weak
// candidates nothing is found and the head never zooms in; with them (the default, down to -0.4)
// the acquisition goes on to the stereo match and makes a model (measured: score -0.061).
TEST_F(FaceAcquisitionTest, AFaceAtTheDetectorsLimitIsAWeakCandidate) {
  const Eigen::Vector3d person(0.087, 0.0, 1.256);
  const SimFrame f = Render(1.0, &person, 688, 1.56);
  FaceAcquisitionOptions strict;
  strict.weak_detection_score = 0.0;
  const FaceAcquisition none =
      AcquireFaceModel(f.images.left, f.images.right, f.cameras, *detector_, strict);
  EXPECT_FALSE(none.model);
  EXPECT_EQ(none.error, "no face found in the left image");

  const FaceAcquisitionOptions defaults;
  const auto weak = DetectFaceFeatures(f.images.left, *detector_, defaults);
  ASSERT_TRUE(weak);
  EXPECT_TRUE(weak->weak);
  EXPECT_LT(weak->score, 0.0);
  EXPECT_GE(weak->score, defaults.weak_detection_score);
  // The box is on the true face: the eyes' projections inside it.
  const StereoCameras& c = f.cameras;
  for (const Eigen::Vector3d& eye :
       {f.state.person.world_from_head * world_->Person().RightEyeCentre(),
        f.state.person.world_from_head * world_->Person().LeftEyeCentre()}) {
    const auto px = c.left.Project(c.world_from_left.inverse() * eye);
    ASSERT_TRUE(px);
    EXPECT_TRUE(
        weak->box.contains(cv::Point(static_cast<int>(px->x()), static_cast<int>(px->y()))));
  }
  const FaceAcquisition a =
      AcquireFaceModel(f.images.left, f.images.right, f.cameras, *detector_, defaults);
  EXPECT_GT(a.face_box_left.width, 20);  // where the face is, model or not
  std::cout << "weak candidate " << weak->score << ": " << (a.model ? "a model" : a.error) << "\n";
  ASSERT_TRUE(a.model) << a.error;
}

// No weak candidate where there is no face: distractors_only (a swinging checkered ball and a
// skin-coloured poster, no person) and the walking scene's red brick wall, at zoom 1 and 3.
TEST_F(FaceAcquisitionTest, NoWeakCandidateWhereThereIsNoFace) {
  for (const char* name : {"distractors_only", "walk_brick_wall"}) {
    sim::Scenario s =
        sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/" + name + ".json");
    s.person.present = false;
    const sim::World world(s, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
    const HeadKinematics kin = sim::ScenarioKinematics(s);
    sim::StereoRig rig(world, kin, sim::ScenarioCamera(s));
    for (double zoom : {1.0, 3.0})
      for (double t : {0.0, 1.0, 2.0}) {
        const cv::Mat left =
            rig.Render(t, sim::InitialJoints(world, kin), zoom, static_cast<int>(t * 30)).left;
        EXPECT_TRUE(
            detector_->Detect(left, 2, FaceAcquisitionOptions().weak_detection_score).empty())
            << name << " zoom " << zoom << " t " << t;
      }
  }
}

// An evaluation scene (core/sim/evaluation_scenes.h) at time t, the head fixating the true face
// (midway between the inner eye corners) at `zoom`, as bench/acquisition_probe does.
struct EvaluationFrame {
  sim::StereoImages images;
  StereoCameras cameras;
  std::array<Eigen::Vector3d, kNumFaceFeatures> truth;
};
EvaluationFrame RenderEvaluation(unsigned seed, double t, double zoom) {
  const sim::Scenario s = sim::EvaluationScene(seed);
  const sim::World world(s, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
  const HeadKinematics kin = sim::ScenarioKinematics(s);
  sim::StereoRig rig(world, kin, sim::ScenarioCameras(s));
  const sim::WorldState st = world.StateAt(t);
  EvaluationFrame out;
  for (int i = 0; i < kNumFaceFeatures; ++i)
    out.truth[i] = st.person.world_from_head * world.Person().Features()[i];
  const JointState q =
      SolveFixationIk(kin, 0.5 * (out.truth[kRightEyeInner] + out.truth[kLeftEyeInner])).joints;
  out.images = rig.Render(t, q, zoom, 7);
  out.cameras = StereoCameras::FromHead(kin, q, rig.Intrinsics(Eye::kLeft, zoom),
                                        rig.Intrinsics(Eye::kRight, zoom));
  return out;
}

// One feature's best unwarped stereo match can be another part of the face: on the evaluation's
// tuning scene 5 at 0.5 s (zoom 2.7, the person 1.2 m away, an 86 px face) the smiling mouth's
// right corner matched 30 px along the line, on the teeth, 200 mm off in depth; the model frame
// that the slant warps rely on turned with it, every feature then correlated 0.45-0.9, and the
// acquisition failed (issue 29; measured with max_feature_depth_spread_m off). Searched again
// within 8 cm of the other features' depth, it matches; measured: every point 0.7-5.7 mm from the
// truth, ncc 0.91-0.99.
TEST_F(FaceAcquisitionTest, AFeatureMatchedOnAnotherPartOfTheFaceIsSearchedAgain) {
  const EvaluationFrame f = RenderEvaluation(5, 0.5, 2.7);
  const FaceAcquisition a = AcquireFaceModel(f.images.left, f.images.right, f.cameras, *detector_);
  ASSERT_TRUE(a.model) << a.error;
  for (int i = 0; i < kNumFaceFeatures; ++i) {
    // dlib's 2-D error (up to ~1.5 px, 2.5 mm here) plus a pixel of disparity (5 mm of depth).
    EXPECT_LT((a.features[i].point_m - f.truth[i]).norm(), 0.008) << FaceFeatureName(i);
    EXPECT_GT(a.features[i].right_ncc, 0.85) << FaceFeatureName(i);
  }
  FaceAcquisitionOptions bad;
  bad.max_feature_depth_spread_m = 0;
  EXPECT_FALSE(bad.Check());
}

// The slant search must not choose a plane on which the left image's pixels land as a strongly
// sheared footprint: on tuning scene 176 the left outer eye corner's best slant did, and every
// attempt at zoom 1, 2 and 2.7 failed the model's own check ("pixel axes ... not parallel"),
// although all six points lay within 8 mm of the truth (issue 29: the one miss of 200 tuning
// scenes). Such slants are skipped; the model is acquired (an acquired model has passed its
// check).
TEST_F(FaceAcquisitionTest, NoSlantThatShearsThePatchBeyondTheModelsCheck) {
  for (double zoom : {1.0, 2.7}) {
    const EvaluationFrame f = RenderEvaluation(176, 0.5, zoom);
    const FaceAcquisition a =
        AcquireFaceModel(f.images.left, f.images.right, f.cameras, *detector_);
    ASSERT_TRUE(a.model) << "zoom " << zoom << ": " << a.error;  // failed before (checked)
    for (int i = 0; i < kNumFaceFeatures; ++i)  // zoom 1: 4 mm a pixel, so 1 cm
      EXPECT_LT((a.features[i].point_m - f.truth[i]).norm(), 0.010) << FaceFeatureName(i);
  }
}

TEST_F(FaceAcquisitionTest, BadInputIsAClearError) {
  const SimFrame f = Render(3.0);
  std::array<Eigen::Vector2d, kNumFaceFeatures> clicks;
  clicks.fill(Eigen::Vector2d(-5, 10));
  FaceAcquisition bad =
      AcquireFaceModelAt(f.images.left, f.images.right, f.cameras, clicks, cv::Rect(), "manual");
  EXPECT_FALSE(bad.model.has_value());
  EXPECT_NE(bad.error.find("outside"), std::string::npos) << bad.error;
  clicks.fill(Eigen::Vector2d(std::nan(""), 10));
  bad = AcquireFaceModelAt(f.images.left, f.images.right, f.cameras, clicks, cv::Rect(), "manual");
  EXPECT_FALSE(bad.model.has_value());
  // All six clicks on one spot: no face shape.
  clicks.fill(Eigen::Vector2d(160, 120));
  bad = AcquireFaceModelAt(f.images.left, f.images.right, f.cameras, clicks, cv::Rect(), "manual");
  EXPECT_FALSE(bad.model.has_value());
  const cv::Mat blank(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
  bad = AcquireFaceModel(blank, blank, f.cameras, *detector_);
  EXPECT_FALSE(bad.model.has_value());
  EXPECT_NE(bad.error.find("no face"), std::string::npos) << bad.error;
  bad = AcquireFaceModel(cv::Mat(), blank, f.cameras, *detector_);
  EXPECT_FALSE(bad.model.has_value());
}

}  // namespace
}  // namespace ag

namespace ag {
namespace {

// A real photograph: the automatic acquisition's feature finding (dlib) against positions marked
// by hand (tests/data/astronaut_features.json says how).
TEST(FaceAcquisitionPhotoTest, FindsTheHandMarkedFeaturesOnTheAstronautPhoto) {
  const std::string data = std::string(AG_TEST_DATA_DIR) + "/astronaut_features.json";
  cv::FileStorage marks(data, cv::FileStorage::READ | cv::FileStorage::FORMAT_JSON);
  ASSERT_TRUE(marks.isOpened()) << data;
  const cv::Mat photo = cv::imread(std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
  ASSERT_FALSE(photo.empty());
  const FaceLandmarkDetector detector;
  const auto found = DetectFaceFeatures(photo, detector);
  ASSERT_TRUE(found.has_value());
  // The outer eye corners are ~63 px apart in this 512x512 photo; the hand marks and dlib differ
  // by 1.1-3.4 px (the mouth corners most, where the lip line fades). Tolerance 4 px: 6% of the
  // eye distance, under the 0.1 inter-ocular error that landmark benchmarks count as a failure.
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    const cv::FileNode p = marks["features_px"][FaceFeatureName(f)];
    ASSERT_TRUE(p.isSeq() && p.size() == 2) << FaceFeatureName(f);
    const Eigen::Vector2d hand(static_cast<double>(p[0]), static_cast<double>(p[1]));
    const double err = (found->px[f] - hand).norm();
    ::testing::Test::RecordProperty(std::string(FaceFeatureName(f)) + "_err_px",
                                    std::to_string(err));
    EXPECT_LT(err, 4.0) << FaceFeatureName(f) << " at " << found->px[f].transpose();
  }
}

}  // namespace
}  // namespace ag
