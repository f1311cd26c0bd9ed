#include "core/geometry/kinematics_io.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "core/geometry/camera_io.h"
#include "core/util/check.h"

namespace ag {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "/ag_kinematics_io_" + name;
}

std::string WriteText(const std::string& name, const std::string& text) {
  const std::string path = TempPath(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string ErrorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const CheckError& e) {
    return e.what();
  }
  return "";
}

// Every error names the file and the field.
void ExpectRefused(const std::string& yaml, const std::string& field) {
  const std::string error = ErrorOf([&] { HeadGeometryFromYamlString(yaml, "head.yml"); });
  ASSERT_FALSE(error.empty()) << "accepted:\n" << yaml;
  EXPECT_NE(error.find("head.yml"), std::string::npos) << error;
  EXPECT_NE(error.find(field), std::string::npos) << error;
}

std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// A calibrated head: nothing zero, nothing round.
HeadGeometry Calibrated() {
  HeadGeometry g = HeadGeometry::Default();
  g.baseline_m = 0.30123456789012345;
  g.tilt_above_pan_m = 0.0987654321;
  g.vergence_forward_m = -0.00123456789;
  g.left_camera_offset_m = {0.0011, -0.0023, 0.031415926535};
  g.right_camera_offset_m = {-0.0007, 0.0019, 0.0288};
  g.left_camera_rotation = {0.01234567, -0.0098765, 0.0031};
  g.right_camera_rotation = {-0.0021, 0.0145, -0.0077};
  g.limits[1] = {-0.61, 0.59};
  g.limits[2] = {-kPi, 0.2};  // the +-180 deg bound itself survives the degrees
  return g;
}

const std::string kMinimal =
    "%YAML:1.0\n"
    "---\n"
    "model: activegaze_head_kinematics\n"
    "baseline_m: 0.3\n"
    "tilt_above_pan_m: 0.1\n"
    "vergence_forward_m: 0.0\n"
    "left_camera:\n"
    "   offset_m: [ 0., 0., 0.03 ]\n"
    "   rotation_deg: [ 0., 0., 0. ]\n"
    "right_camera:\n"
    "   offset_m: [ 0., 0., 0.03 ]\n"
    "   rotation_deg: [ 0., 0., 0. ]\n";

const std::string kLimits =
    "joint_limits_deg:\n"
    "   pan: [ -90., 90. ]\n"
    "   tilt: [ -45., 45. ]\n"
    "   left_vergence: [ -45., 10. ]\n"
    "   right_vergence: [ -10., 45. ]\n";

TEST(KinematicsIoTest, WriteReadRoundTripIsExact) {
  const HeadGeometry g = Calibrated();
  const std::string path = TempPath("roundtrip.yml");
  WriteHeadGeometryYaml(path, g);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const HeadGeometry back = ReadHeadGeometryYaml(path);
  // Lengths are written as they are (17 digits); angles go through degrees, which costs at most
  // a few ulps.
  EXPECT_EQ(back.baseline_m, g.baseline_m);
  EXPECT_EQ(back.tilt_above_pan_m, g.tilt_above_pan_m);
  EXPECT_EQ(back.vergence_forward_m, g.vergence_forward_m);
  EXPECT_EQ(back.left_camera_offset_m, g.left_camera_offset_m);
  EXPECT_EQ(back.right_camera_offset_m, g.right_camera_offset_m);
  EXPECT_LT((back.left_camera_rotation - g.left_camera_rotation).norm(), 1e-15);
  EXPECT_LT((back.right_camera_rotation - g.right_camera_rotation).norm(), 1e-15);
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_NEAR(back.limits[i].min_rad, g.limits[i].min_rad, 1e-14) << i;
    EXPECT_NEAR(back.limits[i].max_rad, g.limits[i].max_rad, 1e-14) << i;
  }
  EXPECT_TRUE(back.Check());
  // Written again, the text is the same: nothing drifts through repeated saves.
  EXPECT_EQ(HeadGeometryToYamlString(back), HeadGeometryToYamlString(g));
  std::remove(path.c_str());
}

TEST(KinematicsIoTest, TheDocumentedFormatReadsAndLimitsAreOptional) {
  const HeadGeometry without = HeadGeometryFromYamlString(kMinimal, "head.yml");
  const HeadGeometry with = HeadGeometryFromYamlString(kMinimal + kLimits, "head.yml");
  const HeadGeometry defaults = HeadGeometry::Default();
  EXPECT_EQ(without.baseline_m, 0.3);
  EXPECT_EQ(without.tilt_above_pan_m, 0.1);
  EXPECT_EQ(without.left_camera_offset_m, Eigen::Vector3d(0, 0, 0.03));
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(without.limits[i].min_rad, defaults.limits[i].min_rad);
    EXPECT_EQ(without.limits[i].max_rad, defaults.limits[i].max_rad);
    EXPECT_NEAR(with.limits[i].min_rad, defaults.limits[i].min_rad, 1e-15);
    EXPECT_NEAR(with.limits[i].max_rad, defaults.limits[i].max_rad, 1e-15);
  }
  // The simulator's head, written and read, is the simulator's head.
  const HeadGeometry back =
      HeadGeometryFromYamlString(HeadGeometryToYamlString(defaults), "default.yml");
  EXPECT_EQ(back.left_camera_offset_m, defaults.left_camera_offset_m);
  EXPECT_EQ(back.tilt_above_pan_m, defaults.tilt_above_pan_m);
}

TEST(KinematicsIoTest, EveryFieldIsCheckedWithItsRange) {
  ExpectRefused(Replaced(kMinimal, "baseline_m: 0.3", "baseline_m: 0.005"), "'baseline_m'");
  ExpectRefused(Replaced(kMinimal, "baseline_m: 0.3", "baseline_m: 2.5"), "'baseline_m'");
  ExpectRefused(Replaced(kMinimal, "baseline_m: 0.3", "baseline_m: .nan"), "'baseline_m'");
  ExpectRefused(Replaced(kMinimal, "baseline_m: 0.3", "baseline_m: \"wide\""), "'baseline_m'");
  ExpectRefused(Replaced(kMinimal, "tilt_above_pan_m: 0.1", "tilt_above_pan_m: 0.7"),
                "'tilt_above_pan_m'");
  ExpectRefused(Replaced(kMinimal, "vergence_forward_m: 0.0", "vergence_forward_m: -0.6"),
                "'vergence_forward_m'");
  ExpectRefused(Replaced(kMinimal, "baseline_m: 0.3\n", ""), "'baseline_m' is missing");
  // Offsets: each component, the length of the list, a list at all.
  ExpectRefused(Replaced(kMinimal, "offset_m: [ 0., 0., 0.03 ]", "offset_m: [ 0., 0.6, 0.03 ]"),
                "'left_camera.offset_m[1]'");
  ExpectRefused(Replaced(kMinimal, "offset_m: [ 0., 0., 0.03 ]", "offset_m: [ 0., 0. ]"),
                "'left_camera.offset_m'");
  ExpectRefused(Replaced(kMinimal, "offset_m: [ 0., 0., 0.03 ]", "offset_m: 0.03"),
                "'left_camera.offset_m'");
  const std::string right = "right_camera:\n   offset_m: [ 0., 0., 0.03 ]";
  ExpectRefused(Replaced(kMinimal, right, "right_camera:\n   offset_m: [ 0., 0., 1. ]"),
                "'right_camera.offset_m[2]'");
  // Rotations: each component within 30 deg, and the whole turn too.
  ExpectRefused(Replaced(kMinimal, "rotation_deg: [ 0., 0., 0. ]", "rotation_deg: [ 31., 0., 0. ]"),
                "'left_camera.rotation_deg[0]'");
  ExpectRefused(
      Replaced(kMinimal, "rotation_deg: [ 0., 0., 0. ]", "rotation_deg: [ 25., 25., 0. ]"),
      "'left_camera.rotation_deg' turns the camera by");
  EXPECT_NO_THROW(HeadGeometryFromYamlString(
      Replaced(kMinimal, "rotation_deg: [ 0., 0., 0. ]", "rotation_deg: [ 0., 30., 0. ]")));
  ExpectRefused(
      Replaced(kMinimal, "left_camera:\n   offset_m: [ 0., 0., 0.03 ]\n", "left_camera:\n"),
      "'left_camera.offset_m' is missing");
  ExpectRefused(Replaced(kMinimal, "   rotation_deg: [ 0., 0., 0. ]\nright", "right"),
                "'left_camera.rotation_deg' is missing");
  // Joint limits: within +-180 deg, the minimum below the maximum, all four joints.
  ExpectRefused(kMinimal + Replaced(kLimits, "[ -90., 90. ]", "[ -190., 90. ]"),
                "'joint_limits_deg.pan[0]'");
  ExpectRefused(kMinimal + Replaced(kLimits, "[ -45., 45. ]", "[ 45., -45. ]"),
                "'joint_limits_deg.tilt': the minimum 45 is not below the maximum -45");
  ExpectRefused(kMinimal + Replaced(kLimits, "[ -10., 45. ]", "[ -10., -10. ]"),
                "'joint_limits_deg.right_vergence'");
  ExpectRefused(kMinimal + Replaced(kLimits, "   tilt: [ -45., 45. ]\n", ""),
                "'joint_limits_deg.tilt' is missing");
}

TEST(KinematicsIoTest, UnknownAndRepeatedFieldsAreRefused) {
  ExpectRefused(kMinimal + "zoom: 2\n", "unknown field 'zoom'");
  ExpectRefused(Replaced(kMinimal, "   rotation_deg: [ 0., 0., 0. ]\nright",
                         "   rotation_deg: [ 0., 0., 0. ]\n   roll_deg: 1.\nright"),
                "unknown field 'left_camera.roll_deg'");
  ExpectRefused(kMinimal + Replaced(kLimits, "   pan:", "   yaw: [ -1., 1. ]\n   pan:"),
                "unknown field 'joint_limits_deg.yaw'");
  ExpectRefused(kMinimal + "baseline_m: 0.3\n", "'baseline_m' given twice");
}

TEST(KinematicsIoTest, ACameraFileGivenByMistakeIsNamedAsOne) {
  const std::string camera = ZoomCameraToYamlString(DefaultZoomCamera());
  ExpectRefused(camera, "this is a camera model file (model: activegaze_zoom_camera)");
  ExpectRefused(Replaced(kMinimal, "activegaze_head_kinematics", "activegaze_head"),
                "field 'model' must be 'activegaze_head_kinematics'");
  ExpectRefused(Replaced(kMinimal, "model: activegaze_head_kinematics\n", ""),
                "field 'model' is missing");
  ExpectRefused("%YAML:1.0\n---\ncamera_matrix: 1\nimage_width: 320\n",
                "an OpenCV camera calibration");
}

TEST(KinematicsIoTest, MalformedNestedOrHugeTextIsRefusedBeforeTheParser) {
  ExpectRefused("", "empty");
  ExpectRefused("%YAML:1.0\n---\nbaseline_m: [ 0.3\n", "head.yml");
  ExpectRefused("%YAML:1.0\n---\nmodel: " + std::string(300, '[') + "\n", "head.yml");
  std::string nested = "%YAML:1.0\n---\nmodel: activegaze_head_kinematics\n";
  std::string indent;
  for (int i = 0; i < 40; ++i) {
    nested += indent + "a" + std::to_string(i) + ":\n";
    indent += "    ";
  }
  nested += indent + "b: 1\n";
  ExpectRefused(nested, "nested deeper");
  ExpectRefused("%YAML:1.0\n---\nmodel: activegaze_head_kinematics\nbaseline_m: [" +
                    std::string(70, '[') + "\n",
                "head.yml");
  std::string huge = kMinimal;
  while (huge.size() < (100 << 10)) huge += "# a comment that pads the file to a size\n";
  const std::string path = WriteText("huge.yml", huge);
  const std::string error = ErrorOf([&] { ReadHeadGeometryYaml(path); });
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("larger than"), std::string::npos) << error;
  std::remove(path.c_str());
}

TEST(KinematicsIoTest, AMissingFileIsAClearError) {
  const std::string error =
      ErrorOf([] { ReadHeadGeometryYaml("/nonexistent/head_kinematics.yml"); });
  EXPECT_NE(error.find("/nonexistent/head_kinematics.yml"), std::string::npos) << error;
  EXPECT_NE(error.find("not found"), std::string::npos) << error;
}

TEST(KinematicsIoTest, AFailedWriteKeepsTheSavedFile) {
  const std::string path = TempPath("kept.yml");
  WriteHeadGeometryYaml(path, HeadGeometry::Default());
  HeadGeometry bad = HeadGeometry::Default();
  bad.baseline_m = -1.0;
  EXPECT_THROW(WriteHeadGeometryYaml(path, bad), CheckError);
  // Within Check() but outside the file's ranges: refused too, never a file that cannot be read.
  HeadGeometry wide = HeadGeometry::Default();
  wide.baseline_m = 3.0;
  const std::string error = ErrorOf([&] { WriteHeadGeometryYaml(path, wide); });
  EXPECT_NE(error.find("would not read back"), std::string::npos) << error;
  EXPECT_NE(error.find("'baseline_m'"), std::string::npos) << error;
  EXPECT_EQ(ReadHeadGeometryYaml(path).baseline_m, HeadGeometry::Default().baseline_m);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace ag
