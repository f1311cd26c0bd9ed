// The face tracker's template search: a patch cut at a known sub-pixel position of a smooth
// textured image is found there again, from predictions anywhere in the search window, on the
// direct path (small windows) and the coarse-to-fine path (wider windows), with and without a mask.
#include "core/vision/template_match.h"

#include <cmath>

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

}  // namespace
}  // namespace ag
