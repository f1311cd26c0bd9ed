// Face model YAML (core/vision/face_model.h): CheckStructure, FileStorage, every field and the
// model's Problem() check. Templates come from a fixed loader so the fuzzer reaches the YAML
// logic: "<stem>_face.png" is a valid 64x64 face template, "*_mask.png" a full 15x15 mask, any
// other .png a 15x15 patch; names holding "rgb" or "big" get a 3-channel or an oversized image
// (refused by the template checks).
#include <string>

#include <opencv2/core.hpp>

#include "core/util/check.h"
#include "core/vision/face_model.h"
#include "fuzz/fuzz_common.h"

namespace {

bool EndsWith(const std::string& s, const char* suffix) {
  const std::string x(suffix);
  return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
}

cv::Mat Pattern(int side) {
  cv::Mat m(side, side, CV_8UC1);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) m.at<uchar>(y, x) = static_cast<uchar>(40 + (x * 7 + y * 13) % 200);
  return m;
}

cv::Mat LoadTemplate(const std::string& name, const std::string& where) {
  static const cv::Mat face = Pattern(64), patch = Pattern(15),
                       mask = cv::Mat(15, 15, CV_8UC1, cv::Scalar(255)),
                       rgb = cv::Mat(15, 15, CV_8UC3, cv::Scalar(1, 2, 3)), big = Pattern(301);
  if (name.find("rgb") != std::string::npos) return rgb.clone();
  if (name.find("big") != std::string::npos) return big.clone();
  if (EndsWith(name, "_face.png")) return face.clone();
  if (EndsWith(name, "_mask.png")) return mask.clone();
  return patch.clone();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (ag::fuzz::Quiet(), true);
  (void)quiet;
  if (size > (64 << 10)) return 0;  // a face model's YAML is ~5 KB
  try {
    const ag::FaceModel m =
        ag::FaceModelFromYaml(ag::fuzz::AsString(data, size), "fuzz/model.yml", LoadTemplate);
    AG_FUZZ_ASSERT(m.Check(), m.Problem());
  } catch (const ag::CheckError& e) {
    ag::fuzz::Rejected(e);
  }
  return 0;
}
