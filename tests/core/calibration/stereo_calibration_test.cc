// Stereo calibration of OpenCV's real chessboard pairs (tests/data/stereo_calibration), compared
// with OpenCV's own stereo_calib result for them (intrinsics.yml) and validated on held-out pairs.
#include "core/calibration/stereo_calibration.h"

#include <gtest/gtest.h>
#include <opencv2/core/persistence.hpp>

#include "tests/core/calibration/real_views.h"

namespace ag::calib {
namespace {

MonoCalibration Mono(const std::vector<CalibrationView>& views, cv::Size size) {
  MonoCalibrationOptions o;
  o.distortion = DistortionModel::kOpenCv5;
  o.fix_aspect_ratio = true;
  return CalibrateMono(views, size, o);
}

TEST(StereoCalibrationTest, OpenCvsPairsGiveOpenCvsCamerasAndAShortBaseline) {
  const RealViews left = LoadRealViews("left"), right = LoadRealViews("right");
  ASSERT_EQ(left.views.size(), 13u) << left.problems;
  ASSERT_EQ(right.views.size(), 13u) << right.problems;
  const MonoCalibration l = Mono(left.views, left.size), r = Mono(right.views, right.size);
  const std::vector<StereoPair> pairs = PairViews(left.views, right.views);
  ASSERT_EQ(pairs.size(), 13u);
  const StereoCalibration s = CalibrateStereo(pairs, l, r);
  // OpenCV's stereo_calib (intrinsics.yml) fits both cameras with one shared focal length and a
  // rational distortion model: 534.80 px. Ours are separate five-term fits: within 0.5 %.
  cv::FileStorage fs(std::string(AG_TEST_DATA_DIR) + "/stereo_calibration/intrinsics.yml",
                     cv::FileStorage::READ);
  cv::Mat m1, m2;
  fs["M1"] >> m1;
  fs["M2"] >> m2;
  EXPECT_NEAR(l.camera_matrix.at<double>(0, 0), m1.at<double>(0, 0), 0.005 * m1.at<double>(0, 0));
  EXPECT_NEAR(r.camera_matrix.at<double>(0, 0), m2.at<double>(0, 0), 0.005 * m2.at<double>(0, 0));
  // Principal points within 8 px of stereo_calib's (its distortion model differs, and the
  // principal point trades against distortion on these views).
  EXPECT_NEAR(l.camera_matrix.at<double>(0, 2), m1.at<double>(0, 2), 8.0);
  EXPECT_NEAR(r.camera_matrix.at<double>(1, 2), m2.at<double>(1, 2), 8.0);
  EXPECT_LT(s.rms_px, 0.6);
  // The pair's cameras sit side by side, 83.2 mm apart as measured here (3.3 squares); the bound
  // of 3 mm is about 4 %, what a wrong square size or a mismatched pair exceeds by far.
  EXPECT_NEAR(s.baseline_m, 0.0832, 0.003);
  EXPECT_LT(s.translation.at<double>(0), 0.0);  // the right camera is to the right (+x)
}

// Fitted on nine pairs, the other four: the right corners lie within 0.5 px of the epipolar lines
// of the left ones, and neighbouring triangulated corners are 25 mm apart within 0.5 mm (the
// board's geometry, whatever its pose).
TEST(StereoCalibrationTest, HeldOutPairsAgreeWithTheEpipolarGeometryAndTheBoard) {
  const BoardSpec spec = ParseBoardSpec("chessboard:9x6:0.025");
  const RealViews left = LoadRealViews("left"), right = LoadRealViews("right");
  const MonoCalibration l = Mono(left.views, left.size), r = Mono(right.views, right.size);
  std::vector<StereoPair> pairs = PairViews(left.views, right.views);
  const std::vector<StereoPair> held(pairs.begin() + 9, pairs.end());
  pairs.resize(9);
  const StereoCalibration s = CalibrateStereo(pairs, l, r);
  const StereoValidation v = ValidateStereo(held, l, r, s, spec);
  EXPECT_EQ(v.points, 4 * 54);
  EXPECT_LT(v.epipolar_rms_px, 0.5);
  EXPECT_LT(v.triangulation_rms_m, 0.0005);
}

TEST(StereoCalibrationTest, RefusesMismatchedOrTooFewPairs) {
  const RealViews left = LoadRealViews("left"), right = LoadRealViews("right");
  EXPECT_THROW(PairViews(left.views, {right.views[0]}), std::invalid_argument);
  const MonoCalibration l = Mono(left.views, left.size), r = Mono(right.views, right.size);
  std::vector<StereoPair> pairs = PairViews(left.views, right.views);
  pairs.resize(2);
  EXPECT_THROW(CalibrateStereo(pairs, l, r), std::runtime_error);
}

TEST(StereoCalibrationTest, WritesRosCameraInfo) {
  const RealViews left = LoadRealViews("left");
  const MonoCalibration l = Mono(left.views, left.size);
  const std::string yaml = RosCameraInfoYaml("left", l);
  for (const char* key :
       {"image_width: 640\n", "image_height: 480\n", "camera_name: left\n",
        "camera_matrix:\n  rows: 3\n  cols: 3\n  data: [", "distortion_model: plumb_bob\n",
        "distortion_coefficients:\n  rows: 1\n"
        "  cols: 5\n",
        "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: [1, 0, 0, 0, 1",
        "projection_matrix:\n  rows: 3\n  cols: 4\n"})
    EXPECT_NE(yaml.find(key), std::string::npos) << key << " missing in\n" << yaml;
  // It reads back as YAML with the same numbers.
  cv::FileStorage fs("%YAML:1.0\n" + yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  std::vector<double> k;
  fs["camera_matrix"]["data"] >> k;
  ASSERT_EQ(k.size(), 9u);
  EXPECT_NEAR(k[0], l.camera_matrix.at<double>(0, 0), 1e-6);
}

}  // namespace
}  // namespace ag::calib
