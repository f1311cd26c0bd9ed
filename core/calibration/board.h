// Calibration boards: a plain chessboard or a ChArUco board (a chessboard with ArUco markers in its
// white squares, so that a partial view still identifies every corner it shows), described by a
// spec string, drawn as an image (for printing and for the simulator) and detected in images.
//
// Spec strings (docs/calibration.md):
//   chessboard:COLSxROWS:SQUARE_M                      COLSxROWS inner corners (OpenCV's count)
//   charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT           COLSxROWS squares; DICT e.g. 4X4_50
// Board frame: origin at the first inner corner, x along a row, y down the columns, z into the
// board; corner i (chessboard: row-major) is at CornerPoints()[i].
// Plain values; DetectBoard is thread-safe (no shared state).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace ag::calib {

enum class BoardKind { kChessboard, kCharuco };

struct BoardSpec {
  BoardKind kind = BoardKind::kChessboard;
  int cols = 9;             // chessboard: inner corners per row; charuco: squares per row
  int rows = 6;             // chessboard: inner corners per column; charuco: squares per column
  double square_m = 0.025;  // side of one square, m
  double marker_m = 0.0;    // charuco: side of one marker, m (< square_m)
  std::string dictionary;   // charuco: an OpenCV predefined dictionary, e.g. "4X4_50"

  // Inner corners per row and per column.
  int CornerCols() const { return kind == BoardKind::kChessboard ? cols : cols - 1; }
  int CornerRows() const { return kind == BoardKind::kChessboard ? rows : rows - 1; }
  int NumCorners() const { return CornerCols() * CornerRows(); }
  // charuco: a marker's side in cells, its bits and a black border each side (4X4: 6); 0 else.
  int MarkerCells() const;
  // Corner positions in the board frame, m, indexed by corner id.
  std::vector<cv::Point3f> CornerPoints() const;
  // The board's outer edge in the board frame (the squares' outline; for a chessboard one square
  // beyond the outer inner corners), clockwise from the top left, m.
  std::vector<cv::Point3f> OutlinePoints() const;
  std::string ToString() const;
};

// Parses a spec string. Throws std::invalid_argument naming the part that is wrong (numbers are
// parsed strictly; at least 3x3 corners, at most 64 a side; squares 1 mm - 1 m; markers smaller
// than their squares; a dictionary with enough markers for the board's white squares).
BoardSpec ParseBoardSpec(const std::string& text);

// The board as a grey image with `px_per_square` pixels per square and a white margin of
// `margin_px`, for printing or as a texture; the board's outline starts at (margin_px, margin_px).
// Throws std::invalid_argument when the squares are too small for the markers' bits.
cv::Mat DrawBoard(const BoardSpec& spec, int px_per_square, int margin_px);

// One view of a board: the corners found and their ids.
struct BoardDetection {
  std::vector<cv::Point2f> image_points;  // px, sub-pixel
  std::vector<int> ids;                   // corner ids (index into CornerPoints())
  std::string problem;                    // why nothing usable was found ("" when found)
  bool Found() const { return problem.empty(); }
  std::vector<cv::Point3f> ObjectPoints(const BoardSpec& spec) const;
};

struct DetectOptions {
  // Corners a ChArUco view needs to count (a chessboard view needs all of them).
  int min_charuco_corners = 6;
  // Largest mean edge width (px, OpenCV's estimateChessboardSharpness) of a chessboard view that
  // still counts; blurrier views are refused as "blurred".
  double max_edge_width_px = 4.0;
  // Half size of the sub-pixel search window, px; 0 (the default) adapts it to the corner spacing
  // (a third of it, at most 11). OpenCV's calibration sample uses a fixed 11, which on small
  // boards reaches the neighbouring corners (docs/calibration.md has the figures).
  int subpix_half_window_px = 0;
  // Detected markers a ChArUco corner needs next to it (OpenCV's interpolateCornersCharuco
  // minMarkers, 1 or 2). With 2 (OpenCV's default) a corner needs both its diagonal markers,
  // which small markers at a wide zoom seldom give.
  int charuco_min_markers = 1;
  bool Check() const;
};

// Finds the board in a grey or colour image.
BoardDetection DetectBoard(const cv::Mat& image, const BoardSpec& spec,
                           const DetectOptions& options = {});

}  // namespace ag::calib
