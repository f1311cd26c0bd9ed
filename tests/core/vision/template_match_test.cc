// The face tracker's template search: a patch cut at a known sub-pixel position of a smooth
// textured image is found there again, from predictions anywhere in the search window, on the
// direct path (small windows) and the coarse-to-fine path (wider windows), with and without a mask.
#include "core/vision/template_match.h"

#include <cmath>
#include <cstdint>
#include <iostream>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace ag {
namespace {

// Blurred random texture: features a few px wide, like skin and eye corners at 320x240.
cv::Mat Texture(unsigned seed) {
  cv::Mat image(240, 320, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 1.5);
  cv::normalize(image, image, 0, 255, cv::NORM_MINMAX);
  return image;
}

struct Case {
  int radius;
  int side;
  bool masked;
};

// The worst distance between the found and the true centre over true positions on a sub-pixel
// grid and predictions up to the radius away in both axes.
double WorstError(const Case& c, int* misses) {
  const cv::Mat image = Texture(7);
  double worst = 0.0;
  *misses = 0;
  cv::Mat mask;
  if (c.masked) {
    // An eye-corner patch: a disc of the eyeball masked out of one side.
    mask = cv::Mat(c.side, c.side, CV_8UC1, cv::Scalar(255));
    cv::circle(mask, cv::Point(c.side - 1, c.side / 2), c.side / 3, cv::Scalar(0), cv::FILLED);
  }
  for (double fx : {0.0, 0.25, 0.5, 0.8})
    for (double fy : {0.0, 0.4, 0.7}) {
      const Eigen::Vector2d truth(150.0 + fx, 110.0 + fy);
      const cv::Mat templ = SamplePatch(image, truth, Eigen::Matrix2d::Identity(), c.side);
      for (int ox = -c.radius; ox <= c.radius; ++ox)
        for (int oy = -c.radius; oy <= c.radius; ++oy) {
          const Eigen::Vector2d predicted = truth + Eigen::Vector2d(ox, oy);
          const auto m = MatchNear(image, templ, predicted, c.radius, mask);
          if (!m) {
            ++*misses;
            continue;
          }
          worst = std::max(worst, (m->centre_px - truth).norm());
        }
    }
  return worst;
}

TEST(TemplateMatchTest, FindsTheTrueCentreFromAnywhereInTheWindow) {
  // Radius 2 and 3 take the direct path, 9 (the tracker's window at 60 px between the eyes) the
  // coarse-to-fine one; 13 and 15 px templates are the tracker's patch sizes at zoom 2-3.
  for (const Case& c : {Case{2, 13, false}, Case{3, 15, false}, Case{9, 13, false},
                        Case{9, 15, false}, Case{9, 15, true}, Case{6, 21, true}}) {
    int misses = 0;
    const double worst = WorstError(c, &misses);
    EXPECT_EQ(misses, 0) << "radius " << c.radius << " side " << c.side;
    // Measured 0.07 px: a template cut at a fractional position is a bilinear blur of the image,
    // and the quadratic through the peak's 3 x 3 samples is not its exact shape. Separate 1-D
    // parabolas were off by up to 0.19 px on this texture (its peaks are elongated along a
    // diagonal); a peak clipped at the window's edge, or a coarse stage that centres the fine
    // search beside the peak, is off by 0.5 px or more.
    EXPECT_LT(worst, 0.1) << "radius " << c.radius << " side " << c.side << " masked " << c.masked;
  }
}

TEST(TemplateMatchTest, StaysInsideItsWindow) {
  // The true place is 4 px beyond a radius-2 window: the result stays within the window and half
  // a pixel (the stereo match must not wander onto another feature).
  const cv::Mat image = Texture(3);
  const Eigen::Vector2d truth(160.3, 120.6);
  const cv::Mat templ = SamplePatch(image, truth, Eigen::Matrix2d::Identity(), 13);
  const Eigen::Vector2d predicted = truth + Eigen::Vector2d(6, 0);
  const auto m = MatchNear(image, templ, predicted, 2);
  ASSERT_TRUE(m);
  const Eigen::Vector2d centre(std::lround(predicted.x()), std::lround(predicted.y()));
  EXPECT_LE((m->centre_px - centre).cwiseAbs().maxCoeff(), 2.5 + 1e-9);  // edge + half a px
}

TEST(TemplateMatchTest, ParabolaPeak) {
  EXPECT_DOUBLE_EQ(ParabolaPeak(1, 2, 1), 0.0);
  EXPECT_NEAR(ParabolaPeak(0.5, 1.0, 0.9), 0.5 * (0.5 - 0.9) / (0.5 - 2 + 0.9), 1e-12);
  EXPECT_DOUBLE_EQ(ParabolaPeak(3, 2, 1), 0.0);  // not a maximum
}

// A scene sampled by two cameras whose pixel grids are offset by (dx, dy) px: a blurred random
// texture at 4x resolution, area-averaged down with and without the offset (a multiple of 1/4 px).
// The second view is also brighter (gain 1.2, offset 10). Unlike a template resampled from the
// image itself, the two are different samplings of one scene, as in stereo.
struct TwoSamplings {
  cv::Mat first, second;
};
TwoSamplings Sample(unsigned seed, int dx4, int dy4, double blur = 4.0) {
  cv::Mat fine(960 + 8, 1280 + 8, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(fine, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(fine, fine, cv::Size(0, 0), blur);
  cv::normalize(fine, fine, 0, 200, cv::NORM_MINMAX);
  TwoSamplings t;
  cv::resize(fine(cv::Rect(4, 4, 1280, 960)), t.first, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
  cv::Mat shifted;
  cv::resize(fine(cv::Rect(4 + dx4, 4 + dy4, 1280, 960)), shifted, cv::Size(320, 240), 0, 0,
             cv::INTER_AREA);
  shifted.convertTo(t.second, CV_8U, 1.2, 10.0);
  return t;
}

TEST(TemplateMatchTest, RefineTranslationLocatesAMatchBetweenTwoSamplings) {
  // A 15 px patch of the second sampling, centred on pixel (150, 110), shows the scene point that
  // lies at (150 + dx, 110 + dy) in the first. Quarter-pixel offsets over a whole pixel; textures
  // from sharp (blur 1 fine px = 1/4 px) to smooth.
  for (double blur : {1.0, 2.0, 4.0, 6.0}) {
    double worst_peak = 0.0, worst_refined = 0.0;
    for (int dx4 = 0; dx4 < 4; ++dx4)
      for (int dy4 = 0; dy4 < 4; ++dy4) {
        const TwoSamplings t = Sample(11, dx4, dy4, blur);
        const Eigen::Vector2d truth(150.0 + dx4 / 4.0, 110.0 + dy4 / 4.0);
        const cv::Mat templ =
            SamplePatch(t.second, {150.0, 110.0}, Eigen::Matrix2d::Identity(), 15);
        const auto m = MatchNear(t.first, templ, truth + Eigen::Vector2d(1, -1), 2);
        ASSERT_TRUE(m);
        const auto r = RefineTranslation(t.first, templ, cv::Mat(), m->centre_px);
        ASSERT_TRUE(r);
        worst_peak = std::max(worst_peak, (m->centre_px - truth).norm());
        worst_refined = std::max(worst_refined, (*r - truth).norm());
      }
    std::cout << "blur " << blur << ": worst error at the correlation peak " << worst_peak
              << " px, refined " << worst_refined << " px\n";
    // Measured 0.165 / 0.092 / 0.050 / 0.045 px at the peak and 0.117 / 0.076 / 0.044 / 0.038
    // refined (blur 1 / 2 / 4 / 6). What is left: the cameras' pixels average the scene over
    // their area, which the bilinear interpolation of both estimates does not model.
    EXPECT_LT(worst_refined, worst_peak) << blur;
    EXPECT_LT(worst_refined, 0.125) << blur;
  }
}

TEST(TemplateMatchTest, RefineTranslationRefusesWhatItCannotRefine) {
  const TwoSamplings t = Sample(5, 2, 1);
  const cv::Mat templ = SamplePatch(t.second, {150.0, 110.0}, Eigen::Matrix2d::Identity(), 15);
  // Flat template: no gradient to follow.
  EXPECT_FALSE(RefineTranslation(t.first, cv::Mat(15, 15, CV_8UC1, cv::Scalar(90)), cv::Mat(),
                                 {150.0, 110.0}));
  // Leaves the image; even-sized template; NaN start; a mask of another size.
  EXPECT_FALSE(RefineTranslation(t.first, templ, cv::Mat(), {3.0, 110.0}));
  EXPECT_FALSE(RefineTranslation(t.first, cv::Mat(14, 14, CV_8UC1, cv::Scalar(9)), cv::Mat(),
                                 {150.0, 110.0}));
  EXPECT_FALSE(RefineTranslation(t.first, templ, cv::Mat(), {NAN, 110.0}));
  EXPECT_FALSE(
      RefineTranslation(t.first, templ, cv::Mat(9, 9, CV_8UC1, cv::Scalar(255)), {150.0, 110.0}));
  // Asked to move at most 0.01 px from a start 0.3 px off: refused.
  EXPECT_FALSE(RefineTranslation(t.first, templ, cv::Mat(), {150.8, 110.25}, 0.01));
  // A masked template still refines (the eyeball left out of an eye corner).
  cv::Mat mask(15, 15, CV_8UC1, cv::Scalar(255));
  cv::circle(mask, cv::Point(14, 7), 5, cv::Scalar(0), cv::FILLED);
  const auto r = RefineTranslation(t.first, templ, mask, {150.3, 110.4});
  ASSERT_TRUE(r);
  EXPECT_LT((*r - Eigen::Vector2d(150.5, 110.25)).norm(), 0.05);
}

TEST(TemplateMatchTest, SamplePatchFloatKeepsTheInterpolatedValues) {
  cv::Mat image(20, 20, CV_8UC1);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) image.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(3 * x);
  const cv::Mat f = SamplePatchFloat(image, {10.5, 10.0}, Eigen::Matrix2d::Identity(), 5);
  ASSERT_EQ(f.type(), CV_32F);
  EXPECT_NEAR(f.at<float>(2, 2), 31.5, 0.1);  // 3 x 10.5, not rounded to 31 or 32
  EXPECT_NEAR(f.at<float>(2, 3), 34.5, 0.1);
}

}  // namespace
}  // namespace ag
