// The zoom model from per-zoom calibrations, on synthetic views of a board projected through a
// known zoom camera (zoom centre off the image centre, k1 changing with zoom) with corner noise.
#include "core/calibration/zoom_calibration.h"

#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace ag::calib {
namespace {

ZoomCameraModel TrueCamera() {
  ZoomCameraModel m = DefaultZoomCamera();
  m.zoom_centre_x = 166.0;
  m.zoom_centre_y = 116.5;
  m.fx_intercept_px = 12.0;
  m.fx_slope_px = 270.0;
  m.fy_intercept_px = 12.0;
  m.fy_slope_px = 271.0;
  m.k1_by_zoom = {{1.0, -0.12}, {4.0, -0.05}, {9.5, 0.01}};
  return m;
}

// Board stations for a zoom calibration: a 12x9-square board (11x8 corners, 30 mm squares)
// 0.6-0.9 m away, turned up to about 35 deg, near the optical axis so that the narrowest view still
// sees part of it. Board frame to camera frame.
std::vector<Eigen::Isometry3d> Stations(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> tilt(-0.6, 0.6), spin(-0.3, 0.3), depth(0.6, 0.9),
      offset(-0.04, 0.04);
  std::vector<Eigen::Isometry3d> stations;
  for (int i = 0; i < count; ++i) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = (Eigen::AngleAxisd(spin(rng), Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    // The board's centre (0.18, 0.135) near the axis, at the chosen depth.
    const Eigen::Vector3d centre(0.18, 0.135, 0.0);
    pose.translation() =
        Eigen::Vector3d(offset(rng), offset(rng), depth(rng)) - pose.linear() * centre;
    stations.push_back(pose);
  }
  return stations;
}

// One view per station at this zoom: the corners inside the image (a partial view, as a ChArUco
// board gives), with Gaussian noise; stations showing fewer than 6 corners give no view.
std::vector<CalibrationView> ViewsAt(const CameraIntrinsics& k,
                                     const std::vector<Eigen::Isometry3d>& stations,
                                     double noise_px, unsigned seed) {
  const BoardSpec spec = ParseBoardSpec("charuco:12x9:0.03:0.022:4X4_100");
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_px);
  std::vector<CalibrationView> views;
  const std::vector<cv::Point3f> corners = spec.CornerPoints();
  for (std::size_t s = 0; s < stations.size(); ++s) {
    CalibrationView v;
    v.name = "station" + std::to_string(s);
    v.station = static_cast<int>(s);
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const Eigen::Vector3d p(corners[i].x, corners[i].y, corners[i].z);
      const auto px = k.Project(stations[s] * p);
      if (!px || px->x() < 2 || px->y() < 2 || px->x() > k.width - 3 || px->y() > k.height - 3)
        continue;
      v.image_points.emplace_back(px->x() + noise(rng), px->y() + noise(rng));
      v.object_points.push_back(corners[i]);
      v.ids.push_back(static_cast<int>(i));
    }
    if (v.ids.size() >= 6) views.push_back(v);
  }
  return views;
}

// Views at the widest zoom alone, with the board nearer and off to the sides so that it reaches
// the image corners, where the wide lens's distortion is largest.
std::vector<CalibrationView> CornerViews(const CameraIntrinsics& k, double noise_px,
                                         unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> tilt(-0.4, 0.4), depth(0.45, 0.6);
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < 12; ++i) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = (Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    const double z = depth(rng);
    // Centred toward one of the four corners in turn (the view frame at that depth).
    const double sx = (i % 2 ? 1 : -1) * 0.45 * z, sy = ((i / 2) % 2 ? 1 : -1) * 0.33 * z;
    pose.translation() =
        Eigen::Vector3d(sx, sy, z) - pose.linear() * Eigen::Vector3d(0.18, 0.135, 0);
    poses.push_back(pose);
  }
  std::vector<CalibrationView> views = ViewsAt(k, poses, noise_px, seed);
  for (auto& v : views) {
    v.station = -1;
    v.name = "corner_" + v.name;
  }
  return views;
}

std::vector<ZoomLevelViews> Levels(const ZoomCameraModel& truth, int stations, double noise_px,
                                   unsigned seed, bool with_stations) {
  const std::vector<Eigen::Isometry3d> poses = Stations(stations, seed);
  std::vector<ZoomLevelViews> levels;
  for (double z : PaperZoomFactors(10)) {
    levels.push_back({z, ViewsAt(truth.AtZoom(z), poses, noise_px, seed * 100 + levels.size())});
    if (!with_stations)
      for (auto& v : levels.back().views) v.station = -1;
  }
  for (const auto& v : CornerViews(truth.AtZoom(1.0), noise_px, seed + 7))
    levels.front().views.push_back(v);
  return levels;
}

// Ten zooms 10^(i/10), twenty board stations held while the zoom steps, 0.15 px corner noise
// (about what sub-pixel refinement leaves on a real board), the zoom centre known from a sweep.
// Asserted on the worst of five seeds: focal lengths within 0.3 % at every zoom (the issue's
// target; measured 0.06 % at worst), k1 within 0.02 up to 5x (the target), and the model
// within 0.5 px of the true camera over the whole image at every zoom (measured 0.31 px: at the
// extreme corners of the wide zooms, which only the 1x views reach, k1's error of about 0.005
// is multiplied by r^3 f ~ 130 px). Above 5x k1 is measured only to about 0.04: its whole effect
// there is below 0.1 px at the image corner (r^3 f < 2 px per unit k1), so no calibration can pin
// it closer, and none needs to.
TEST(ZoomCalibrationTest, RecoversTheFocalLinesAndK1AtEveryZoom) {
  const ZoomCameraModel truth = TrueCamera();
  double worst_focal = 0, worst_k1 = 0, worst_px = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const std::vector<ZoomLevelViews> levels = Levels(truth, 20, 0.15, seed, true);
    for (const auto& l : levels) ASSERT_GE(l.views.size(), 15u) << "zoom " << l.zoom;
    ZoomCentreFit centre;
    centre.centre_px = {truth.zoom_centre_x, truth.zoom_centre_y};
    const ZoomCalibration c = CalibrateZoomCamera(levels, {320, 240}, centre, 9.5);
    ASSERT_EQ(c.levels.size(), 10u);
    ASSERT_TRUE(c.bundle.has_value());
    EXPECT_LT(c.bundle->rms_after_px, 0.25);  // the noise: 0.15 px per axis, 0.21 px in all
    EXPECT_FALSE(c.levels.front().known_poses);
    for (std::size_t i = 1; i < c.levels.size(); ++i) EXPECT_TRUE(c.levels[i].known_poses);
    for (const auto& level : c.levels) {
      const CameraIntrinsics got = level.fit.Intrinsics(), want = truth.AtZoom(level.zoom);
      worst_focal =
          std::max({worst_focal, std::abs(got.fx / want.fx - 1), std::abs(got.fy / want.fy - 1)});
      if (level.zoom <= 5.01) worst_k1 = std::max(worst_k1, std::abs(got.k1 - want.k1));
      worst_px = std::max(worst_px, WorstPixelDifference(got, want));
    }
    // The linear fit through them: the truth is linear, so it holds at every zoom too.
    for (double z : PaperZoomFactors(10))
      worst_focal = std::max(worst_focal, std::abs(c.model.AtZoom(z).fx / truth.AtZoom(z).fx - 1));
    EXPECT_DOUBLE_EQ(c.model.zoom_max, 9.5);
  }
  EXPECT_LT(worst_focal, 0.003);
  EXPECT_LT(worst_k1, 0.02);
  EXPECT_LT(worst_px, 0.5);
}

// Without stations (every view on its own), Zhang's method runs at each zoom; in the narrow views
// it cannot separate focal length from distance, which is why the stations matter: on seeds 1-5
// the worst focal error is 0.55 % against 0.07 % with stations (docs/calibration.md), and the
// 0.3 % target is missed.
TEST(ZoomCalibrationTest, WithoutStationsTheNarrowZoomsAreFarWorse) {
  const ZoomCameraModel truth = TrueCamera();
  const std::vector<ZoomLevelViews> levels = Levels(truth, 20, 0.15, 1, false);
  ZoomCentreFit centre;
  centre.centre_px = {truth.zoom_centre_x, truth.zoom_centre_y};
  const ZoomCalibration c = CalibrateZoomCamera(levels, {320, 240}, centre, 9.5);
  double worst = 0;
  for (const auto& level : c.levels) {
    EXPECT_FALSE(level.known_poses);
    worst = std::max(worst, std::abs(level.fit.Intrinsics().fx / truth.AtZoom(level.zoom).fx - 1));
  }
  EXPECT_GT(worst, 0.003);
}

std::vector<CalibrationView> Views(const CameraIntrinsics& k, double, double noise_px,
                                   unsigned seed) {
  return ViewsAt(k, Stations(20, seed), noise_px, seed);
}

TEST(ZoomCalibrationTest, OneZoomIsAFixedCameraAndErrorsNameTheZoom) {
  const ZoomCameraModel truth = TrueCamera();
  const ZoomCalibration fixed = CalibrateZoomCamera({{1.0, Views(truth.AtZoom(1.0), 1.0, 0.1, 7)}},
                                                    {320, 240}, std::nullopt, 1.0);
  EXPECT_EQ(fixed.model.zoom_min, fixed.model.zoom_max);
  EXPECT_NEAR(fixed.model.AtZoom(1.0).fx, truth.AtZoom(1.0).fx, 0.01 * truth.AtZoom(1.0).fx);
  std::vector<ZoomLevelViews> levels = {{1.0, Views(truth.AtZoom(1.0), 1.0, 0.1, 7)}, {2.0, {}}};
  try {
    CalibrateZoomCamera(levels, {320, 240}, std::nullopt, 9.5);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("zoom 2x: mono calibration: 0 usable views"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ag::calib
