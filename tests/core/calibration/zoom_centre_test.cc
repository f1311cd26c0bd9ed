#include "core/calibration/zoom_centre.h"

#include <random>

#include <gtest/gtest.h>

#include "core/geometry/camera_model.h"

namespace ag::calib {
namespace {

// Orbits of fixed points seen by a camera whose focal length grows with zoom and whose k1 changes
// with zoom (radial distortion moves a point along the same line through the centre).
std::vector<ZoomOrbit> MakeOrbits(const Eigen::Vector2d& centre, double noise_px, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_px);
  std::vector<ZoomOrbit> orbits;
  int id = 0;
  for (double x : {-0.04, 0.0, 0.05})
    for (double y : {-0.03, 0.02, 0.035}) {
      ZoomOrbit o;
      o.id = id++;
      for (double z = 1.0; z <= 8.0; z *= 1.26) {
        CameraIntrinsics k;
        k.fx = k.fy = 277.0 * z;
        k.cx = centre.x();
        k.cy = centre.y();
        k.k1 = -0.2 + 0.02 * z;
        const auto px = k.Project(Eigen::Vector3d(x, y, 1.0));
        if (!px || !k.InImage(*px)) continue;
        o.points.push_back(*px + Eigen::Vector2d(noise(rng), noise(rng)));
      }
      orbits.push_back(o);
    }
  return orbits;
}

TEST(ZoomCentreTest, ExactOrbitsGiveTheCentreExactly) {
  const Eigen::Vector2d truth(171.3, 112.8);
  const ZoomCentreFit fit = FitZoomCentre(MakeOrbits(truth, 0.0, 1));
  EXPECT_LT((fit.centre_px - truth).norm(), 1e-6);
  EXPECT_LT(fit.rms_px, 1e-6);
  EXPECT_EQ(fit.orbit_residual_px.size(), fit.orbit_ids.size());
}

// With 0.2 px of corner noise (about what cornerSubPix leaves on a real board), every seed's
// centre is within 0.5 px (the target), and the residuals report the noise.
TEST(ZoomCentreTest, NoisyOrbitsGiveTheCentreWithinHalfAPixelOnEverySeed) {
  const Eigen::Vector2d truth(171.3, 112.8);
  double worst = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const ZoomCentreFit fit = FitZoomCentre(MakeOrbits(truth, 0.2, seed));
    worst = std::max(worst, (fit.centre_px - truth).norm());
    EXPECT_GT(fit.rms_px, 0.1);
    EXPECT_LT(fit.rms_px, 0.3);
  }
  EXPECT_LT(worst, 0.5);
}

TEST(ZoomCentreTest, RefusesTooFewOrParallelOrbits) {
  std::vector<ZoomOrbit> orbits = MakeOrbits({160, 120}, 0.0, 1);
  orbits.resize(3);
  EXPECT_THROW(FitZoomCentre(orbits), std::runtime_error);
  // Four parallel lines: no intersection.
  std::vector<ZoomOrbit> parallel;
  for (int i = 0; i < 4; ++i) {
    ZoomOrbit o;
    for (int j = 0; j < 5; ++j) o.points.emplace_back(10.0 * j, 20.0 * i);
    parallel.push_back(o);
  }
  try {
    FitZoomCentre(parallel);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("parallel"), std::string::npos) << e.what();
  }
  // A point that does not move (the zoom did not run) is no orbit.
  ZoomOrbit still;
  for (int j = 0; j < 5; ++j) still.points.emplace_back(100, 100);
  orbits = MakeOrbits({160, 120}, 0.0, 1);
  orbits.push_back(still);
  EXPECT_EQ(FitZoomCentre(orbits).orbits_rejected, 1);
  // NaN in an orbit rejects that orbit, not the fit.
  orbits.back().points = {{1, 1}, {std::nan(""), 2}, {3, 3}};
  EXPECT_EQ(FitZoomCentre(orbits).orbits_rejected, 1);
}

}  // namespace
}  // namespace ag::calib
