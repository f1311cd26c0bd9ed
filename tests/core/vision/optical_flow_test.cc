// Bayesian flow: known translations of a textured image come out within a fraction of a pixel,
// the covariance shrinks with texture, a flat image gives no confidence, and ego-motion
// compensation removes the head's own rotational flow.
#include <random>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include "core/util/check.h"

#include "core/geometry/ego_motion.h"
#include "core/vision/optical_flow.h"

namespace ag {
namespace {

// Smooth random texture (blurred noise), contrast `amplitude` grey levels about 128.
cv::Mat Texture(int w, int h, double amplitude, unsigned seed) {
  cv::Mat noise(h, w, CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.5);
  cv::normalize(noise, noise, -1.0, 1.0, cv::NORM_MINMAX);
  cv::Mat out;
  noise.convertTo(out, CV_8U, amplitude, 128.0);
  return out;
}

// The image shifted by (dx, dy) px: next(x) = image(x - d), so the flow is +d.
cv::Mat Shifted(const cv::Mat& image, double dx, double dy) {
  cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy), out;
  cv::warpAffine(image, out, m, image.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  return out;
}

struct Translation {
  double dx, dy;
};

class FlowTranslationTest : public ::testing::TestWithParam<Translation> {};

TEST_P(FlowTranslationTest, RecoversAKnownTranslation) {
  const cv::Mat a = Texture(320, 240, 100, 7);
  const Translation t = GetParam();
  const FlowField f = ComputeBayesianFlow(a, Shifted(a, t.dx, t.dy));
  ASSERT_EQ(f.cols, 80);
  ASSERT_EQ(f.rows, 60);
  std::vector<double> errors;
  int judged = 0, confident = 0;
  for (int r = 6; r < f.rows - 6; ++r)  // away from the border, where the shift reflects
    for (int c = 6; c < f.cols - 6; ++c) {
      const FlowPatch& p = f.At(c, r);
      errors.push_back((p.flow_px - Eigen::Vector2d(t.dx, t.dy)).norm());
      // Textured everywhere: the flow is known to within ~1.5-2 px in its worst direction even in
      // the weakest patches (p_m = lambda_min / (1 / px^2) >= 0.25 with the 2 px window). With no
      // shift nothing changed between the frames, and there is no motion evidence at all
      // (FlowOptions::require_explained_change).
      // A patch whose explained change is under 2 sigma_n^2 (smooth texture, small shift) has
      // its p_m reduced: at least 95% of the patches keep p_m > 0.25 (measured: all but a few).
      if (t.dx == 0 && t.dy == 0) {
        EXPECT_EQ(p.p_m, 0.0);
      } else {
        ++judged;
        if (p.p_m > 0.25) ++confident;
      }
    }
  if (judged > 0) EXPECT_GE(confident, 0.95 * judged) << confident << " of " << judged;
  std::sort(errors.begin(), errors.end());
  std::printf("shift (%.1f, %.1f): median error %.3f px, 95th percentile %.3f px\n", t.dx, t.dy,
              errors[errors.size() / 2], errors[errors.size() * 95 / 100]);
  // Measured (window sigma 2 px): medians 0.06-0.12 px, 95th percentiles 0.18-0.33 px. The bounds
  // (0.2, 0.5 px) leave room for the bilinear warps' interpolation error on other textures; a wrong
  // pyramid level or sign shows up as whole pixels.
  EXPECT_LT(errors[errors.size() / 2], 0.2) << t.dx << "," << t.dy;
  EXPECT_LT(errors[errors.size() * 95 / 100], 0.5) << t.dx << "," << t.dy;
}

INSTANTIATE_TEST_SUITE_P(Shifts, FlowTranslationTest,
                         ::testing::Values(Translation{0.0, 0.0}, Translation{1.5, -0.5},
                                           Translation{4.0, 2.0}, Translation{-7.0, 3.0}));

// Solved down to half resolution only: the same translations, in full-resolution px, to within
// half a pixel (the level's quarter pixel).
TEST(FlowTest, HalfResolutionFinestLevelKeepsFullResolutionUnits) {
  const cv::Mat a = Texture(320, 240, 100, 7);
  FlowOptions options;
  options.finest_level = 1;
  const FlowField f = ComputeBayesianFlow(a, Shifted(a, 4.0, -2.0), options);
  ASSERT_EQ(f.cols, 80);
  std::vector<double> errors;
  for (int r = 8; r < f.rows - 8; ++r)
    for (int c = 8; c < f.cols - 8; ++c)
      errors.push_back((f.At(c, r).flow_px - Eigen::Vector2d(4.0, -2.0)).norm());
  std::sort(errors.begin(), errors.end());
  std::printf("half resolution: median error %.3f px\n", errors[errors.size() / 2]);
  EXPECT_LT(errors[errors.size() / 2], 0.5);
  options.finest_level = 3;  // past the pyramid
  EXPECT_THROW(ComputeBayesianFlow(a, a, options), CheckError);
}

TEST(FlowTest, CovarianceShrinksWithTexture) {
  const cv::Mat weak = Texture(320, 240, 10, 3), strong = Texture(320, 240, 100, 3);
  const FlowField fw = ComputeBayesianFlow(weak, Shifted(weak, 1.0, 0.0));
  const FlowField fs = ComputeBayesianFlow(strong, Shifted(strong, 1.0, 0.0));
  double trace_weak = 0, trace_strong = 0, pm_weak = 0, pm_strong = 0;
  for (std::size_t i = 0; i < fw.patches.size(); ++i) {
    trace_weak += fw.patches[i].covariance.trace();
    trace_strong += fs.patches[i].covariance.trace();
    pm_weak += fw.patches[i].p_m;
    pm_strong += fs.patches[i].p_m;
  }
  // Ten times the contrast: a hundred times the information; the covariance at least 20x smaller.
  EXPECT_LT(trace_strong * 20, trace_weak);
  EXPECT_GT(pm_strong, pm_weak);
}

TEST(FlowTest, AFlatImageHasNoConfidenceAndThePriorsCovariance) {
  const cv::Mat flat(240, 320, CV_8UC3, cv::Scalar(90, 120, 150));
  const FlowField f = ComputeBayesianFlow(flat, flat);
  for (const FlowPatch& p : f.patches) {
    EXPECT_EQ(p.p_m, 0.0);
    EXPECT_NEAR(p.covariance(0, 0), 64.0, 1e-3);  // sigma_p^2 = 8^2 px^2
    EXPECT_NEAR(p.flow_px.norm(), 0.0, 1e-9);
  }
}

TEST(FlowTest, RejectsMismatchedImages) {
  EXPECT_THROW(ComputeBayesianFlow(cv::Mat(240, 320, CV_8U), cv::Mat(120, 160, CV_8U)), CheckError);
  EXPECT_THROW(ComputeBayesianFlow(cv::Mat(), cv::Mat()), CheckError);
}

TEST(FlowTest, ScalesTheGridWithTheImage) {
  const cv::Mat a = Texture(640, 480, 100, 5);
  const FlowField f = ComputeBayesianFlow(a, Shifted(a, 4.0, 0.0));
  EXPECT_EQ(f.cols, 80);  // 8 px patches at 640 px
  EXPECT_EQ(f.rows, 60);
  EXPECT_NEAR(f.At(40, 30).flow_px.x(), 4.0, 0.3);
}

TEST(EgoMotionCompensationTest, RemovesTheHeadsRotationalFlow) {
  const CameraIntrinsics k = DefaultZoomCamera().AtZoom(1.0);
  const Eigen::Vector3d omega(0.0, 0.6, 0.0);  // panning at 0.6 rad/s
  const double dt = 1.0 / 30;
  FlowField f;
  f.cols = 8;
  f.rows = 6;
  f.spacing_px = 40;
  for (int r = 0; r < f.rows; ++r)
    for (int c = 0; c < f.cols; ++c) {
      FlowPatch p;
      p.centre_px = Eigen::Vector2d((c + 0.5) * 40, (r + 0.5) * 40);
      p.flow_px = RotationalImageFlow(k, p.centre_px, omega) * dt;  // a static scene
      p.p_m = 1.0;
      f.patches.push_back(p);
    }
  f.patches[10].flow_px += Eigen::Vector2d(3.0, 0.0);  // one independently moving patch
  CompensateEgoMotion(k, omega, dt, 1.0, 0.5, &f);
  for (std::size_t i = 0; i < f.patches.size(); ++i) {
    if (i == 10) {
      EXPECT_NEAR(f.patches[i].flow_px.x(), 3.0, 1e-9);
      EXPECT_EQ(f.patches[i].p_m, 1.0);
    } else {
      EXPECT_NEAR(f.patches[i].flow_px.norm(), 0.0, 1e-9);
      EXPECT_EQ(f.patches[i].p_m, 0.0);  // background: below v_min
    }
  }
}

}  // namespace
}  // namespace ag
