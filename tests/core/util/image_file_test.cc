#include "core/util/image_file.h"

#include <fstream>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/util/check.h"

namespace ag {
namespace {

std::string Encode(const cv::Mat& m, const std::string& ext) {
  std::vector<uchar> bytes;
  EXPECT_TRUE(cv::imencode(ext, m, bytes));
  return std::string(bytes.begin(), bytes.end());
}

TEST(ImageFileTest, HeadersGiveTheSizeWithoutDecoding) {
  const cv::Mat m(37, 53, CV_8UC3, cv::Scalar(10, 20, 30));
  for (const char* ext : {".png", ".jpg", ".bmp", ".ppm", ".pgm"}) {
    const cv::Mat src = std::string(ext) == ".pgm" ? cv::Mat(37, 53, CV_8UC1) : m;
    const auto size = ImageHeaderSize(Encode(src, ext));
    ASSERT_TRUE(size.has_value()) << ext;
    EXPECT_EQ(*size, cv::Size(53, 37)) << ext;
  }
  EXPECT_FALSE(ImageHeaderSize("not an image").has_value());
  EXPECT_FALSE(ImageHeaderSize("").has_value());
}

TEST(ImageFileTest, AHugeDeclaredSizeIsRefusedBeforeDecoding) {
  // A PNG whose header says 10000 x 10000 (the rest is a tiny real image's): refused from the
  // header alone, without the gigabytes a decode would take.
  std::string png = Encode(cv::Mat(8, 8, CV_8UC3, cv::Scalar(1, 2, 3)), ".png");
  const auto put32 = [&](std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) png[at + i] = static_cast<char>((v >> (24 - 8 * i)) & 0xff);
  };
  put32(16, 10000);
  put32(20, 10000);
  try {
    DecodeImageBytes(png, "big.png", "image");
    ADD_FAILURE();
  } catch (const CheckError& e) {
    EXPECT_NE(std::string(e.what()).find("big.png: image is 10000x10000 pixels, larger than 4096"),
              std::string::npos)
        << e.what();
  }
}

// Fuzz finding 6: the PNM header is read as OpenCV reads it. OpenCV swallows the character after a
// number, so a '#' right after the width is no comment: the height comes from what follows.
TEST(ImageFileTest, APnmHeaderReadsAsOpenCvReadsIt) {
  // The fuzzer's 25-byte reproducer (fuzz/corpus/fuzz_image_header/finding6_*).
  static const char kFinding6[] =
      "P4\t948#999999\n 49\x06\0IF\0\0"
      "99";
  const std::string finding6(kFinding6, sizeof kFinding6 - 1);
  const auto size = ImageHeaderSize(finding6);
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(*size, cv::Size(948, 999999));
  EXPECT_THROW(DecodeImageBytes(finding6, "f.pbm", "image"), CheckError);  // before decoding
  // Comments on their own (after whitespace) and \r line ends are still comments.
  EXPECT_EQ(ImageHeaderSize("P5 # a comment\r\n12 # another\n34\n255\n"), cv::Size(12, 34));
  // Something OpenCV refuses before a number is refused here too.
  EXPECT_FALSE(ImageHeaderSize("P5 12 x34\n255\n").has_value());
  // Every header agrees with what OpenCV decodes.
  for (const std::string& text : {std::string("P5\n3 2\n255\n") + std::string(6, '\x7f'),
                                  std::string("P5 #c\n3#\n2\n255\n") + std::string(6, '\x7f'),
                                  std::string("P5\t3\t#x\n2 255\n") + std::string(6, '\x7f')}) {
    const auto header = ImageHeaderSize(text);
    const cv::Mat decoded =
        cv::imdecode(std::vector<uchar>(text.begin(), text.end()), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(header.has_value(), !decoded.empty()) << text;
    if (header) EXPECT_EQ(*header, decoded.size()) << text;
  }
}

TEST(ImageFileTest, ReadsRealFilesAndNamesBadOnes) {
  const std::string path = ::testing::TempDir() + "/ag_image_file.png";
  ASSERT_TRUE(cv::imwrite(path, cv::Mat(5, 7, CV_8UC1, cv::Scalar(9))));
  EXPECT_EQ(ReadImageFile(path, "frame").size(), cv::Size(7, 5));
  EXPECT_EQ(ReadImageFile(path, "frame").channels(), 3);
  EXPECT_EQ(ReadImageFile(path, "frame", cv::IMREAD_UNCHANGED).channels(), 1);
  EXPECT_THROW(ReadImageFile(path, "frame", cv::IMREAD_COLOR, 6), CheckError);  // 7 px wide
  std::ofstream(path, std::ios::trunc) << "\x89PNG\r\n\x1a\n garbage";
  EXPECT_THROW(ReadImageFile(path, "frame"), CheckError);
  EXPECT_THROW(ReadImageFile("/nonexistent/x.png", "frame"), CheckError);
}

}  // namespace
}  // namespace ag
