// Skin chart YAML (core/vision/skin_colour.h): CheckStructure, FileStorage matrices and the
// chart rebuild. An accepted chart must hold probabilities in [0, 1].
#include <opencv2/core.hpp>

#include "core/util/check.h"
#include "core/vision/skin_colour.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (ag::fuzz::Quiet(), true);
  (void)quiet;
  if (size > (256 << 10)) return 0;  // the shipped chart is 15 KB
  try {
    const ag::SkinChart chart = ag::SkinChart::FromYaml(ag::fuzz::AsString(data, size), "fuzz.yml");
    const cv::Mat& c = chart.Chart();
    AG_FUZZ_ASSERT(c.type() == CV_32F && c.rows == ag::SkinChart::kBins &&
                       c.cols == ag::SkinChart::kBins,
                   "chart shape");
    AG_FUZZ_ASSERT(cv::checkRange(c, true, nullptr, 0.0, 1.0 + 1e-6), "chart outside [0, 1]");
    const double p = chart.Probability(cv::Vec3b(90, 120, 200));
    AG_FUZZ_ASSERT(p >= 0.0 && p <= 1.0 + 1e-6, std::to_string(p));
  } catch (const ag::CheckError& e) {
    ag::fuzz::Rejected(e);
  }
  return 0;
}
