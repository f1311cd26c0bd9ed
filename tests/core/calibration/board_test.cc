#include "core/calibration/board.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace ag::calib {
namespace {

TEST(BoardSpecTest, ParsesBothKindsAndPrintsThemBack) {
  const BoardSpec c = ParseBoardSpec("chessboard:9x6:0.025");
  EXPECT_EQ(c.kind, BoardKind::kChessboard);
  EXPECT_EQ(c.NumCorners(), 54);
  EXPECT_EQ(ParseBoardSpec(c.ToString()).ToString(), c.ToString());
  const BoardSpec a = ParseBoardSpec("charuco:7x5:0.04:0.03:DICT_4X4_50");
  EXPECT_EQ(a.kind, BoardKind::kCharuco);
  EXPECT_EQ(a.dictionary, "4X4_50");
  EXPECT_EQ(a.NumCorners(), 6 * 4);
  EXPECT_EQ(a.CornerPoints().size(), 24u);
  EXPECT_EQ(ParseBoardSpec(a.ToString()).ToString(), a.ToString());
}

TEST(BoardSpecTest, RefusesMalformedSpecsNamingThePart) {
  struct Case {
    const char* spec;
    const char* says;
  };
  for (const Case& c :
       {Case{"", "give chessboard"}, Case{"grid:9x6:0.02", "give chessboard"},
        Case{"chessboard:9x6", "takes COLSxROWS:SQUARE_M"},
        Case{"chessboard:9by6:0.02", "not COLSxROWS"}, Case{"chessboard:9x6:0x10", "not a number"},
        Case{"chessboard:9x6:0.02 ", "not a number"}, Case{"chessboard:9x6:nan", "not a number"},
        Case{"chessboard:9x6:5", "out of range"}, Case{"chessboard:2x6:0.02", "at least 3x3"},
        Case{"chessboard:100x6:0.02", "out of range"},
        Case{"charuco:7x5:0.04:0.05:4X4_50", "20-100 %"},
        Case{"charuco:7x5:0.04:0.03:4X4_7", "unknown ArUco dictionary"},
        Case{"charuco:20x20:0.04:0.03:4X4_50", "only 50"}}) {
    try {
      ParseBoardSpec(c.spec);
      ADD_FAILURE() << c.spec << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos)
          << c.spec << ": " << e.what();
    }
  }
}

// Draws a board, warps it into an image with a known homography and returns the image and the
// true pixel of every corner.
struct Warped {
  cv::Mat image;
  std::vector<cv::Point2f> truth;
};
Warped WarpBoard(const BoardSpec& spec, const cv::Mat& h_image_from_board_px, int pps, int margin,
                 cv::Size size) {
  const cv::Mat drawn = DrawBoard(spec, pps, margin);
  Warped w;
  cv::warpPerspective(drawn, w.image, h_image_from_board_px, size, cv::INTER_AREA,
                      cv::BORDER_CONSTANT, cv::Scalar(255));
  std::vector<cv::Point2f> board_px;
  for (const auto& p : spec.CornerPoints())
    board_px.emplace_back(margin + p.x / spec.square_m * pps - 0.5f,
                          margin + p.y / spec.square_m * pps - 0.5f);
  cv::perspectiveTransform(board_px, w.truth, h_image_from_board_px);
  return w;
}

cv::Mat Homography(double scale, double angle_deg, double tilt, cv::Point2d shift) {
  const double a = angle_deg * CV_PI / 180;
  return (cv::Mat_<double>(3, 3) << scale * std::cos(a), -scale * std::sin(a), shift.x,
          scale * std::sin(a), scale * std::cos(a), shift.y, tilt, 0.0, 1.0);
}

// The drawn board and CornerPoints agree (corner ids and positions), for both kinds, whichever
// way the board is turned: the detector finds every corner without bias (mean error below
// 0.1 px, where a half-pixel convention slip shows as 0.4-0.6 px) and within 0.3 px (the warped
// image's bilinear aliasing of hard edges at a scale of 0.55 moves single corners by up to about
// 0.2 px; a square is 22 px).
TEST(BoardDetectionTest, FindsEveryCornerOfTheDrawnBoardWithItsId) {
  for (const char* text : {"chessboard:9x6:0.025", "charuco:7x5:0.04:0.03:4X4_50"}) {
    const BoardSpec spec = ParseBoardSpec(text);
    for (double angle : {5.0, 185.0}) {
      // ChArUco squares at 36 px: its refinement window must stay inside the gap between a
      // corner and the markers' borders (an eighth of a square), too small on smaller squares.
      const double scale = spec.kind == BoardKind::kCharuco ? 0.9 : 0.55;
      const Warped w = WarpBoard(
          spec,
          Homography(scale, angle, 1e-5, {angle > 90 ? 560.0 : 80.0, angle > 90 ? 400.0 : 90.0}),
          40, 20, {640, 480});
      const BoardDetection d = DetectBoard(w.image, spec);
      ASSERT_TRUE(d.Found()) << text << " at " << angle << ": " << d.problem;
      ASSERT_EQ(d.ids.size(), static_cast<std::size_t>(spec.NumCorners())) << text;
      double worst = 0;
      cv::Point2f mean(0, 0);
      for (std::size_t i = 0; i < d.ids.size(); ++i) {
        worst = std::max(worst, cv::norm(d.image_points[i] - w.truth[d.ids[i]]));
        mean += (d.image_points[i] - w.truth[d.ids[i]]) / static_cast<float>(d.ids.size());
      }
      EXPECT_LT(worst, 0.3) << text << " turned " << angle << " deg";
      EXPECT_LT(cv::norm(mean), 0.1) << text << " turned " << angle << " deg";
    }
  }
}

TEST(BoardDetectionTest, APartialChArUcoViewStillNamesItsCorners) {
  const BoardSpec spec = ParseBoardSpec("charuco:7x5:0.04:0.03:4X4_50");
  const Warped w = WarpBoard(spec, Homography(0.9, 3, 0, {-150, 20}), 40, 20, {320, 240});
  const BoardDetection d = DetectBoard(w.image, spec);
  ASSERT_TRUE(d.Found()) << d.problem;
  EXPECT_LT(d.ids.size(), static_cast<std::size_t>(spec.NumCorners()));
  for (std::size_t i = 0; i < d.ids.size(); ++i)
    EXPECT_LT(cv::norm(d.image_points[i] - w.truth[d.ids[i]]), 0.3) << "corner " << d.ids[i];
}

TEST(BoardDetectionTest, SaysWhyNothingWasFound) {
  const BoardSpec chess = ParseBoardSpec("chessboard:9x6:0.025");
  EXPECT_NE(DetectBoard(cv::Mat(), chess).problem.find("empty"), std::string::npos);
  const cv::Mat blank(240, 320, CV_8UC1, cv::Scalar(128));
  EXPECT_NE(DetectBoard(blank, chess).problem.find("no 9x6 chessboard"), std::string::npos);
  const BoardSpec charuco = ParseBoardSpec("charuco:7x5:0.04:0.03:4X4_50");
  EXPECT_NE(DetectBoard(blank, charuco).problem.find("no ArUco marker"), std::string::npos);
  // The wrong size: a 9x6 board looked for as 8x6.
  const Warped w = WarpBoard(chess, Homography(0.55, 5, 0, {80, 90}), 40, 20, {640, 480});
  EXPECT_FALSE(DetectBoard(w.image, ParseBoardSpec("chessboard:8x6:0.025")).Found());
}

// A view blurred by a 9 px box filter is refused as blurred (the sharp one passes: its edges are
// about 1-2 px wide, the blurred one's about 5 px).
TEST(BoardDetectionTest, RefusesABlurredView) {
  const BoardSpec spec = ParseBoardSpec("chessboard:9x6:0.025");
  const Warped w = WarpBoard(spec, Homography(0.55, 5, 0, {80, 90}), 40, 20, {640, 480});
  ASSERT_TRUE(DetectBoard(w.image, spec).Found());
  cv::Mat blurred;
  cv::blur(w.image, blurred, cv::Size(9, 9));
  const BoardDetection d = DetectBoard(blurred, spec);
  EXPECT_NE(d.problem.find("blurred"), std::string::npos) << d.problem;
}

}  // namespace
}  // namespace ag::calib
