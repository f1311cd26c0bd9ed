// Calibration board specs (core/calibration/board.h, the CLI's --board). Properties:
//  - a spec is accepted or refused with std::invalid_argument, nothing else;
//  - an accepted spec prints back (ToString) to a spec that parses to the same board;
//  - its corner grid is 3-64 a side and CornerPoints has NumCorners points, all on the board
//    (inside its outline) and in the plane z = 0;
//  - drawing it gives an image of the outline's size, or (markers too small to draw at 2 px a
//    square) std::invalid_argument; at 48 px a square every board up to 100 squares draws.
#include <cmath>
#include <stdexcept>

#include "core/calibration/board.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (ag::fuzz::Quiet(), true);
  (void)quiet;
  if (size > 256) return 0;
  const std::string text = ag::fuzz::AsString(data, size);
  ag::calib::BoardSpec spec;
  try {
    spec = ag::calib::ParseBoardSpec(text);
  } catch (const std::invalid_argument& e) {
    ag::fuzz::Rejected(e);
    return 0;
  }
  const ag::calib::BoardSpec again = ag::calib::ParseBoardSpec(spec.ToString());
  AG_FUZZ_ASSERT(again.ToString() == spec.ToString() && again.kind == spec.kind &&
                     again.cols == spec.cols && again.rows == spec.rows &&
                     again.dictionary == spec.dictionary,
                 text);
  AG_FUZZ_ASSERT(std::abs(again.square_m - spec.square_m) <= 1e-9 * spec.square_m, text);
  AG_FUZZ_ASSERT(spec.CornerCols() >= 3 && spec.CornerRows() >= 3 && spec.CornerCols() <= 64 &&
                     spec.CornerRows() <= 64,
                 text);
  const auto corners = spec.CornerPoints();
  AG_FUZZ_ASSERT(static_cast<int>(corners.size()) == spec.NumCorners(), text);
  const auto outline = spec.OutlinePoints();
  for (const auto& c : corners)
    AG_FUZZ_ASSERT(c.z == 0 && c.x > 0 && c.y > 0 && c.x < outline[2].x && c.y < outline[2].y,
                   text);
  for (int px : {2, 48}) {
    if (px == 48 && (spec.CornerCols() + 1) * (spec.CornerRows() + 1) > 100) continue;
    try {
      const cv::Mat image = ag::calib::DrawBoard(spec, px, 1);
      AG_FUZZ_ASSERT(image.cols == px * (spec.CornerCols() + 1) + 2 &&
                         image.rows == px * (spec.CornerRows() + 1) + 2,
                     text);
    } catch (const std::invalid_argument& e) {
      AG_FUZZ_ASSERT(px == 2 && spec.kind == ag::calib::BoardKind::kCharuco, text);
    }
  }
  return 0;
}
