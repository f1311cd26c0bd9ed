// Image headers and decoding (core/util/image_file.h): ImageHeaderSize's PNG/JPEG/BMP/PNM header
// readers, then OpenCV's decoders behind DecodeImageBytes' size guard, as ReadImageFile (colour,
// 4096 px) and the face model's template loader (unchanged, 256 px) call it.
#include "core/util/check.h"
#include "core/util/image_file.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (ag::fuzz::Quiet(), true);
  (void)quiet;
  if (size > (1 << 20)) return 0;
  const std::string bytes = ag::fuzz::AsString(data, size);
  const std::optional<cv::Size> header = ag::ImageHeaderSize(bytes);
  if (header) AG_FUZZ_ASSERT(header->width > 0 && header->height > 0, "non-positive size");
  // Decoding a 4096x4096 image takes ~50 MB and a while; the size guard is what is under test,
  // so large declared sizes are decoded at a 1024 px limit (the guard is the same code).
  const int max_side = header && (header->width > 1024 || header->height > 1024) ? 1024 : ag::kMaxImageSidePx;
  try {
    const cv::Mat image = ag::DecodeImageBytes(bytes, "fuzz.img", "image", cv::IMREAD_COLOR, max_side);
    AG_FUZZ_ASSERT(header && image.cols == header->width && image.rows == header->height &&
                       image.type() == CV_8UC3,
                   "decoded image differs from its header");
  } catch (const ag::CheckError& e) {
    ag::fuzz::Rejected(e);
  }
  if (header && header->width <= 256 && header->height <= 256) {
    try {
      const cv::Mat image = ag::DecodeImageBytes(bytes, "fuzz.png", "template", cv::IMREAD_UNCHANGED, 256);
      AG_FUZZ_ASSERT(image.cols == header->width && image.rows == header->height, "size");
    } catch (const ag::CheckError& e) {
      ag::fuzz::Rejected(e);
    }
  }
  return 0;
}
