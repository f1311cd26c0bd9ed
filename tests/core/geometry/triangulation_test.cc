#include "core/geometry/triangulation.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/geometry/head_ik.h"
#include "core/geometry/rotation.h"
#include "tests/support/test_util.h"

namespace ag {
namespace {

using ag::testing::NearVec;

TEST(TriangulateRaysTest, IntersectingRaysGiveTheirCommonPoint) {
  const Eigen::Vector3d p(0.2, -0.1, 1.5);
  const std::vector<Ray> rays = {{{0.15, 0, 0}, (p - Eigen::Vector3d(0.15, 0, 0)).normalized()},
                                 {{-0.15, 0, 0}, (p - Eigen::Vector3d(-0.15, 0, 0)).normalized()},
                                 {{0, 0.5, 0}, (p - Eigen::Vector3d(0, 0.5, 0)).normalized()}};
  const auto t = TriangulateRays(rays);
  ASSERT_TRUE(t);
  EXPECT_TRUE(NearVec(t->point, p, 1e-12));
  EXPECT_LT(t->max_ray_distance_m, 1e-12);
}

TEST(TriangulateRaysTest, DegenerateInputIsRejected) {
  const Eigen::Vector3d z(0, 0, 1);
  EXPECT_FALSE(TriangulateRays({{{0, 0, 0}, z}}));                    // one ray
  EXPECT_FALSE(TriangulateRays({{{0, 0, 0}, z}, {{0.3, 0, 0}, z}}));  // parallel
  EXPECT_FALSE(
      TriangulateRays({{{0.15, 0, 0}, Eigen::Vector3d(0.15, 0, -1).normalized()},
                       {{-0.15, 0, 0}, Eigen::Vector3d(-0.15, 0, -1).normalized()}}));  // behind
  EXPECT_FALSE(TriangulateRays({{{0, 0, 0}, z}, {{std::nan(""), 0, 0}, z}}));
}

TEST(TriangulateRaysTest, SkewRaysGiveTheMidpointOfTheCommonPerpendicular) {
  // Ray 1 along z at x = 0, y = -0.01; ray 2 along z rotated in xz through x = 0.3, y = +0.01.
  const Ray a{{0, -0.01, 0}, {0, 0, 1}};
  const Ray b{{0.3, 0.01, 0}, Eigen::Vector3d(-0.3, 0, 1).normalized()};
  const auto t = TriangulateRays({a, b});
  ASSERT_TRUE(t);
  EXPECT_TRUE(NearVec(t->point, Eigen::Vector3d(0, 0, 1), 1e-9));
  EXPECT_NEAR(t->max_ray_distance_m, 0.01, 1e-9);
}

TEST(TriangulateStereoTest, RecoversProjectedPointsOnTheDefaultHead) {
  const HeadKinematics kin;
  CameraIntrinsics k;
  k.k1 = -0.1;
  auto rng = ag::testing::MakeRng(40);
  std::uniform_real_distribution<double> ux(-0.4, 0.4), uy(-0.2, 0.3), uz(0.6, 2.5);
  int checked = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d fix(ux(rng), 0.1 + uy(rng), uz(rng));
    const IkResult ik = SolveFixationIk(kin, fix);
    ASSERT_TRUE(ik.ok()) << ik.message;
    const Eigen::Vector3d p = fix + Eigen::Vector3d(0.5 * ux(rng), 0.5 * uy(rng), 0.2 * ux(rng));
    const auto pl = k.Project(kin.WorldFromCamera(ik.joints, Eye::kLeft).inverse() * p);
    const auto pr = k.Project(kin.WorldFromCamera(ik.joints, Eye::kRight).inverse() * p);
    if (!pl || !pr || !k.InImage(*pl) || !k.InImage(*pr)) continue;
    const auto t = TriangulateStereo(kin, ik.joints, k, k, *pl, *pr);
    ASSERT_TRUE(t);
    EXPECT_TRUE(NearVec(t->point, p, 1e-8));
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

// The paper's printed eq 12 (one of four cases): gamma = arccos(a sin(alpha) / c), x = -c
// sin(gamma).
Eigen::Vector2d PrintedEq12XZ(double alpha, double beta, double b) {
  const double a = b * std::sin(kPi - beta) / std::sin(beta - alpha);
  const double c = std::sqrt(a * a + b * b / 4 - a * b * std::cos(alpha));
  const double gamma = std::acos(a * std::sin(alpha) / c);
  return {-c * std::sin(gamma), c * std::cos(gamma)};
}

TEST(PaperEq12Test, AgreesWithGeneralTriangulationOnTheIdealSymmetricHead) {
  const double b = 0.3;
  const HeadKinematics kin(HeadGeometry::Ideal(b));
  const CameraIntrinsics k;  // principal point at the image centre, no distortion
  auto rng = ag::testing::MakeRng(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0), uz(0.7, 2.5);
  int printed_case = 0, cases[4] = {0, 0, 0, 0};
  for (int i = 0; i < 400; ++i) {
    // Fixate somewhere, then look at a point near the fixation (so it is in both images).
    const Eigen::Vector3d fix(0.4 * u(rng), 0.3 * u(rng), uz(rng));
    const JointState q = SymmetricInverseKinematics(fix, b)->ToJointState();
    const Eigen::Isometry3d world_from_tilt = kin.WorldFromTilt(q);
    const Eigen::Vector3d p_tilt = world_from_tilt.inverse() * fix +
                                   Eigen::Vector3d(0.15 * u(rng), 0.1 * u(rng), 0.3 * u(rng));
    const Eigen::Vector3d p = world_from_tilt * p_tilt;
    const auto pl = k.Project(kin.WorldFromCamera(q, Eye::kLeft).inverse() * p);
    const auto pr = k.Project(kin.WorldFromCamera(q, Eye::kRight).inverse() * p);
    if (!pl || !pr || !k.InImage(*pl) || !k.InImage(*pr)) continue;
    const auto eq12 = PaperEq12Triangulate(*pl, *pr, q.left_vergence_rad, q.right_vergence_rad, b,
                                           k.fx, k.fy, k.width, k.height);
    ASSERT_TRUE(eq12);
    const Eigen::Vector3d general =
        world_from_tilt.inverse() * TriangulateStereo(kin, q, k, k, *pl, *pr)->point;
    EXPECT_TRUE(NearVec(general, p_tilt, 1e-9));
    // x and z are exact (the horizontal triangle is exact for the ideal head).
    EXPECT_NEAR(eq12->x(), general.x(), 1e-9);
    EXPECT_NEAR(eq12->z(), general.z(), 1e-9);
    // y uses z_o tan(mean row angle) where the exact value uses each camera's own depth, which is
    // longer by up to 1/cos(vergence + ray angle): within 6% of |y| + 1 mm here.
    EXPECT_NEAR(eq12->y(), general.y(), 0.06 * std::abs(general.y()) + 1e-3);
    const bool right_l = pl->x() > k.cx, right_r = pr->x() > k.cx;
    ++cases[2 * right_l + right_r];
    if (right_l && right_r) {
      const double alpha = kPi / 2 - q.right_vergence_rad + std::atan((pr->x() - k.cx) / k.fx);
      const double beta = kPi / 2 - q.left_vergence_rad + std::atan((pl->x() - k.cx) / k.fx);
      if (general.x() < 0) {  // the printed formula's x = -c sin(gamma) <= 0 holds only here
        EXPECT_TRUE(NearVec(PrintedEq12XZ(alpha, beta, b),
                            Eigen::Vector2d(general.x(), general.z()), 1e-9));
        ++printed_case;
      }
    }
  }
  for (int c : cases) EXPECT_GT(c, 10);  // all four left/right combinations were exercised
  EXPECT_GT(printed_case, 10);
}

TEST(PaperEq12Test, RaysThatDoNotMeetInFrontAreRejected) {
  // Left pixel far left, right pixel far right, parallel cameras: the rays diverge.
  EXPECT_FALSE(PaperEq12Triangulate({20, 120}, {300, 120}, 0.0, 0.0, 0.3, 277, 277, 320, 240));
}

}  // namespace
}  // namespace ag
