// OpenCV's real stereo chessboard images (tests/data/stereo_calibration), detected once per test
// binary: 13 left and 13 right 640x480 views of a 9x6 board with 25 mm squares.
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/calibration/mono_calibration.h"
#include "core/util/image_file.h"

namespace ag::calib {

struct RealViews {
  std::vector<CalibrationView> views;
  cv::Size size;
  std::string problems;
};

inline RealViews LoadRealViews(const std::string& side, const DetectOptions& options = {}) {
  const BoardSpec spec = ParseBoardSpec("chessboard:9x6:0.025");
  RealViews r;
  for (const char* n :
       {"01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14"}) {
    const std::string name = side + n + ".jpg";
    const cv::Mat image =
        ReadImageFile(std::string(AG_TEST_DATA_DIR) + "/stereo_calibration/" + name,
                      "calibration image", cv::IMREAD_GRAYSCALE);
    r.size = image.size();
    const BoardDetection d = DetectBoard(image, spec, options);
    if (d.Found())
      r.views.push_back(MakeView(name, d, spec));
    else
      r.problems += name + ": " + d.problem + "\n";
  }
  return r;
}

}  // namespace ag::calib
