// The attention particle filter converges on a moving skin blob and stays there as it moves;
// without one p_o stays low; skin that does not move, or motion without skin, is not a person.
#include <gtest/gtest.h>

#include "core/util/check.h"

#include "core/vision/attention_filter.h"

namespace ag {
namespace {

// An 80x60 grid over 320x240 with a disc of radius 24 px at `centre` moving at `velocity`
// (px/frame): p_m = pm inside, skin = ps inside, zero elsewhere.
void Blob(const Eigen::Vector2d& centre, const Eigen::Vector2d& velocity, double pm, double ps,
          FlowField* flow, cv::Mat* skin) {
  flow->cols = 80;
  flow->rows = 60;
  flow->spacing_px = 4.0;
  flow->patches.assign(80 * 60, FlowPatch());
  *skin = cv::Mat::zeros(60, 80, CV_32F);
  for (int r = 0; r < 60; ++r)
    for (int c = 0; c < 80; ++c) {
      FlowPatch& p = flow->At(c, r);
      p.centre_px = Eigen::Vector2d((c + 0.5) * 4, (r + 0.5) * 4);
      if ((p.centre_px - centre).norm() < 24.0) {
        p.flow_px = velocity;
        p.p_m = pm;
        skin->at<float>(r, c) = static_cast<float>(ps);
      }
    }
}

TEST(AttentionFilterTest, ConvergesOnAMovingSkinBlobAndFollowsIt) {
  AttentionFilter filter(320, 240);
  FlowField flow;
  cv::Mat skin;
  Eigen::Vector2d centre(100, 80);
  const Eigen::Vector2d velocity(3.0, 1.0);
  AttentionEstimate e;
  for (int frame = 0; frame < 40; ++frame) {
    Blob(centre, velocity, 1.0, 1.0, &flow, &skin);
    e = filter.Update(flow, skin);
    centre += velocity;
  }
  EXPECT_TRUE(e.present);
  EXPECT_GT(e.p_o, 0.5);  // most particles on the blob (10% re-seeded each cycle)
  // The centroid lags the blob by about one frame (it is measured before the blob moves on) and
  // the re-seeded 10% pull it slightly toward the image centre: within 6 px.
  EXPECT_LT((e.centroid_px - (centre - velocity)).norm(), 6.0);
}

TEST(AttentionFilterTest, TwoPeopleTheCentroidIsOnOneNotBetween) {
  AttentionFilter filter(320, 240);
  FlowField flow, other;
  cv::Mat skin, skin2;
  Blob(Eigen::Vector2d(80, 120), Eigen::Vector2d::Zero(), 1.0, 1.0, &flow, &skin);
  Blob(Eigen::Vector2d(240, 120), Eigen::Vector2d::Zero(), 1.0, 1.0, &other, &skin2);
  for (std::size_t i = 0; i < flow.patches.size(); ++i)  // both blobs in one field
    if (other.patches[i].p_m > 0) {
      flow.patches[i] = other.patches[i];
      skin.at<float>(static_cast<int>(i) / 80, static_cast<int>(i) % 80) =
          skin2.at<float>(static_cast<int>(i) / 80, static_cast<int>(i) % 80);
    }
  AttentionEstimate e;
  for (int frame = 0; frame < 10; ++frame) e = filter.Update(flow, skin);
  const double to_left = (e.centroid_px - Eigen::Vector2d(80, 120)).norm();
  const double to_right = (e.centroid_px - Eigen::Vector2d(240, 120)).norm();
  EXPECT_LT(std::min(to_left, to_right), 8.0);  // on one of them (within the blob's 24 px)
  // Equal evidence: both clusters survive 10 cycles, and eq 11's mean lies between, on nobody.
  const double mean_to_nearest = std::min((e.mean_px - Eigen::Vector2d(80, 120)).norm(),
                                          (e.mean_px - Eigen::Vector2d(240, 120)).norm());
  EXPECT_GT(mean_to_nearest, 24.0);
}

// A tracker's focus keeps the centroid on the person it follows when a second, equally strong
// one is in view; without the focus the heavier mode wins, whichever it is.
TEST(AttentionFilterTest, TheFocusPicksTheTrackedPersonOfTwo) {
  FlowField flow, other;
  cv::Mat skin, skin2;
  Blob(Eigen::Vector2d(80, 120), Eigen::Vector2d::Zero(), 1.0, 1.0, &flow, &skin);
  Blob(Eigen::Vector2d(240, 120), Eigen::Vector2d::Zero(), 1.0, 1.0, &other, &skin2);
  for (std::size_t i = 0; i < flow.patches.size(); ++i)
    if (other.patches[i].p_m > 0) {
      flow.patches[i] = other.patches[i];
      skin.at<float>(static_cast<int>(i) / 80, static_cast<int>(i) % 80) = 1.0f;
    }
  for (const Eigen::Vector2d& tracked : {Eigen::Vector2d(80, 120), Eigen::Vector2d(240, 120)}) {
    AttentionFilter filter(320, 240);
    AttentionEstimate e;
    for (int frame = 0; frame < 10; ++frame) {
      filter.SetFocus(tracked + Eigen::Vector2d(10, -6));  // a prediction 12 px off
      e = filter.Update(flow, skin);
    }
    EXPECT_LT((e.centroid_px - tracked).norm(), 8.0) << tracked.transpose();
  }
}

TEST(AttentionFilterTest, NothingThereMeansNoPerson) {
  AttentionFilter filter(320, 240);
  FlowField flow;
  cv::Mat skin;
  Blob(Eigen::Vector2d(-100, -100), Eigen::Vector2d::Zero(), 0, 0, &flow, &skin);  // off image
  AttentionEstimate e;
  for (int frame = 0; frame < 30; ++frame) e = filter.Update(flow, skin);
  EXPECT_NEAR(e.p_o, 0.01, 1e-9);  // alpha_m * alpha_s everywhere
  EXPECT_FALSE(e.present);
}

TEST(AttentionFilterTest, StillSkinOrSkinlessMotionIsNotAPerson) {
  for (const auto& [pm, ps] : {std::pair{0.0, 1.0}, std::pair{1.0, 0.0}}) {
    AttentionFilter filter(320, 240);
    FlowField flow;
    cv::Mat skin;
    Blob(Eigen::Vector2d(160, 120), Eigen::Vector2d::Zero(), pm, ps, &flow, &skin);
    AttentionEstimate e;
    for (int frame = 0; frame < 30; ++frame) e = filter.Update(flow, skin);
    // Each cue alone weighs at most 1 * 0.1: the mean cannot exceed the 0.1 threshold.
    EXPECT_LE(e.p_o, 0.1 + 1e-12);
    EXPECT_FALSE(e.present);
  }
}

TEST(AttentionFilterTest, NanMeasurementsCountAsNoEvidence) {
  AttentionFilter filter(320, 240);
  FlowField flow;
  cv::Mat skin;
  Blob(Eigen::Vector2d(160, 120), Eigen::Vector2d::Zero(), 1.0, 1.0, &flow, &skin);
  skin.setTo(std::nan(""));
  for (auto& p : flow.patches) p.p_m = std::nan("");
  const AttentionEstimate e = filter.Update(flow, skin);
  EXPECT_TRUE(std::isfinite(e.p_o));
  EXPECT_TRUE(e.centroid_px.allFinite());
  EXPECT_FALSE(e.present);
}

TEST(AttentionFilterTest, RejectsAMismatchedSkinGrid) {
  AttentionFilter filter(320, 240);
  FlowField flow;
  cv::Mat skin;
  Blob(Eigen::Vector2d(160, 120), Eigen::Vector2d::Zero(), 1, 1, &flow, &skin);
  EXPECT_THROW(filter.Update(flow, cv::Mat::zeros(10, 10, CV_32F)), CheckError);
}

TEST(AttentionFilterTest, IsDeterministicForASeed) {
  FlowField flow;
  cv::Mat skin;
  Blob(Eigen::Vector2d(200, 60), Eigen::Vector2d(1, 0), 1, 1, &flow, &skin);
  AttentionFilter a(320, 240), b(320, 240);
  for (int i = 0; i < 5; ++i) {
    a.Update(flow, skin);
    b.Update(flow, skin);
  }
  EXPECT_EQ(a.Estimate().centroid_px, b.Estimate().centroid_px);
}

}  // namespace
}  // namespace ag
