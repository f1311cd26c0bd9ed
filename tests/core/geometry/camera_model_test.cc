#include "core/geometry/camera_model.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/geometry/rotation.h"
#include "core/geometry/stereo_zoom_camera.h"
#include "core/util/check.h"
#include "tests/support/test_util.h"

namespace ag {
namespace {

using ag::testing::NearVec;

CameraIntrinsics DistortedCamera(double k1) {
  CameraIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = 536.0;
  k.fy = 535.0;
  k.cx = 342.3;
  k.cy = 235.6;
  k.k1 = k1;
  return k;
}

TEST(CameraIntrinsicsTest, ProjectsHandComputedPoint) {
  CameraIntrinsics k;  // 320x240 default, f = 277.128
  const auto px = k.Project({0.1, -0.05, 1.0});
  ASSERT_TRUE(px);
  EXPECT_NEAR(px->x(), 160.0 + 27.7128, 1e-3);
  EXPECT_NEAR(px->y(), 120.0 - 13.8564, 1e-3);
  EXPECT_FALSE(k.Project({0.0, 0.0, -1.0}));  // behind the camera
  EXPECT_FALSE(k.Project({0.0, 0.0, 0.0}));
}

TEST(CameraIntrinsicsTest, DistortionFollowsEq8) {
  const CameraIntrinsics k = DistortedCamera(-0.2);
  const Eigen::Vector2d ideal(0.3, -0.4);  // r^2 = 0.25
  EXPECT_TRUE(NearVec(k.Distort(ideal), Eigen::Vector2d(0.3 * 0.95, -0.4 * 0.95), 1e-15));
}

TEST(CameraIntrinsicsTest, DistortUndistortRoundTripOverTheImage) {
  for (double k1 : {-0.25, -0.05, 0.0, 0.1, 0.3}) {
    const CameraIntrinsics k = DistortedCamera(k1);
    auto rng = ag::testing::MakeRng(1);
    std::uniform_real_distribution<double> u(-0.6, 0.6);
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector2d ideal(u(rng), 0.75 * u(rng));
      if (ideal.norm() > 0.95 * k.MaxIdealRadius()) continue;
      const auto back = k.Undistort(k.Distort(ideal));
      ASSERT_TRUE(back) << "k1 " << k1 << " ideal " << ideal.transpose();
      EXPECT_TRUE(NearVec(*back, ideal, 1e-12)) << "k1 " << k1;
    }
  }
}

TEST(CameraIntrinsicsTest, UndistortRejectsRadiiBeyondTheFold) {
  const CameraIntrinsics k = DistortedCamera(-0.5);
  // Distorted radius peaks at r_u = sqrt(1/1.5): r_d,max = 0.5443; beyond it nothing maps there.
  EXPECT_FALSE(k.Undistort({0.6, 0.0}));
  EXPECT_TRUE(k.Undistort({0.5, 0.0}));
  EXPECT_FALSE(k.Project({0.9, 0.0, 1.0}));  // ideal radius 0.9 > 0.816: folded back, rejected
}

TEST(CameraIntrinsicsTest, ProjectUnprojectRoundTrip) {
  const CameraIntrinsics k = DistortedCamera(-0.15);
  auto rng = ag::testing::MakeRng(2);
  std::uniform_real_distribution<double> ux(0.0, 640.0), uy(0.0, 480.0), ud(0.2, 20.0);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector2d px(ux(rng), uy(rng));
    const auto ray = k.Unproject(px);
    ASSERT_TRUE(ray);
    EXPECT_NEAR(ray->norm(), 1.0, 1e-12);
    const auto again = k.Project(*ray * ud(rng));
    ASSERT_TRUE(again);
    EXPECT_TRUE(NearVec(*again, px, 1e-9));
  }
}

TEST(CameraIntrinsicsTest, PixelJacobianMatchesFiniteDifferences) {
  const CameraIntrinsics k = DistortedCamera(-0.2);
  const Eigen::Vector2d x(0.2, -0.15);
  const double h = 1e-7;
  Eigen::Matrix2d numeric;
  for (int j = 0; j < 2; ++j) {
    Eigen::Vector2d xp = x, xm = x;
    xp(j) += h;
    xm(j) -= h;
    numeric.col(j) =
        (k.NormalisedToPixel(k.Distort(xp)) - k.NormalisedToPixel(k.Distort(xm))) / (2 * h);
  }
  EXPECT_LT((numeric - k.PixelJacobian(x)).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(ZoomCameraModelTest, DefaultCameraHasTheStatedFieldOfView) {
  const ZoomCameraModel m = DefaultZoomCamera();
  ASSERT_TRUE(m.Check());
  const CameraIntrinsics wide = m.AtZoom(1.0);
  EXPECT_EQ(wide.width, 320);
  EXPECT_EQ(wide.height, 240);
  EXPECT_NEAR(wide.HorizontalFovDeg(), 60.0, 1e-9);
  EXPECT_NEAR(wide.VerticalFovDeg(), 46.83, 0.01);
  EXPECT_NEAR(m.AtZoom(9.5).HorizontalFovDeg(), 6.96, 0.01);  // CV-head: ~6.9 deg at 9.5x
}

TEST(ZoomCameraModelTest, FocalLengthIsLinearAndPrincipalPointIsTheZoomCentre) {
  ZoomCameraModel m = DefaultZoomCamera();
  m.zoom_centre_x = 158.0;
  m.zoom_centre_y = 123.5;
  m.fx_intercept_px = 10.0;
  const CameraIntrinsics a = m.AtZoom(2.0), b = m.AtZoom(4.0), c = m.AtZoom(6.0);
  EXPECT_NEAR(c.fx - b.fx, b.fx - a.fx, 1e-9);
  EXPECT_NEAR(a.fx, 10.0 + 2.0 * m.fx_slope_px, 1e-9);
  EXPECT_EQ(c.cx, 158.0);
  EXPECT_EQ(c.cy, 123.5);
  EXPECT_THROW(m.AtZoom(0.5), CheckError);
  EXPECT_THROW(m.AtZoom(10.0), CheckError);
  EXPECT_THROW(m.AtZoom(std::nan("")), CheckError);
}

TEST(ZoomCameraModelTest, K1IsInterpolatedBetweenSamplesAndHeldOutside) {
  ZoomCameraModel m = DefaultZoomCamera();
  m.k1_by_zoom = {{1.0, -0.3}, {3.0, -0.1}, {9.5, 0.0}};
  EXPECT_DOUBLE_EQ(m.K1AtZoom(1.0), -0.3);
  EXPECT_DOUBLE_EQ(m.K1AtZoom(2.0), -0.2);
  EXPECT_NEAR(m.K1AtZoom(6.25), -0.05, 1e-15);
  EXPECT_DOUBLE_EQ(m.K1AtZoom(0.5), -0.3);
  EXPECT_DOUBLE_EQ(m.K1AtZoom(20.0), 0.0);
  m.k1_by_zoom = {{3.0, -0.1}, {1.0, -0.3}};  // not increasing
  EXPECT_FALSE(m.Check());
}

TEST(ZoomCameraModelTest, FitRecoversALinearFocalModelFromNoisySamples) {
  // Ten zooms 10^(i/10) as in the CV-head calibration, focal 250 + 265 z with +-0.5 px noise.
  auto rng = ag::testing::MakeRng(3);
  std::uniform_real_distribution<double> noise(-0.5, 0.5);
  std::vector<ZoomSample> samples;
  for (int i = 0; i < 10; ++i) {
    const double z = std::pow(10.0, i / 10.0);
    samples.push_back(
        {z, 250.0 + 265.0 * z + noise(rng), 251.0 + 264.0 * z + noise(rng), -0.01 * i});
  }
  const ZoomCameraModel m = ZoomCameraModel::FitFromSamples(samples, 640, 480, 320.5, 240.5);
  // Tolerance: 0.5 px uniform noise over 10 samples moves a LS slope by well under 0.5 px/zoom.
  EXPECT_NEAR(m.fx_slope_px, 265.0, 0.5);
  EXPECT_NEAR(m.fx_intercept_px, 250.0, 1.5);
  EXPECT_NEAR(m.fy_slope_px, 264.0, 0.5);
  EXPECT_NEAR(m.zoom_max, std::pow(10.0, 0.9), 1e-12);
  EXPECT_EQ(m.k1_by_zoom.size(), 10u);
  EXPECT_THROW(ZoomCameraModel::FitFromSamples({samples[0]}, 640, 480, 320, 240), CheckError);
}

TEST(ZoomCameraModelTest, ScalingTo640x480DoublesPixelQuantities) {
  const ZoomCameraModel m = DefaultZoomCamera().Scaled(2.0);
  const CameraIntrinsics k = m.AtZoom(1.0);
  EXPECT_EQ(k.width, 640);
  EXPECT_NEAR(k.fx, 2 * 277.128, 1e-3);
  EXPECT_NEAR(k.HorizontalFovDeg(), 60.0, 1e-9);
}

TEST(StereoZoomCameraTest, EachCameraHasItsOwnModelAndRange) {
  // One model: both cameras alike.
  const StereoZoomCamera alike(DefaultZoomCamera());
  EXPECT_TRUE(alike.Alike());
  EXPECT_EQ(alike.AtZoom(Eye::kRight, 2.0).fx, DefaultZoomCamera().AtZoom(2.0).fx);
  // Two: each eye its own intrinsics, clamped to its own calibrated range.
  ZoomCameraModel right = DefaultZoomCamera();
  right.zoom_centre_x = 151.5;
  right.fx_slope_px *= 0.994;
  right.zoom_max = 8.0;
  const StereoZoomCamera pair(DefaultZoomCamera(), right);
  EXPECT_FALSE(pair.Alike());
  EXPECT_EQ(pair.AtZoom(Eye::kLeft, 2.0).cx, 160.0);
  EXPECT_EQ(pair.AtZoom(Eye::kRight, 2.0).cx, 151.5);
  EXPECT_NEAR(pair.AtZoom(Eye::kRight, 2.0).fx, 2.0 * DefaultZoomCamera().fx_slope_px * 0.994,
              1e-9);
  EXPECT_NEAR(pair.AtZoom(Eye::kRight, 9.5).fx, right.AtZoom(8.0).fx, 1e-9);
  EXPECT_NEAR(pair.AtZoom(Eye::kLeft, 9.5).fx, DefaultZoomCamera().AtZoom(9.5).fx, 1e-9);
  EXPECT_EQ(&pair.Of(Eye::kRight), &pair.right);
}

}  // namespace
}  // namespace ag
