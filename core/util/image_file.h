// Decoding image files that a user or a recording hands the program, with the size read from
// the file's header first: a 316 KB PNG can declare 10000x10000 pixels and take gigabytes to
// decode. Thread-safe (no state).
#pragma once

#include <optional>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace ag {

// 4096 px a side: larger than any camera frame the head uses (4K video is 3840x2160).
constexpr int kMaxImageSidePx = 4096;

// The pixel size a PNG, JPEG, BMP or PNM header declares, read without decoding; nullopt for
// other formats or a header that cannot be read.
std::optional<cv::Size> ImageHeaderSize(const std::string& bytes);

// Reads and decodes `path`. Throws CheckError naming `what` and the path when the file is
// missing or unreadable, its header declares more than `max_side` pixels a side, its format is
// not PNG, JPEG, BMP or PNM, or it cannot be decoded.
cv::Mat ReadImageFile(const std::string& path, const std::string& what,
                      int flags = cv::IMREAD_COLOR, int max_side = kMaxImageSidePx);

// Decodes an image held in memory, with the same checks (`origin` names it in errors).
cv::Mat DecodeImageBytes(const std::string& bytes, const std::string& origin,
                         const std::string& what, int flags = cv::IMREAD_COLOR,
                         int max_side = kMaxImageSidePx);

}  // namespace ag
