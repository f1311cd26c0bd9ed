#include "core/util/image_file.h"

#include <cctype>
#include <cstdint>
#include <fstream>
#include <vector>

#include "core/util/check.h"

namespace ag {
namespace {

std::uint32_t Big32(const std::string& b, std::size_t at) {
  return (std::uint32_t(std::uint8_t(b[at])) << 24) | (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(b[at + 2])) << 8) | std::uint32_t(std::uint8_t(b[at + 3]));
}
std::uint32_t Big16(const std::string& b, std::size_t at) {
  return (std::uint32_t(std::uint8_t(b[at])) << 8) | std::uint32_t(std::uint8_t(b[at + 1]));
}
std::int32_t Little32(const std::string& b, std::size_t at) {
  return static_cast<std::int32_t>(
      std::uint32_t(std::uint8_t(b[at])) | (std::uint32_t(std::uint8_t(b[at + 1])) << 8) |
      (std::uint32_t(std::uint8_t(b[at + 2])) << 16) | (std::uint32_t(std::uint8_t(b[at + 3])) << 24));
}

std::optional<cv::Size> Checked(long long w, long long h) {
  if (w <= 0 || h <= 0 || w > (1 << 30) || h > (1 << 30)) return std::nullopt;
  return cv::Size(static_cast<int>(w), static_cast<int>(h));
}

std::optional<cv::Size> JpegSize(const std::string& b) {
  std::size_t i = 2;
  while (i + 4 <= b.size()) {
    if (std::uint8_t(b[i]) != 0xFF) return std::nullopt;
    const std::uint8_t marker = std::uint8_t(b[i + 1]);
    if (marker == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {  // no length
      i += 2;
      continue;
    }
    if (marker == 0xD9 || marker == 0xDA) return std::nullopt;  // end, or scan before a frame
    const std::uint32_t length = Big16(b, i + 2);
    if (length < 2) return std::nullopt;
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 &&
                     marker != 0xCC;
    if (sof) {
      if (i + 9 > b.size()) return std::nullopt;
      return Checked(Big16(b, i + 7), Big16(b, i + 5));
    }
    i += 2 + length;
  }
  return std::nullopt;
}

// PNM: "P1".."P6", then width and height as decimal numbers, with whitespace and '#' comments
// (to the end of the line) before each. Read exactly as OpenCV's reader reads them (ReadNumber in
// grfmt_pxm.cpp), which also swallows the one character after a number's digits: in "948#999999\n
// 49" the height is 999999, not 49 (fuzz finding 6: a 25-byte file that OpenCV decoded into a
// 2.8 GB image while this check read 948x49). Anything else before a number is refused.
std::optional<cv::Size> PnmSize(const std::string& b) {
  std::size_t i = 2;
  long long v[2] = {0, 0};
  for (long long& x : v) {
    for (;;) {
      if (i >= b.size()) return std::nullopt;
      const unsigned char c = static_cast<unsigned char>(b[i]);
      if (c >= '0' && c <= '9') break;
      if (c == '#') {
        while (i < b.size() && b[i] != '\n' && b[i] != '\r') ++i;
        ++i;  // the end of the comment's line
      } else if (std::isspace(c)) {
        while (i < b.size() && std::isspace(static_cast<unsigned char>(b[i]))) ++i;
      } else {
        return std::nullopt;
      }
    }
    int digits = 0;
    while (i < b.size() && b[i] >= '0' && b[i] <= '9' && digits < 10) {
      x = x * 10 + (b[i++] - '0');
      ++digits;
    }
    if (digits == 0 || digits >= 10) return std::nullopt;
    ++i;  // the character that ended the number, whatever it is
  }
  return Checked(v[0], v[1]);
}

}  // namespace

std::optional<cv::Size> ImageHeaderSize(const std::string& b) {
  static const char kPng[] = "\x89PNG\r\n\x1a\n";
  if (b.size() >= 24 && b.compare(0, 8, kPng, 8) == 0 && b.compare(12, 4, "IHDR") == 0)
    return Checked(Big32(b, 16), Big32(b, 20));
  if (b.size() >= 4 && std::uint8_t(b[0]) == 0xFF && std::uint8_t(b[1]) == 0xD8) return JpegSize(b);
  if (b.size() >= 26 && b[0] == 'B' && b[1] == 'M') {
    const long long h = Little32(b, 22);
    return Checked(Little32(b, 18), h < 0 ? -h : h);
  }
  if (b.size() >= 3 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6') return PnmSize(b);
  return std::nullopt;
}

cv::Mat DecodeImageBytes(const std::string& bytes, const std::string& origin,
                         const std::string& what, int flags, int max_side) {
  const std::optional<cv::Size> size = ImageHeaderSize(bytes);
  THROW_CHECK_MSG(size.has_value(), origin << ": " << what
                                           << " is not a PNG, JPEG, BMP or PNM image (or its "
                                              "header is damaged)");
  THROW_CHECK_MSG(size->width <= max_side && size->height <= max_side,
                  origin << ": " << what << " is " << size->width << "x" << size->height
                         << " pixels, larger than " << max_side << " a side");
  cv::Mat image;
  try {
    image = cv::imdecode(std::vector<uchar>(bytes.begin(), bytes.end()), flags);
  } catch (const cv::Exception& e) {
    THROW_CHECK_MSG(false, origin << ": cannot decode " << what << ": " << e.err);
  }
  THROW_CHECK_MSG(!image.empty(), origin << ": cannot decode " << what);
  THROW_CHECK_MSG(image.cols == size->width && image.rows == size->height,
                  origin << ": " << what << " decoded to another size than its header says");
  return image;
}

cv::Mat ReadImageFile(const std::string& path, const std::string& what, int flags, int max_side) {
  std::ifstream in(path, std::ios::binary);
  THROW_CHECK_MSG(in.good(), path << ": " << what << " not found or unreadable");
  // A frame is at most max_side^2 * 4 bytes uncompressed; anything larger is not an image of
  // that size (BMP and PNM are stored uncompressed, the others smaller).
  const std::size_t max_bytes = std::size_t(max_side) * max_side * 4 + (1 << 16);
  std::string bytes;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof(buffer)) || in.gcount() > 0) {
    bytes.append(buffer, static_cast<std::size_t>(in.gcount()));
    THROW_CHECK_MSG(bytes.size() <= max_bytes, path << ": " << what << " larger than "
                                                    << max_bytes << " bytes");
  }
  THROW_CHECK_MSG(!in.bad(), path << ": cannot read " << what);
  return DecodeImageBytes(bytes, path, what, flags, max_side);
}

}  // namespace ag
