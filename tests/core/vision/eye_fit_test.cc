// The eyeball-model fit on a ray-traced synthetic eye: a 12 mm sphere whose iris is the cap within
// a known half-angle of the gaze (dark) on a bright sclera, seen through an eye opening (a lid
// outline on the plane in front of the eye) by two cameras 0.14 m apart at 1 m, rendered with 4x4
// supersampling. The fit must recover the gaze, also when the lower lid hides half the iris, and
// the calibration must recover a shifted eyeball centre and the iris size.
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/vision/eye_fit.h"

namespace ag {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kRadius = 0.012;

Eigen::Vector3d GazeDir(double yaw_deg, double pitch_deg) {
  // Head frame = world: x right, y up, z toward the cameras (the eye looks along +z).
  const double y = yaw_deg * kDeg, p = pitch_deg * kDeg;
  return Eigen::Vector3d(std::cos(p) * std::sin(y), std::sin(p), std::cos(p) * std::cos(y));
}

struct Scene {
  StereoCameras cameras;
  Eigen::Vector3d centre{0.0, 0.0, 0.0};
  // The lid outline, 1 mm in front of the eyeball's front (world), upper and lower arcs.
  std::vector<Eigen::Vector3d> opening;

  Scene() {
    CameraIntrinsics k;
    k.fx = k.fy = 2.7 * 277.128;  // zoom 2.7 at 320x240: ~1 mm per pixel at 1 m
    cameras.left = cameras.right = k;
    // Cameras at z = 1 m looking back along -z (OpenCV frames: x right, y down, z forward).
    for (int s : {-1, 1}) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
      pose.translation() = Eigen::Vector3d(0.07 * s, 0.0, 1.0);
      (s < 0 ? cameras.world_from_left : cameras.world_from_right) = pose;
    }
    // An almond 28 mm wide and 10 mm high, the lower lid 3 mm below the centre line.
    for (int i = 0; i < 12; ++i) {
      const double a = 2 * M_PI * i / 12.0;
      const double y = std::sin(a) > 0 ? 0.006 * std::sin(a) : 0.003 * std::sin(a);
      opening.emplace_back(0.014 * std::cos(a), y, kRadius + 0.001);
    }
  }

  cv::Mat Render(Eye cam, const Eigen::Vector3d& g, double iris_angle) const {
    const CameraIntrinsics& k = cameras.Intrinsics(cam);
    cv::Mat img(k.height, k.width, CV_8UC1, cv::Scalar(150));  // skin
    const double cos_a = std::cos(iris_angle);
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (const auto& q : OpeningPx(cam)) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    for (int y = static_cast<int>(lo.y()) - 3; y < static_cast<int>(hi.y()) + 4; ++y)
      for (int x = static_cast<int>(lo.x()) - 3; x < static_cast<int>(hi.x()) + 4; ++x) {
        double sum = 0;
        for (int sy = 0; sy < 4; ++sy)
          for (int sx = 0; sx < 4; ++sx) {
            const auto ray = cameras.RayThrough(
                cam, Eigen::Vector2d(x - 0.375 + 0.25 * sx, y - 0.375 + 0.25 * sy));
            double v = 150;
            const Eigen::Vector3d oc = ray->origin - centre;
            const double b = oc.dot(ray->direction);
            const double disc = b * b - (oc.squaredNorm() - kRadius * kRadius);
            if (disc >= 0) {
              const Eigen::Vector3d p = ray->origin + (-b - std::sqrt(disc)) * ray->direction;
              v = ((p - centre).normalized().dot(g) > cos_a) ? 60 : 220;
            }
            sum += v;
          }
        img.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(std::lround(sum / 16));
      }
    return img;
  }

  std::vector<Eigen::Vector2d> OpeningPx(Eye cam) const {
    std::vector<Eigen::Vector2d> px;
    for (const auto& p : opening) px.push_back(*cameras.Project(cam, p));
    return px;
  }
};

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) / kDeg;
}

EyeFit Fit(const Scene& s, const Eigen::Vector3d& truth, double iris_angle,
           const Eigen::Vector3d& assumed_centre, std::array<cv::Mat, 2>* images = nullptr) {
  std::array<EyeViewPixels, 2> v;
  std::vector<const EyeViewPixels*> views;
  for (Eye cam : {Eye::kLeft, Eye::kRight}) {
    const int i = cam == Eye::kLeft ? 0 : 1;
    const cv::Mat img = s.Render(cam, truth, iris_angle);
    if (images) (*images)[i] = img;
    v[i] = TraceEyePixels(img, s.cameras, cam, s.OpeningPx(cam), assumed_centre, kRadius, 0.5);
    views.push_back(&v[i]);
  }
  return FitEyeDirection(views, Eigen::Matrix3d::Identity(), iris_angle);
}

TEST(EyeFitTest, RecoversGazeAcrossTheRange) {
  const Scene s;
  const double iris = std::asin(0.006 / kRadius);
  // Includes gazes that put the iris half under the lower lid (pitch -25, -30) and far sideways.
  for (const auto& [yaw, pitch] : std::vector<std::pair<double, double>>{
           {0, 0}, {15, 0}, {-25, 5}, {10, -15}, {0, -25}, {-12, -30}, {30, 10}}) {
    const Eigen::Vector3d g = GazeDir(yaw, pitch);
    const EyeFit fit = Fit(s, g, iris, s.centre);
    ASSERT_TRUE(fit.valid) << yaw << " " << pitch;
    // About 1 mm per pixel: the iris' rim fixes the direction to a small fraction of a pixel on
    // the 12 mm sphere; measured 0.05-0.52 deg. 1 deg bound: the soft coverage is approximate.
    std::cout << "yaw " << yaw << " pitch " << pitch << ": error " << AngleDeg(fit.direction, g)
              << " deg, score " << fit.score << "\n";
    EXPECT_LT(AngleDeg(fit.direction, g), 1.0) << "yaw " << yaw << " pitch " << pitch;
    EXPECT_GT(fit.score, 0.8);
  }
}

TEST(EyeFitTest, CalibrationFindsTheCentreAndIrisSize) {
  Scene s;
  s.centre = Eigen::Vector3d(0.00137, -0.00083, 0.0);  // the true eye: 1.37 mm right, 0.83 down
  for (auto& p : s.opening) p += s.centre;
  const double iris = 0.55;
  const Eigen::Vector3d g = GazeDir(3, -2);  // looking at a known point
  std::array<cv::Mat, 2> images;
  for (Eye cam : {Eye::kLeft, Eye::kRight})
    images[cam == Eye::kLeft ? 0 : 1] = s.Render(cam, g, iris);
  std::vector<EyeCalibrationInput> in(2);
  for (Eye cam : {Eye::kLeft, Eye::kRight}) {
    const int i = cam == Eye::kLeft ? 0 : 1;
    in[i].grey = &images[i];
    in[i].cam = cam;
    in[i].opening_px = s.OpeningPx(cam);
  }
  const EyeCalibration cal =
      CalibrateEye(in, s.cameras, Eigen::Vector3d::Zero(), g, 0.004, 0.4, 0.7);
  ASSERT_TRUE(cal.valid);
  // Across the gaze the centre is found to a tenth of a pixel (0.1 mm grid); along the gaze it
  // stays at the guess (not observable from one direction), so compare across it only.
  const Eigen::Vector3d err = cal.centre_m - s.centre;
  EXPECT_LT((err - err.dot(g) * g).norm(), 0.0003);
  EXPECT_NEAR(cal.iris_angle_rad, iris, 0.02);
  std::cout << "calibration: centre off by " << (err - err.dot(g) * g).norm() * 1000
            << " mm across the gaze, iris " << cal.iris_angle_rad << " rad (true " << iris << ")\n";
  // With the calibrated centre and iris, a downward gaze is measured as well as with the truth.
  const Eigen::Vector3d down = GazeDir(-8, -25);
  const EyeFit fit = Fit(s, down, cal.iris_angle_rad, cal.centre_m);
  ASSERT_TRUE(fit.valid);
  EXPECT_LT(AngleDeg(fit.direction, down), 1.5);
  // Without the calibration (the 1.8 mm-off guess, the default iris) the same gaze is worse.
  const EyeFit raw = Fit(s, down, iris, Eigen::Vector3d::Zero());
  std::cout << "downward gaze: " << AngleDeg(fit.direction, down) << " deg calibrated, "
            << AngleDeg(raw.direction, down) << " deg uncalibrated\n";
  EXPECT_GT(AngleDeg(raw.direction, down), AngleDeg(fit.direction, down) + 3.0);
}

TEST(EyeFitTest, NoIrisNoFit) {
  const Scene s;
  cv::Mat flat(240, 320, CV_8UC1, cv::Scalar(200));
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 3.0);
  for (int y = 0; y < flat.rows; ++y)
    for (int x = 0; x < flat.cols; ++x)
      flat.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(200 + noise(rng));
  std::array<EyeViewPixels, 2> v;
  std::vector<const EyeViewPixels*> views;
  for (Eye cam : {Eye::kLeft, Eye::kRight}) {
    v[cam == Eye::kLeft ? 0 : 1] =
        TraceEyePixels(flat, s.cameras, cam, s.OpeningPx(cam), s.centre, kRadius, 0.5);
    views.push_back(&v[cam == Eye::kLeft ? 0 : 1]);
  }
  EXPECT_FALSE(FitEyeDirection(views, Eigen::Matrix3d::Identity(), 0.52).valid);
  // No pixels at all (an opening off the image, a broken outline).
  EXPECT_FALSE(FitEyeDirection({}, Eigen::Matrix3d::Identity(), 0.52).valid);
  const std::vector<Eigen::Vector2d> nan_outline(5, Eigen::Vector2d(NAN, 1.0));
  EXPECT_TRUE(TraceEyePixels(flat, s.cameras, Eye::kLeft, nan_outline, s.centre, kRadius, 0.5)
                  .grey.empty());
  EXPECT_TRUE(TraceEyePixels(cv::Mat(), s.cameras, Eye::kLeft, s.OpeningPx(Eye::kLeft), s.centre,
                             kRadius, 0.5)
                  .grey.empty());
}

}  // namespace
}  // namespace ag
