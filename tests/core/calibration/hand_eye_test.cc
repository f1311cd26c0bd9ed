// The kinematic calibration on synthetic views with a known truth: a head whose cameras sit off
// their nominal mounts, a still ChArUco board at three stations (0.6-1.0 m), corners with
// detector-sized noise and joint readings quantised like a Dynamixel encoder's (4096 counts per
// turn). Measured on seed 1: mounts within 0.015 deg and 0.5 mm (one station: 0.04 deg and
// 2 mm; without refining the readings, 0.19 deg and 4 mm).
#include "core/calibration/hand_eye.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "core/calibration/board.h"
#include "core/calibration/procedure.h"
#include "core/geometry/head_ik.h"
#include "core/geometry/rotation.h"

namespace ag::calib {
namespace {

HeadGeometry TrueHead() {
  HeadGeometry g = HeadGeometry::Default();
  g.baseline_m = 0.3012;
  g.vergence_forward_m = 0.004;
  g.left_camera_offset_m = {0.0015, -0.001, 0.031};
  g.left_camera_rotation = Eigen::Vector3d(0.3, 0.5, -0.4) * kPi / 180.0;
  g.right_camera_offset_m = {-0.001, 0.0008, 0.029};
  g.right_camera_rotation = Eigen::Vector3d(0.3, -0.6, 0.5) * kPi / 180.0;
  return g;
}

CameraIntrinsics Camera() {
  CameraIntrinsics k;
  k.fx = 282.0, k.fy = 283.0, k.cx = 166.0, k.cy = 116.5, k.k1 = -0.12;
  return k;
}

double Quantise(double rad) {
  const double count = 2.0 * kPi / 4096.0;
  return std::round(rad / count) * count;
}

struct Synthetic {
  std::vector<KinematicView> left, right;
  std::map<int, Eigen::Isometry3d> base_from_board;
};

// The board still at two stations, 1.0 m and 0.6 m ahead, turned a little; at each, views at the
// plan's joint states around the fixation of its centre; `noise_px` Gaussian corner noise.
Synthetic MakeViews(const HeadGeometry& truth, double noise_px, unsigned seed,
                    double pan_shift_deg = 0.0) {
  const BoardSpec spec = ParseBoardSpec("charuco:11x8:0.045:0.034:4X4_50");
  const HeadKinematics kin(truth);
  Synthetic s;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_px);
  const CameraIntrinsics k = Camera();
  const std::vector<cv::Point3f> corners = spec.CornerPoints();
  struct Station {
    Eigen::Vector3d centre;
    double turn_x_deg, turn_y_deg;
  };
  const Station stations[] = {
      {{0.0, 0.1, 1.0}, 8.0, -6.0}, {{0.05, 0.05, 0.6}, -10.0, 12.0}, {{-0.05, 0.15, 0.8}, 5.0, 15.0}};
  for (int station = 0; station < 3; ++station) {
    const Station& st = stations[station];
    Eigen::Isometry3d board = Eigen::Isometry3d::Identity();
    // Board frame: x right and y down as the head sees it, z away from the head.
    board.linear() = Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix() *
                     RotX(DegToRad(st.turn_x_deg)) * RotY(DegToRad(st.turn_y_deg));
    board.translation() =
        st.centre - board.linear() * Eigen::Vector3d(0.5 * 11 * 0.045, 0.5 * 8 * 0.045, 0);
    s.base_from_board[station] = board;
    const auto home = SolveFixationIk(kin, st.centre);
    EXPECT_TRUE(home.ok()) << IkStatusName(home.status) << " " << home.message;
    int index = 0;
    for (JointState q : KinematicJointPlan(home.joints)) {
      q.pan_rad += DegToRad(pan_shift_deg);
      JointState reading = q;
      for (int j = 0; j < kNumJoints; ++j)
        reading[static_cast<Joint>(j)] = Quantise(q[static_cast<Joint>(j)]);
      for (Eye eye : {Eye::kLeft, Eye::kRight}) {
        KinematicView v;
        v.name = std::string(eye == Eye::kLeft ? "left" : "right") + std::to_string(station) +
                 "_" + std::to_string(index);
        v.eye = eye;
        v.joints = reading;
        v.station = station;
        const Eigen::Isometry3d cam = kin.WorldFromCamera(q, eye).inverse() * board;
        for (const cv::Point3f& o : corners) {
          const auto px = k.Project(cam * Eigen::Vector3d(o.x, o.y, o.z));
          if (!px || px->x() < 2 || px->y() < 2 || px->x() > k.width - 3 ||
              px->y() > k.height - 3)
            continue;
          v.image_points.emplace_back(px->x() + noise(rng), px->y() + noise(rng));
          v.object_points.push_back(o);
        }
        (eye == Eye::kLeft ? s.left : s.right).push_back(v);
      }
      ++index;
    }
  }
  return s;
}

std::vector<KinematicView> Both(const Synthetic& s) {
  std::vector<KinematicView> all = s.left;
  all.insert(all.end(), s.right.begin(), s.right.end());
  return all;
}

TEST(HandEyeTest, RecoversTheMountsAndTheBaselineFromNoisyViews) {
  const HeadGeometry truth = TrueHead();
  // The targets: camera-to-joint rotation within 0.1 deg and translation within 1 mm.
  // Three seeds of 0.3 px corner noise (the rendered corners' measured noise is 0.28-0.50 px).
  for (unsigned seed : {1u, 2u, 3u}) {
    const Synthetic s = MakeViews(truth, 0.3, seed);
    const HandEyeResult r =
        CalibrateHandEye(Both(s), {Camera(), Camera()}, HeadGeometry::Default());
    // Per corner, 0.3 px in x and in y is 0.42 px; the joint quantisation adds about 0.05 px.
    EXPECT_LT(r.rms_px, 0.52) << "seed " << seed;
    EXPECT_GT(r.start_rms_px, r.rms_px);
    for (Eye eye : {Eye::kLeft, Eye::kRight}) {
      const MountError e = CameraMountError(r.geometry, truth, eye);
      EXPECT_LT(e.rotation_deg, 0.1) << "seed " << seed;
      EXPECT_LT(e.translation_m, 1e-3) << "seed " << seed;
    }
    EXPECT_NEAR(r.geometry.baseline_m, truth.baseline_m, 1e-3) << "seed " << seed;
    // The nominal geometry is 1.5-2 mm and 0.6-0.8 deg off: the calibration must matter.
    const MountError nominal = CameraMountError(HeadGeometry::Default(), truth, Eye::kLeft);
    EXPECT_GT(nominal.rotation_deg, 0.5);
  }
}

TEST(HandEyeTest, AFocalLengthOffByAFewTenthsOfAPercentIsRefinedNotBlamedOnTheMount) {
  // The zoom calibration leaves each camera's focal length 0.08-0.17 % off on the simulator (the
  // target is 0.3 %), the left and the right in different directions. Given such focal lengths,
  // the fit that holds them moves the cameras along their optical axes; refining them pins them.
  const HeadGeometry truth = TrueHead();
  const Synthetic s = MakeViews(truth, 0.3, 1);
  CameraIntrinsics left = Camera(), right = Camera();
  left.fx *= 1.0015, left.fy *= 1.0015;
  right.fx *= 0.9985, right.fy *= 0.9985;
  HandEyeOptions held;
  held.refine_focal = false;
  const HandEyeResult h = CalibrateHandEye(Both(s), {left, right}, HeadGeometry::Default(), held);
  const HandEyeResult r = CalibrateHandEye(Both(s), {left, right}, HeadGeometry::Default());
  double held_worst = 0, refined_worst = 0;
  for (Eye eye : {Eye::kLeft, Eye::kRight}) {
    held_worst = std::max(held_worst, CameraMountError(h.geometry, truth, eye).translation_m);
    refined_worst = std::max(refined_worst, CameraMountError(r.geometry, truth, eye).translation_m);
  }
  // Measured: 1.68 mm held, 0.53 mm refined (seed 1); the target is 1 mm.
  EXPECT_GT(held_worst, 2 * refined_worst);
  EXPECT_LT(refined_worst, 0.8e-3);
  // The focal lengths move toward the truth (measured: from 0.15 % off to 0.02 % and 0.08 %): they
  // are only weakly observable against the boards' distances, but what is left no longer moves
  // the mounts.
  for (int e = 0; e < 2; ++e) {
    const double given = (e == 0 ? left : right).fx / Camera().fx - 1;
    EXPECT_LT(std::abs(r.intrinsics[e].fx / Camera().fx - 1), 0.7 * std::abs(given)) << e;
    EXPECT_LT(std::abs(r.intrinsics[e].fy / Camera().fy - 1), 0.7 * std::abs(given)) << e;
    EXPECT_EQ(r.intrinsics[e].cx, Camera().cx);  // the principal point and k1 are held
    EXPECT_EQ(r.intrinsics[e].k1, Camera().k1);
  }
  EXPECT_EQ(h.intrinsics[0].fx, left.fx);
}

TEST(HandEyeTest, ValidationAtNewJointsSeesTheCalibratedHeadAsConsistent) {
  const HeadGeometry truth = TrueHead();
  const Synthetic fit = MakeViews(truth, 0.3, 4);
  const HandEyeResult r = CalibrateHandEye(Both(fit), {Camera(), Camera()}, HeadGeometry::Default());
  // New joint states: the plan shifted by half a pan step.
  const Synthetic check = MakeViews(truth, 0.3, 5, 3.0);
  const KinematicValidation got = ValidateKinematics(check.left, check.right, {Camera(), Camera()},
                                                     r.geometry, r.base_from_board);
  const KinematicValidation nominal =
      ValidateKinematics(check.left, check.right, {Camera(), Camera()}, HeadGeometry::Default(),
                         r.base_from_board);
  EXPECT_EQ(got.pairs, static_cast<int>(check.left.size()));
  // 0.3 px noise on both corners is about 0.42 px across the epipolar line; joints quantised.
  EXPECT_LT(got.epipolar_rms_px, 0.6);
  EXPECT_GT(nominal.epipolar_rms_px, 2.0 * got.epipolar_rms_px);
  // Depth from a 0.42 px disparity noise, 0.3 m baseline, 282 px focal length: 5 mm at 1 m.
  EXPECT_LT(got.triangulation_rms_m, 0.006);
  const KinematicValidation nominal_depth = nominal;
  EXPECT_GT(nominal_depth.triangulation_rms_m, got.triangulation_rms_m);
}

TEST(HandEyeTest, TheCheckIsAtJointStatesAndZoomsNoFitHasSeen) {
  // Zooms: the geometric midpoints after the first, a third and two thirds of the plan's.
  const std::vector<double> paper = KinematicCheckZooms(PaperZoomFactors(10));
  ASSERT_EQ(paper.size(), 3u);
  EXPECT_NEAR(paper[0], std::pow(10.0, 0.05), 1e-12);
  EXPECT_NEAR(paper[1], std::pow(10.0, 0.35), 1e-12);
  EXPECT_NEAR(paper[2], std::pow(10.0, 0.65), 1e-12);
  EXPECT_EQ(KinematicCheckZooms({1.0, 2.0}), std::vector<double>{std::sqrt(2.0)});
  EXPECT_TRUE(KinematicCheckZooms({1.0}).empty());
  // Joint states: none of the plan's, and the cameras look where they looked at home (so that a
  // board filling a zoomed view stays in it) within 2.7 deg: a quarter tilt step (2.0 deg), or
  // half a vergence step toward each other (2.6 deg).
  const HeadKinematics kin(TrueHead());
  JointState home;
  home.tilt_rad = 0.1;
  home.left_vergence_rad = -0.15;
  home.right_vergence_rad = 0.15;
  const std::vector<JointState> plan = KinematicJointPlan(home);
  const std::vector<JointState> check = KinematicCheckJoints(home);
  ASSERT_EQ(check.size(), 4u);
  for (const JointState& q : check) {
    double nearest = 1e9;
    for (const JointState& p : plan)
      nearest = std::min(nearest, (q.AsVector() - p.AsVector()).cwiseAbs().maxCoeff());
    EXPECT_GT(nearest, 0.03);
    for (Eye eye : {Eye::kLeft, Eye::kRight}) {
      const Eigen::Vector3d axis = kin.WorldFromCamera(q, eye).linear().col(2);
      const Eigen::Vector3d at_home = kin.WorldFromCamera(home, eye).linear().col(2);
      EXPECT_LT(std::acos(std::clamp(axis.dot(at_home), -1.0, 1.0)), DegToRad(2.7));
    }
  }
}

TEST(HandEyeTest, TooFewOrUnvariedViewsAreRefusedSayingWhatToDo) {
  const Synthetic s = MakeViews(TrueHead(), 0.3, 6);
  std::vector<KinematicView> few(s.left.begin(), s.left.begin() + 3);
  few.insert(few.end(), s.right.begin(), s.right.end());
  try {
    CalibrateHandEye(few, {Camera(), Camera()}, HeadGeometry::Default());
    FAIL() << "three left views were accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("left camera has 3 views"), std::string::npos) << e.what();
  }
  // Every view at the same tilt: the fit cannot separate the mounts; refused by name.
  std::vector<KinematicView> flat = Both(s);
  for (auto& v : flat) v.joints.tilt_rad = 0.0;
  try {
    CalibrateHandEye(flat, {Camera(), Camera()}, HeadGeometry::Default());
    FAIL() << "views without tilt were accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("of tilt"), std::string::npos) << e.what();
  }
}

TEST(HandEyeTest, AViewWithAWrongJointReadingIsDropped) {
  Synthetic s = MakeViews(TrueHead(), 0.3, 7);
  s.left[4].joints.pan_rad += DegToRad(3.0);  // read while the head was still moving
  const HandEyeResult r = CalibrateHandEye(Both(s), {Camera(), Camera()}, HeadGeometry::Default());
  ASSERT_EQ(r.dropped.size(), 1u);
  EXPECT_EQ(r.dropped[0].first, s.left[4].name);
  EXPECT_LT(CameraMountError(r.geometry, TrueHead(), Eye::kLeft).rotation_deg, 0.1);
}

}  // namespace
}  // namespace ag::calib
