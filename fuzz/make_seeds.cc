// Writes the generated seeds of the fuzz corpus (fuzz/README.md): a saved face model's YAML and
// tiny images in every format ImageHeaderSize reads. Run once; copy into fuzz/corpus/:
//   build-fuzz/fuzz/fuzz_make_seeds /tmp/fuzz-seeds
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/vision/face_model.h"

namespace {

// The test suite's synthetic model (tests/core/vision/face_model_test.cc).
ag::FaceModel SyntheticModel() {
  using ag::kNumFaceFeatures;
  ag::FaceModel m;
  const std::array<Eigen::Vector3d, kNumFaceFeatures> p = {
      Eigen::Vector3d(-0.045, 0.0, -0.008), Eigen::Vector3d(-0.015, 0.0, -0.003),
      Eigen::Vector3d(0.015, 0.0, -0.003),  Eigen::Vector3d(0.045, 0.0, -0.008),
      Eigen::Vector3d(-0.025, -0.07, 0.0),  Eigen::Vector3d(0.025, -0.07, 0.0)};
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    m.features[f].position_m = p[f];
    m.features[f].patch = cv::Mat(15, 15, CV_8UC1);
    cv::randu(m.features[f].patch, 0, 255);
    m.features[f].u_axis_m = Eigen::Vector3d(-0.0011, 0.0, 0.0001 * f);
    m.features[f].v_axis_m = Eigen::Vector3d(0.0, -0.0011, 0.0);
    m.face_template_features_px[f] = Eigen::Vector2d(4.25 + 3 * f, 10.5 + f);
  }
  for (int f : {ag::kRightEyeOuter, ag::kLeftEyeInner}) {
    m.features[f].mask = cv::Mat(15, 15, CV_8UC1, cv::Scalar(255));
    cv::circle(m.features[f].mask, cv::Point(f == ag::kRightEyeOuter ? 12 : 2, 7), 4,
               cv::Scalar(0), -1);
  }
  m.features[ag::kLeftEyeInner].view_m = Eigen::Vector3d(0.1, 0.0, 1.0).normalized();
  m.face_template = cv::Mat(32, 28, CV_8UC1);
  cv::randu(m.face_template, 0, 255);
  for (int i = 0; i < 6; ++i)
    m.eye_opening_m[0].push_back(
        Eigen::Vector3d(-0.03 + 0.015 * std::cos(i), 0.005 * std::sin(i), -0.005));
  m.right_eyeball_m = Eigen::Vector3d(-0.03, 0.0, -0.015);
  m.left_eyeball_m = Eigen::Vector3d(0.03, 0.0, -0.015);
  m.iris_angle_rad[0] = 0.5321;
  return m;
}

void Write(const std::string& path, const std::vector<uchar>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  std::printf("%s: %zu bytes\n", path.c_str(), bytes.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const std::string out = argv[1];
  std::filesystem::create_directories(out + "/face");
  ag::SaveFaceModel(SyntheticModel(), out + "/face/model.yml");
  std::printf("%s/face/model.yml\n", out.c_str());

  cv::Mat colour(6, 8, CV_8UC3), grey(5, 7, CV_8UC1), deep(4, 4, CV_16UC1), bgra(3, 5, CV_8UC4);
  for (int y = 0; y < colour.rows; ++y)
    for (int x = 0; x < colour.cols; ++x) colour.at<cv::Vec3b>(y, x) = cv::Vec3b(x * 30, y * 40, 100);
  cv::randu(grey, 0, 255);
  cv::randu(deep, 0, 65535);
  cv::randu(bgra, 0, 255);
  std::vector<uchar> b;
  const auto enc = [&](const char* ext, const cv::Mat& m, const std::string& name,
                       std::vector<int> params = {}) {
    cv::imencode(ext, m, b, params);
    Write(out + "/" + name, b);
  };
  enc(".png", colour, "colour.png");
  enc(".png", grey, "grey.png");
  enc(".png", deep, "deep16.png");
  enc(".png", bgra, "bgra.png");
  enc(".jpg", colour, "colour.jpg", {cv::IMWRITE_JPEG_QUALITY, 50});
  enc(".jpg", grey, "grey.jpg", {cv::IMWRITE_JPEG_QUALITY, 50});
  enc(".jpg", colour, "progressive.jpg", {cv::IMWRITE_JPEG_PROGRESSIVE, 1});
  enc(".bmp", colour, "colour.bmp");
  enc(".bmp", grey, "grey.bmp");
  enc(".ppm", colour, "colour.ppm");
  enc(".pgm", grey, "grey.pgm");
  enc(".pgm", grey, "ascii.pgm", {cv::IMWRITE_PXM_BINARY, 0});
  enc(".pbm", grey, "bits.pbm");
  return 0;
}
