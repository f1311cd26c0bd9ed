#include "core/geometry/camera_io.h"

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/util/check.h"
#include "core/util/logging.h"

namespace ag {
namespace {

std::string TempPath(const std::string& name) {
  return (::testing::TempDir() + "/ag_camera_io_" + name);
}

void ExpectCheckErrorMentioning(const std::function<void()>& fn, const std::string& needle) {
  try {
    fn();
    ADD_FAILURE() << "expected CheckError mentioning '" << needle << "'";
  } catch (const CheckError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(CameraIoTest, WriteReadRoundTripIsExact) {
  ZoomCameraModel m = DefaultZoomCamera();
  m.zoom_centre_x = 161.25;
  m.fx_intercept_px = 3.5;
  m.k1_by_zoom = {{1.0, -0.21}, {4.0, -0.07}, {9.5, 0.01}};
  const std::string path = TempPath("roundtrip.yml");
  WriteZoomCameraYaml(path, m);
  const ZoomCameraModel back = ReadZoomCameraYaml(path);
  EXPECT_EQ(back.width, m.width);
  EXPECT_EQ(back.height, m.height);
  EXPECT_DOUBLE_EQ(back.zoom_centre_x, 161.25);
  EXPECT_DOUBLE_EQ(back.fx_intercept_px, 3.5);
  EXPECT_DOUBLE_EQ(back.fy_slope_px, m.fy_slope_px);
  EXPECT_EQ(back.k1_by_zoom, m.k1_by_zoom);
  std::remove(path.c_str());
}

TEST(CameraIoTest, ReadsOpenCvsOwnCalibrationOfTheSharedStereoImages) {
  Logger::Instance().SetStderrEnabled(false);
  const ZoomCameraModel m = ReadZoomCameraYaml(std::string(AG_TEST_DATA_DIR) +
                                               "/stereo_calibration/left_intrinsics.yml");
  Logger::Instance().SetStderrEnabled(true);
  const CameraIntrinsics k = m.AtZoom(1.0);
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 480);
  EXPECT_NEAR(k.fx, 535.9157, 1e-3);  // the values data/README.md quotes
  EXPECT_NEAR(k.cx, 342.2832, 1e-3);
  EXPECT_NEAR(k.cy, 235.5708, 1e-3);
  EXPECT_NEAR(k.k1, -0.26637, 1e-5);
}

TEST(CameraIoTest, MissingFileIsAClearError) {
  ExpectCheckErrorMentioning([] { ReadZoomCameraYaml("/nonexistent/camera.yml"); }, "not found");
}

TEST(CameraIoTest, CorruptYamlIsAClearError) {
  const std::string path = TempPath("corrupt.yml");
  std::ofstream(path) << "%YAML:1.0\n---\nmodel: [unclosed\n  image_width: {{{\n";
  ExpectCheckErrorMentioning([&] { ReadZoomCameraYaml(path); }, path);
  std::remove(path.c_str());
}

TEST(CameraIoTest, MissingAndOutOfRangeFieldsAreNamed) {
  ZoomCameraModel m = DefaultZoomCamera();
  std::string yaml = ZoomCameraToYamlString(m);
  std::string missing = yaml;
  const auto vpos = missing.find("fy_slope_px:");
  ASSERT_NE(vpos, std::string::npos) << yaml;
  missing.erase(vpos, missing.find('\n', vpos) - vpos + 1);  // drop the whole line
  ExpectCheckErrorMentioning([&] { ZoomCameraFromYamlString(missing); },
                             "missing field 'fy_slope_px'");

  std::string negative = yaml;
  const auto pos = negative.find("image_width: 320");
  ASSERT_NE(pos, std::string::npos);
  negative.replace(pos, 16, "image_width: -5");
  ExpectCheckErrorMentioning([&] { ZoomCameraFromYamlString(negative); }, "'image_width'");

  std::string bad_centre = yaml;
  const auto cpos = bad_centre.find("zoom_centre_x: 160.");
  ASSERT_NE(cpos, std::string::npos) << yaml;
  bad_centre.replace(cpos, 19, "zoom_centre_x: 9000.");
  ExpectCheckErrorMentioning([&] { ZoomCameraFromYamlString(bad_centre); }, "out of range");

  ExpectCheckErrorMentioning([&] { ZoomCameraFromYamlString("%YAML:1.0\n---\nfoo: 1\n"); },
                             "not a camera file");
  ExpectCheckErrorMentioning([&] { ZoomCameraFromYamlString(""); }, "empty");
}

TEST(CameraIoTest, FailedWriteLeavesTheSavedFileIntact) {
  const std::string path = TempPath("keep.yml");
  WriteZoomCameraYaml(path, DefaultZoomCamera());
  ZoomCameraModel invalid = DefaultZoomCamera();
  invalid.width = 0;
  EXPECT_THROW(WriteZoomCameraYaml(path, invalid), CheckError);
  EXPECT_EQ(ReadZoomCameraYaml(path).width, 320);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace ag

namespace ag {
namespace {

TEST(CameraIoTest, ShippedDefaultCameraFileIsTheDefaultCamera) {
  const ZoomCameraModel shipped =
      ReadZoomCameraYaml(std::string(AG_RESOURCE_DIR) + "/cameras/default_320x240.yml");
  const ZoomCameraModel code = DefaultZoomCamera();
  EXPECT_EQ(shipped.width, code.width);
  EXPECT_EQ(shipped.height, code.height);
  EXPECT_DOUBLE_EQ(shipped.fx_slope_px, code.fx_slope_px);
  EXPECT_DOUBLE_EQ(shipped.fy_slope_px, code.fy_slope_px);
  EXPECT_DOUBLE_EQ(shipped.zoom_max, code.zoom_max);
  EXPECT_EQ(shipped.k1_by_zoom, code.k1_by_zoom);
}

}  // namespace
}  // namespace ag
