#include "core/geometry/gaze_line.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/geometry/rotation.h"
#include "core/util/check.h"
#include "tests/support/test_util.h"

namespace ag {
namespace {

using ag::testing::NearVec;

TEST(GazeLineTest, ZeroYawPitchLooksStraightBackAtTheHead) {
  EXPECT_TRUE(NearVec(GazeDirectionFromYawPitch(0, 0), Eigen::Vector3d(0, 0, -1), 1e-15));
  EXPECT_TRUE(NearVec(GazeDirectionFromYawPitch(kPi / 2, 0), Eigen::Vector3d(1, 0, 0), 1e-15));
  EXPECT_TRUE(NearVec(GazeDirectionFromYawPitch(0, kPi / 2), Eigen::Vector3d(0, 1, 0), 1e-15));
}

TEST(GazeLineTest, YawPitchRoundTrip) {
  for (double yaw = -3.0; yaw <= 3.0; yaw += 0.25) {
    for (double pitch = -1.4; pitch <= 1.4; pitch += 0.2) {
      double y2, p2;
      YawPitchFromGazeDirection(GazeDirectionFromYawPitch(yaw, pitch) * 3.0, &y2, &p2);
      EXPECT_NEAR(y2, yaw, 1e-12);
      EXPECT_NEAR(p2, pitch, 1e-12);
    }
  }
}

TEST(GazeLineTest, PointAtIsDistanceDAlongTheUnitDirection) {
  const Eigen::Vector3d h(0.1, 1.5, 1.0), r(0.4, 1.2, 0.6);
  const GazeLine line = GazeLine::FromPoints(h, r);
  EXPECT_NEAR(line.direction_in_world.norm(), 1.0, 1e-15);
  for (double d : {0.15, 0.4, 0.65}) {
    EXPECT_NEAR((line.PointAt(d) - h).norm(), d, 1e-12);
    EXPECT_NEAR(line.ParameterOfClosestPoint(line.PointAt(d)), d, 1e-12);
    EXPECT_NEAR(line.DistanceTo(line.PointAt(d)), 0.0, 1e-12);
  }
  EXPECT_THROW(GazeLine::FromPoints(h, h), CheckError);
}

TEST(GazeLineTest, PaperEq5AgreesWhenTheGazeHasAnXComponent) {
  const Eigen::Vector3d h(0.1, 1.5, 1.0), r(0.4, 1.2, 0.6);
  const GazeLine line = GazeLine::FromPoints(h, r);
  for (double d : {0.15, 0.3, 0.65})
    EXPECT_TRUE(NearVec(PaperEq5Point(h, r, d), line.PointAt(d), 1e-12));
  const Eigen::Vector3d r_neg(-0.3, 1.4, 0.5);  // moving toward -x picks the other sign
  EXPECT_TRUE(
      NearVec(PaperEq5Point(h, r_neg, 0.5), GazeLine::FromPoints(h, r_neg).PointAt(0.5), 1e-12));
}

TEST(GazeLineTest, PaperEq5IsSingularForAGazeWithNoXComponent) {
  // A person 1 m in front of the head looking straight back at it: G = (0, 0, -1).
  const Eigen::Vector3d h(0.0, 0.0, 1.0), r(0.0, 0.0, 0.0);
  const Eigen::Vector3d eq5 = PaperEq5Point(h, r, 0.3);
  EXPECT_FALSE(eq5.allFinite()) << eq5.transpose();  // divides by x_r - x_0 = 0
  const GazeLine line = GazeLine::FromPoints(h, r);
  EXPECT_TRUE(NearVec(line.PointAt(0.3), Eigen::Vector3d(0, 0, 0.7), 1e-15));
}

}  // namespace
}  // namespace ag
