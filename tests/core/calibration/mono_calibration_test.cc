// Zhang's calibration on OpenCV's own real chessboard images (tests/data/stereo_calibration,
// tests/data/CREDITS.md), against OpenCV's own result for them (left_intrinsics.yml).
#include "core/calibration/mono_calibration.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tests/core/calibration/real_views.h"

namespace ag::calib {
namespace {

MonoCalibrationOptions OpenCvSampleOptions() {
  MonoCalibrationOptions o;
  o.distortion = DistortionModel::kOpenCv5;
  o.fix_aspect_ratio = true;
  return o;
}

// The reference: OpenCV's calibration sample on the same 13 images, FIX_ASPECT_RATIO, RMS
// 0.3926 px, fx = fy = 535.92 px, worst view left02 (1.18 px). With the sample's fixed 11 px
// sub-pixel window the pipeline reproduces it: RMS within 0.02 px (OpenCV 4.6's corner finder
// with the sample's settings gives 0.409 px; the reference file was written by an older OpenCV)
// and fx within 0.5 %, with the same worst view.
TEST(MonoCalibrationTest, WithTheSamplesWindowOpenCvsLeftImagesGiveOpenCvsResult) {
  DetectOptions sample;
  sample.subpix_half_window_px = 11;
  const RealViews real = LoadRealViews("left", sample);
  ASSERT_EQ(real.views.size(), 13u) << real.problems;
  const MonoCalibration fit = CalibrateMono(real.views, real.size, OpenCvSampleOptions());
  EXPECT_NEAR(fit.rms_px, 0.3926, 0.02);
  EXPECT_NEAR(fit.camera_matrix.at<double>(0, 0), 535.92, 0.005 * 535.92);
  EXPECT_DOUBLE_EQ(fit.camera_matrix.at<double>(0, 0), fit.camera_matrix.at<double>(1, 1));
  EXPECT_NEAR(fit.camera_matrix.at<double>(0, 2), 342.28, 3.0);
  EXPECT_NEAR(fit.camera_matrix.at<double>(1, 2), 235.57, 3.0);
  ASSERT_EQ(fit.view_rms_px.size(), 13u);
  const auto worst = std::max_element(fit.view_rms_px.begin(), fit.view_rms_px.end());
  EXPECT_EQ(fit.view_names[worst - fit.view_rms_px.begin()], "left02.jpg");
  EXPECT_GT(*worst, 1.0);
}

// The sample's 11 px window reaches the neighbouring corners on left02's 23 px squares. The
// adaptive window (a third of the spacing) does not: RMS less than half the reference's, no view
// above 0.3 px, and fx within 0.5 % of stereo_calib's independent fit of the same camera
// (534.80 px, intrinsics.yml; 0.54 % below the sample's degraded 535.92).
TEST(MonoCalibrationTest, TheAdaptiveWindowFitsTheRealImagesBetterThanOpenCvsSample) {
  const RealViews real = LoadRealViews("left");
  ASSERT_EQ(real.views.size(), 13u) << real.problems;
  const MonoCalibration fit = CalibrateMono(real.views, real.size, OpenCvSampleOptions());
  EXPECT_LT(fit.rms_px, 0.5 * 0.3926);
  EXPECT_LT(*std::max_element(fit.view_rms_px.begin(), fit.view_rms_px.end()), 0.3);
  EXPECT_NEAR(fit.camera_matrix.at<double>(0, 0), 534.80, 0.005 * 534.80);
}

// The engine's model has one radial term. On this strongly distorting lens (OpenCV's k1 = -0.27
// with k2, k3) it fits worse but still well below a pixel; its k1 has OpenCV's sign.
TEST(MonoCalibrationTest, TheEnginesOneTermModelFitsTheRealLens) {
  const RealViews real = LoadRealViews("left");
  const MonoCalibration fit = CalibrateMono(real.views, real.size);
  EXPECT_LT(fit.rms_px, 0.6);
  EXPECT_LT(fit.Intrinsics().k1, -0.1);
  EXPECT_EQ(fit.distortion.at<double>(0, 1), 0.0);  // k2 held at 0
  EXPECT_EQ(fit.distortion.at<double>(0, 2), 0.0);  // no tangential terms
}

// Fitted on ten views, the other three (poses it never saw) reproject about as well as the
// fitted ones: the intrinsics explain the camera, not just the views.
TEST(MonoCalibrationTest, HeldOutViewsReprojectAsWellAsFittedOnes) {
  const RealViews real = LoadRealViews("left");
  std::vector<CalibrationView> fit_views(real.views.begin(), real.views.begin() + 10);
  std::vector<CalibrationView> held_out(real.views.begin() + 10, real.views.end());
  MonoCalibrationOptions o;
  o.distortion = DistortionModel::kOpenCv5;
  o.fix_aspect_ratio = true;
  const MonoCalibration fit = CalibrateMono(fit_views, real.size, o);
  const double held = HeldOutRmsPx(fit, held_out);
  EXPECT_LT(held, 0.5);
  EXPECT_GT(held, 0.05);
}

TEST(MonoCalibrationTest, CoverageOfTheRealViewsAndWhatToDoNext) {
  const RealViews real = LoadRealViews("left");
  std::vector<ViewPose> poses;
  for (const auto& v : real.views)
    poses.push_back(*MeasureViewPose(v, ParseBoardSpec("chessboard:9x6:0.025"), real.size));
  const Coverage all = MeasureCoverage(poses);
  EXPECT_EQ(all.views, 13);
  EXPECT_GT(all.skew, 0.6);  // OpenCV's views are turned up to about 40 deg
  // One view covers nothing but itself: the advice names the worst bar.
  const Coverage one = MeasureCoverage({poses.front()});
  EXPECT_FALSE(one.Enough());
  EXPECT_FALSE(one.Advice().empty());
  EXPECT_NE(one.Advice().find("coverage 0 %"), std::string::npos) << one.Advice();
}

TEST(MonoCalibrationTest, RefusesTooFewViews) {
  const RealViews real = LoadRealViews("left");
  try {
    CalibrateMono({real.views[0], real.views[1]}, real.size);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("2 usable views, at least 3"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ag::calib
