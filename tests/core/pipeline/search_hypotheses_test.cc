#include "core/pipeline/search_hypotheses.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/util/check.h"

namespace ag {
namespace {

using Curve = std::vector<std::pair<double, double>>;

Curve Sampled(const std::vector<double>& scores) {
  Curve c;
  for (std::size_t i = 0; i < scores.size(); ++i) c.emplace_back(0.25 + 0.01 * i, scores[i]);
  return c;
}

TEST(SearchHypothesesTest, KeepsSeparatedPeaksWithinTheMarginBestFirst) {
  //                 0     1     2     3     4     5     6     7     8     9    10
  const Curve c = Sampled({0.1, 0.40, 0.2, 0.3, 0.45, 0.44, 0.2, 0.1, 0.42, 0.3, 0.1});
  HypothesisOptions o;
  o.margin = 0.06;
  o.separation_m = 0.025;
  const auto h = SearchHypotheses(c, o);
  ASSERT_EQ(h.size(), 3u);
  EXPECT_DOUBLE_EQ(h[0].d_m, 0.29);  // 0.45
  EXPECT_DOUBLE_EQ(h[1].d_m, 0.33);  // 0.42
  EXPECT_DOUBLE_EQ(h[2].d_m, 0.26);  // 0.40 (0.30 at index 3 is not a peak)
  o.max_count = 2;
  EXPECT_EQ(SearchHypotheses(c, o).size(), 2u);
  o.margin = 0.035;  // 0.40 is 0.05 below the best, 0.42 only 0.03
  ASSERT_EQ(SearchHypotheses(c, o).size(), 2u);
  EXPECT_DOUBLE_EQ(SearchHypotheses(c, o)[1].d_m, 0.33);
}

TEST(SearchHypothesesTest, APeakNearABetterOneIsTheSameSurface) {
  const Curve c = Sampled({0.1, 0.50, 0.3, 0.49, 0.2, 0.1, 0.1, 0.48, 0.1});
  HypothesisOptions o;
  o.separation_m = 0.04;
  const auto h = SearchHypotheses(c, o);
  ASSERT_EQ(h.size(), 2u);
  EXPECT_DOUBLE_EQ(h[0].d_m, 0.26);
  EXPECT_DOUBLE_EQ(h[1].d_m, 0.32);  // 0.28 lies 2 cm from the best
}

TEST(SearchHypothesesTest, EndsAreNotPeaksUnlessNothingElseIs) {
  // Rising into the segment's start: the best value is at the end, the interior peak wins.
  const Curve c = Sampled({0.9, 0.5, 0.3, 0.4, 0.3});
  const auto h = SearchHypotheses(c, {});
  ASSERT_EQ(h.size(), 1u);
  EXPECT_DOUBLE_EQ(h[0].d_m, 0.28);
  // Monotonic: no interior peak, the best point is the only hypothesis.
  const auto m = SearchHypotheses(Sampled({0.1, 0.2, 0.3, 0.4}), {});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_DOUBLE_EQ(m[0].d_m, 0.28);
  EXPECT_TRUE(SearchHypotheses({}, {}).empty());
}

TEST(SearchHypothesesTest, NonFiniteScoresAreNotPeaksAndBadOptionsThrow) {
  const double nan = std::nan("");
  const auto h = SearchHypotheses(Sampled({0.1, nan, 0.1, 0.3, 0.2}), {});
  ASSERT_EQ(h.size(), 1u);
  EXPECT_DOUBLE_EQ(h[0].d_m, 0.28);
  HypothesisOptions bad;
  bad.max_count = 0;
  EXPECT_THROW(SearchHypotheses(Sampled({0.1, 0.2, 0.1}), bad), CheckError);
}

TEST(SearchHypothesesTest, InteriorPeaksAreInTheCurvesOrder) {
  const auto p = InteriorPeaks(Sampled({0.9, 0.2, 0.4, 0.3, 0.5, 0.5, 0.1}));
  ASSERT_EQ(p.size(), 3u);  // 0.4, and both points of the 0.5 plateau; the end's 0.9 is not
  EXPECT_DOUBLE_EQ(p[0].d_m, 0.27);
  EXPECT_DOUBLE_EQ(p[1].d_m, 0.29);
  EXPECT_DOUBLE_EQ(p[2].d_m, 0.30);
  EXPECT_TRUE(InteriorPeaks(Sampled({0.1, 0.2})).empty());
}

TEST(SearchHypothesesTest, BestOnCurveTakesTheFirstOfEqualScores) {
  const LinePeak b = BestOnCurve(Sampled({0.2, 0.5, 0.5, 0.1}));
  EXPECT_DOUBLE_EQ(b.d_m, 0.26);
  EXPECT_DOUBLE_EQ(b.score, 0.5);
  EXPECT_DOUBLE_EQ(BestOnCurve({}).score, -2.0);
}

TEST(SearchHypothesesTest, FirstGapIsTheNearestUncoveredStretch) {
  // Nothing covered: the whole segment.
  auto g = FirstGap({}, 0.25, 0.90, 0.02);
  ASSERT_TRUE(g);
  EXPECT_DOUBLE_EQ(g->first, 0.25);
  EXPECT_DOUBLE_EQ(g->second, 0.90);
  // Unsorted, overlapping windows, one reaching outside: the stretch between them.
  g = FirstGap({{0.55, 0.77}, {0.15, 0.40}, {0.30, 0.47}}, 0.25, 0.90, 0.02);
  ASSERT_TRUE(g);
  EXPECT_DOUBLE_EQ(g->first, 0.47);
  EXPECT_DOUBLE_EQ(g->second, 0.55);
  // A stretch shorter than min_len is no gap; the next one is.
  g = FirstGap({{0.25, 0.47}, {0.48, 0.70}}, 0.25, 0.90, 0.02);
  ASSERT_TRUE(g);
  EXPECT_DOUBLE_EQ(g->first, 0.70);
  EXPECT_DOUBLE_EQ(g->second, 0.90);
  // Covered to the end (and beyond): none.
  EXPECT_FALSE(FirstGap({{0.20, 0.60}, {0.59, 0.95}}, 0.25, 0.90, 0.02));
  // A window beyond the segment does not cut the last gap short of hi.
  g = FirstGap({{0.25, 0.60}, {0.95, 1.10}}, 0.25, 0.90, 0.02);
  ASSERT_TRUE(g);
  EXPECT_DOUBLE_EQ(g->second, 0.90);
}

}  // namespace
}  // namespace ag
