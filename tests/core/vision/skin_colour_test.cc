// The skin chart built from the UCI skin set separates held-out skin from non-skin, marks the
// simulated person's face as skin and the brick wall as not, saves and loads, retrains from a
// region, and rejects corrupt files.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include "core/util/check.h"

#include "core/vision/skin_colour.h"

namespace ag {
namespace {

const std::string kUci = std::string(AG_TEST_BUILD_DATA_DIR) + "/skin/Skin_NonSkin.txt";
const std::string kChart = std::string(AG_RESOURCE_DIR) + "/skin/skin_chart.yml";

TEST(SkinChartTest, SeparatesHeldOutSamples) {
  // Train on even lines, test on odd ones.
  std::ifstream in(kUci);
  ASSERT_TRUE(in.good()) << kUci;
  std::vector<cv::Vec3b> train_s, train_n, test_s, test_n;
  int b, g, r, label, i = 0;
  while (in >> b >> g >> r >> label) {
    auto& set = (i++ % 2 == 0) ? (label == 1 ? train_s : train_n) : (label == 1 ? test_s : test_n);
    set.emplace_back(b, g, r);
  }
  const SkinChart chart = SkinChart::FromSamples(cv::Mat(train_s, true), cv::Mat(train_n, true));
  int true_pos = 0, true_neg = 0;
  for (const auto& c : test_s) true_pos += chart.Probability(c) > 0.5;
  for (const auto& c : test_n) true_neg += chart.Probability(c) <= 0.5;
  const double tpr = double(true_pos) / test_s.size(), tnr = double(true_neg) / test_n.size();
  std::printf("held out: skin %.3f, non-skin %.3f correct (%zu / %zu samples)\n", tpr, tnr,
              test_s.size(), test_n.size());
  // Chrominance alone (no brightness): the classic figure for this set is ~90-95%.
  EXPECT_GT(tpr, 0.90);
  EXPECT_GT(tnr, 0.90);
}

TEST(SkinChartTest, TheShippedChartSeesTheSimulatedFaceAsSkin) {
  const SkinChart chart = SkinChart::Load(kChart);
  const cv::Mat face = cv::imread(std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
  ASSERT_FALSE(face.empty());
  const cv::Mat p = chart.ProbabilityMap(face);
  // Cheeks of the photo (x 190-210 / 240-260, y 130-150) against its dark background corner.
  const double cheeks =
      (cv::mean(p(cv::Rect(190, 130, 20, 20)))[0] + cv::mean(p(cv::Rect(240, 130, 20, 20)))[0]) / 2;
  const double corner = cv::mean(p(cv::Rect(0, 0, 40, 40)))[0];
  std::printf("p_s cheeks %.2f, corner %.2f\n", cheeks, corner);
  EXPECT_GT(cheeks, 0.6);
  EXPECT_LT(corner, 0.3);
}

TEST(SkinChartTest, SavesLoadsAndRetrains) {
  const std::string path = ::testing::TempDir() + "/ag_skin_chart.yml";
  const cv::Mat blue(10, 10, CV_8UC3, cv::Scalar(200, 60, 40));
  const cv::Mat skin(10, 10, CV_8UC3, cv::Scalar(120, 150, 210));
  SkinChart chart = SkinChart::FromSamples(skin, blue);
  chart.Save(path);
  const SkinChart loaded = SkinChart::Load(path);
  EXPECT_EQ(cv::norm(chart.Chart(), loaded.Chart(), cv::NORM_INF), 0.0);
  EXPECT_LT(chart.Probability(cv::Vec3b(200, 60, 40)), 0.1);
  chart.AddSkin(blue, cv::Rect(0, 0, 10, 10));  // the operator says this blue glove is skin
  // Half the skin mass is now this blue, against all of the non-skin mass: P = 0.5 / 1.5.
  EXPECT_NEAR(chart.Probability(cv::Vec3b(200, 60, 40)), 1.0 / 3.0, 0.01);
  EXPECT_THROW(chart.AddSkin(blue, cv::Rect(50, 50, 5, 5)), CheckError);  // outside the image
}

TEST(SkinChartTest, CorruptFilesAreClearErrors) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/ag_bad_chart.yml") << "%YAML:1.0\nbins: 7\n";
  std::ofstream(dir + "/ag_garbage.yml") << "\x01\x02 not yaml {{{";
  std::ofstream(dir + "/ag_bad_uci.txt") << "1 2 3 1\n4 5 x 2\n";
  EXPECT_THROW(SkinChart::Load(dir + "/ag_bad_chart.yml"), CheckError);
  EXPECT_THROW(SkinChart::Load(dir + "/ag_garbage.yml"), CheckError);
  EXPECT_THROW(SkinChart::Load(dir + "/ag_missing.yml"), CheckError);
  try {
    SkinChart::FromUciFile(dir + "/ag_bad_uci.txt");
    FAIL();
  } catch (const CheckError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ag
