// The attention tracker on synthetic frames: a blue textured disc moving across a static,
// skin-coloured textured surface (the surface around its outline should not borrow the disc's
// motion), and a skin-coloured textured disc moving over a grey surface (a person), both also with
// the still-skin background of a still camera; and the image motion FlowAt measures. All with the
// shipped skin chart.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/vision/attention_tracker.h"

namespace ag {
namespace {

// A noise texture of the given mean colour (BGR) and contrast, deterministic in `seed`.
cv::Mat Texture(int w, int h, const cv::Scalar& mean, double contrast, unsigned seed) {
  cv::RNG rng(seed);
  cv::Mat noise(h / 4, w / 4, CV_32F);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::resize(noise, noise, cv::Size(w, h), 0, 0, cv::INTER_CUBIC);
  cv::Mat out(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double k = 1.0 + contrast * noise.at<float>(y, x);
      out.at<cv::Vec3b>(y, x) =
          cv::Vec3b(cv::saturate_cast<uchar>(mean[0] * k), cv::saturate_cast<uchar>(mean[1] * k),
                    cv::saturate_cast<uchar>(mean[2] * k));
    }
  return out;
}

// Frame i: `disc` (a texture) masked to a circle of radius 18 px at x = 90 + 5 i, y = 120, over
// `background`.
cv::Mat Frame(const cv::Mat& background, const cv::Mat& disc, int i) {
  cv::Mat f = background.clone();
  const cv::Point c(90 + 5 * i, 120);
  cv::Mat mask = cv::Mat::zeros(f.size(), CV_8U);
  cv::circle(mask, c, 18, cv::Scalar(255), cv::FILLED, cv::LINE_AA);
  cv::Mat shifted;
  const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, 5 * i, 0, 1, 0);
  cv::warpAffine(disc, shifted, m, f.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  shifted.copyTo(f, mask);
  return f;
}

double MaxPo(const cv::Mat& background, const cv::Mat& disc, const AttentionOptions& options,
             bool still_background = false) {
  const SkinChart chart = SkinChart::Load(std::string(AG_RESOURCE_DIR) + "/skin/skin_chart.yml");
  AttentionTracker tracker(320, 240, chart, options);
  tracker.SetStillBackground(still_background);
  double best = 0;
  for (int i = 0; i < 24; ++i) {
    const AttentionEstimate e = tracker.Process(Frame(background, disc, i));
    if (i >= 4) best = std::max(best, e.p_o);
  }
  return best;
}

const cv::Scalar kSkinBgr(120, 150, 200), kBlueBgr(170, 90, 40), kGreyBgr(128, 128, 128);

TEST(AttentionTrackerTest, AMovingNonSkinObjectOnASkinColouredSurfaceIsNoPerson) {
  const cv::Mat table = Texture(320, 240, kSkinBgr, 0.08, 1);
  const cv::Mat ball = Texture(320, 240, kBlueBgr, 0.4, 2);
  const double full = MaxPo(table, ball, AttentionOptions());
  AttentionOptions plain;
  plain.forward_backward_px = 0;
  plain.motion_consistent_skin = false;
  const double without = MaxPo(table, ball, plain);
  std::printf("max p_o: %.3f with the checks, %.3f without\n", full, without);
  // Measured 0.191 with the checks, 0.378 without. The forward-backward check and the
  // motion-consistent skin halve the evidence the outline gets, but do not remove it: the table
  // the disc uncovers matches itself shifted (smooth texture), so its pixels look as if they moved
  // with the disc and are skin in both frames. (distractors_only's false attention, issue 6; the
  // still-skin background below removes it while the camera is still.)
  EXPECT_LT(full, 0.6 * without);
  EXPECT_LT(full, 0.25);
}

// With the camera still and nothing tracked, the skin that stands still is background: the table
// gives the disc's outline no skin, and the skin disc on the grey wall is still a person.
TEST(AttentionTrackerTest, StillSkinIsBackgroundWhileTheCameraIsStill) {
  const cv::Mat table = Texture(320, 240, kSkinBgr, 0.08, 1);
  const cv::Mat ball = Texture(320, 240, kBlueBgr, 0.4, 2);
  const cv::Mat wall = Texture(320, 240, kGreyBgr, 0.3, 3);
  const cv::Mat hand = Texture(320, 240, kSkinBgr, 0.15, 4);
  const double ball_po = MaxPo(table, ball, AttentionOptions(), true);
  const double hand_po = MaxPo(wall, hand, AttentionOptions(), true);
  std::printf("max p_o with the still-skin background: ball %.3f, hand %.3f\n", ball_po, hand_po);
  // Measured 0.076 and 0.664 (without it 0.191 and 0.658). Motion alone gives each particle 0.1
  // (eq 10), the presence threshold: the ball stays under it.
  EXPECT_LT(ball_po, 0.1);
  EXPECT_GT(hand_po, 0.3);
  AttentionOptions off;
  off.background_skin_frames = 0;
  EXPECT_GT(MaxPo(table, ball, off, true), 0.15);  // the option turns it off
}

TEST(AttentionTrackerTest, AMovingSkinObjectIsAPerson) {
  const cv::Mat wall = Texture(320, 240, kGreyBgr, 0.3, 3);
  const cv::Mat hand = Texture(320, 240, kSkinBgr, 0.15, 4);
  const double full = MaxPo(wall, hand, AttentionOptions());
  std::printf("max p_o: %.3f\n", full);
  EXPECT_GT(full, 0.1);
}

// The target's own image motion around a point (what the person tracker gives its Kalman filter
// as a velocity measurement): a skin disc moving 5 px per frame, the same disc standing still
// (zero, where the motion evidence p_m only says "nothing"), and no skin at all.
TEST(AttentionTrackerTest, FlowAtGivesTheTargetsImageMotion) {
  const SkinChart chart = SkinChart::Load(std::string(AG_RESOURCE_DIR) + "/skin/skin_chart.yml");
  const cv::Mat wall = Texture(320, 240, kGreyBgr, 0.3, 3);
  const cv::Mat hand = Texture(320, 240, kSkinBgr, 0.15, 4);
  AttentionTracker moving(320, 240, chart), still(320, 240, chart);
  EXPECT_FALSE(moving.FlowAt(Eigen::Vector2d(90, 120), 12).has_value());  // no flow yet
  for (int i = 0; i < 6; ++i) {
    moving.Process(Frame(wall, hand, i));
    still.Process(Frame(wall, hand, 0));
  }
  const auto m = moving.FlowAt(Eigen::Vector2d(90 + 5 * 5, 120), 12);
  const auto s = still.FlowAt(Eigen::Vector2d(90, 120), 12);
  ASSERT_TRUE(m.has_value());
  ASSERT_TRUE(s.has_value());
  std::printf("moving (%.3f, %.3f) px/frame, support %.1f; still (%.3f, %.3f)\n", m->flow_px.x(),
              m->flow_px.y(), m->support, s->flow_px.x(), s->flow_px.y());
  // Sub-pixel: the Bayesian flow's prior pulls a 5 px move in a little; 0.3 px is 6%.
  EXPECT_NEAR(m->flow_px.x(), 5.0, 0.3);
  EXPECT_NEAR(m->flow_px.y(), 0.0, 0.3);
  EXPECT_LT(s->flow_px.norm(), 0.1);
  EXPECT_GT(m->support, 3.0);
  EXPECT_TRUE((m->covariance.diagonal().array() > 0).all());
  // The grey wall, away from the disc: no skin, no measurement.
  EXPECT_FALSE(moving.FlowAt(Eigen::Vector2d(260, 40), 12).has_value());
}

}  // namespace
}  // namespace ag
