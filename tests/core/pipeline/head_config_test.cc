#include "core/pipeline/head_config.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/geometry/kinematics_io.h"
#include "core/pipeline/live_head.h"
#include "core/util/check.h"

namespace ag {
namespace {

double DegToRadForTest(double deg) { return deg * M_PI / 180.0; }

const std::string kExample = std::string(AG_RESOURCE_DIR) + "/heads/example_head.yml";

std::string ErrorOf(const std::string& yaml) {
  try {
    HeadConfigFromYaml(yaml, "head.yml", "/base");
  } catch (const CheckError& e) {
    return e.what();
  }
  return "";
}

const std::string kMinimal =
    "%YAML:1.0\n---\nmotors:\n  driver: dynamixel\n  port: \"/dev/ttyUSB0\"\n"
    "  pan: { id: 1 }\n  tilt: { id: 2, direction: -1 }\n  left_vergence: { id: 3 }\n"
    "  right_vergence: { id: 4 }\n";

TEST(HeadConfig, TheShippedExampleReads) {
  const HeadConfig h = LoadHeadConfig(kExample);
  EXPECT_EQ(h.name, "example head");
  EXPECT_EQ(h.motors.driver, "dynamixel");
  EXPECT_EQ(h.motors.port, "/tmp/ttyDXL");
  EXPECT_EQ(h.motors.ids, (std::vector<std::uint8_t>{1, 2, 3, 4}));
  ASSERT_TRUE(h.dynamixel.limits[0].has_value());
  EXPECT_NEAR(h.dynamixel.limits[0]->max_rad, 80.0 * M_PI / 180, 1e-12);
  EXPECT_FALSE(h.dynamixel.limits[2].has_value());
  EXPECT_NEAR(h.dynamixel.max_velocity_rad_s[2], 258.0 * M_PI / 180, 1e-12);
  EXPECT_EQ(h.zoom.driver, "visca");
  EXPECT_EQ(h.zoom.baud, 9600);
  ASSERT_TRUE(h.left && h.right);
  EXPECT_EQ(h.right->device, "/dev/video1");
  EXPECT_EQ(h.left->width, 320);
  EXPECT_NEAR(h.left->latency_s, 0.033, 1e-12);
  // Relative to the head file's folder.
  EXPECT_EQ(h.camera_calibration, std::string(AG_RESOURCE_DIR) + "/cameras/default_320x240.yml");
}

TEST(HeadConfig, DefaultsAndDirections) {
  const HeadConfig h = HeadConfigFromYaml(kMinimal, "head.yml", "/base");
  EXPECT_EQ(h.motors.baud, 1000000);
  EXPECT_EQ(h.dynamixel.joints[1].direction, -1);
  EXPECT_EQ(h.dynamixel.joints[0].direction, 1);
  EXPECT_EQ(h.zoom.driver, "simulated");
  EXPECT_FALSE(h.left.has_value());
}

TEST(HeadConfig, ErrorsNameTheField) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string s = kMinimal;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_NE(ErrorOf(with("tilt: { id: 2,", "tilt: { id: 1,")).find("IDs must be different"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with("{ id: 3 }", "{ id: 300 }")).find("'motors.left_vergence.id' = 300"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with("direction: -1", "direction: 0")).find("must be 1 or -1"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with("{ id: 4 }", "{ id: 4, min_deg: 10 }")).find("give both"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with("{ id: 4 }", "{ id: 4, min_deg: 10, max_deg: 5 }")).find("not below"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with("  pan: { id: 1 }\n", "")).find("'motors.pan' is missing"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf(with("{ id: 1 }", "{ id: 1, speed: 3 }")).find("unknown field 'motors.pan.speed'"),
      std::string::npos);
  EXPECT_NE(ErrorOf(with("driver: dynamixel", "driver: herkulex")).find("simulated or dynamixel"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kMinimal + "  baud: 12345\n").find("not a standard rate"), std::string::npos);
  EXPECT_NE(ErrorOf(with("{ id: 1 }", "{ id: 1.5 }")).find("must be whole"), std::string::npos);
  EXPECT_NE(ErrorOf(with("{ id: 1 }", "{ id: 1, id: 7 }")).find("'motors.pan.id' given twice"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf(with("{ id: 1 }", "{ id: 1, max_velocity_deg_s: 2000 }")).find("outside [1, 1405]"),
      std::string::npos);
  EXPECT_NE(ErrorOf(kMinimal + "cameras:\n  left: { device: \"0\" }\n").find("both left and right"),
            std::string::npos);
  // Not YAML an OpenCV-written or hand-written head file holds: refused before OpenCV parses it.
  EXPECT_NE(ErrorOf("%YAML:1.0\n---\nmotors: &anchor\n").find("head.yml: line 3"),
            std::string::npos);
  EXPECT_NE(ErrorOf("%YAML:1.0\n---\nname: " + std::string(100, '[')).find("head.yml"),
            std::string::npos);
}

std::string WriteHead(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string ExampleText() {
  std::ifstream in(kExample);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

const std::string kZoomTable =
    "zoom:\n  driver: visca\n  port: emulated\n"
    "  magnifications: [1, 2, 5.5, 12]\n  positions: [0, 9000, 14000, 16384]\n";

TEST(HeadConfig, TheLensOwnZoomTable) {
  const HeadConfig h = HeadConfigFromYaml(kMinimal + kZoomTable, "head.yml", "/base");
  ASSERT_EQ(h.zoom.table.size(), 4u);
  EXPECT_EQ(h.zoom.table[2].magnification, 5.5);
  EXPECT_EQ(h.zoom.table[2].position, 14000);
  EXPECT_EQ(h.zoom.table[3].magnification, 12.0);
  // Without the fields: the FCB-IX11A table (empty here).
  EXPECT_TRUE(HeadConfigFromYaml(kMinimal, "head.yml", "/base").zoom.table.empty());
  auto error = [](const std::string& from, const std::string& to) {
    return ErrorOf(Replaced(kMinimal + kZoomTable, from, to));
  };
  EXPECT_NE(error("[1, 2, 5.5, 12]", "[1, 2, 5.5]").find("same number of entries"),
            std::string::npos);
  EXPECT_NE(error("[1, 2, 5.5, 12]", "[1, 5.5, 2, 12]").find("zoom table entry 2"),
            std::string::npos);
  EXPECT_NE(error("[0, 9000, 14000, 16384]", "[0, 9000, 9000, 16384]").find("entry 2"),
            std::string::npos);
  EXPECT_NE(
      error("[1, 2, 5.5, 12]", "[1.5, 2, 5.5, 12]").find("'zoom.magnifications[0]' must be 1"),
      std::string::npos);
  EXPECT_NE(error("16384]", "70000]").find("'zoom.positions[3]' = 70000 is outside"),
            std::string::npos);
  EXPECT_NE(error("  positions: [0, 9000, 14000, 16384]\n", "").find("go together"),
            std::string::npos);
  EXPECT_NE(error("[1, 2, 5.5, 12]", "3").find("lists of numbers"), std::string::npos);
}

// The driver converts by the head file's table: 5.5x goes to the lens as position 14000.
TEST(HeadConfig, TheZoomDriverUsesTheHeadFilesTable) {
  const HeadConfig h = HeadConfigFromYaml(kMinimal + kZoomTable, "head.yml", "/base");
  RealTimeClock clock;
  ViscaZoomHead zoom(h.zoom, &clock, 1.0, 20.0, 1.0);
  ASSERT_NE(zoom.Emulator(), nullptr);
  zoom.Driver().CommandZoom(5.5);
  ASSERT_TRUE(zoom.Emulator()->WaitFor(
      [](const ViscaEmulatorStats& s) { return s.completions >= 1; }, 5.0));
  EXPECT_EQ(zoom.Emulator()->ZoomPosition(), 14000);
  // The range is the table's (12x), not the FCB-IX11A's 10x: 12x is reachable.
  zoom.Driver().CommandZoom(12.0);
  ASSERT_TRUE(zoom.Emulator()->WaitFor(
      [](const ViscaEmulatorStats& s) { return s.completions >= 2; }, 5.0));
  EXPECT_EQ(zoom.Emulator()->ZoomPosition(), 16384);
}

TEST(LiveHeadPlan, TheHeadFilesCamerasDevicesAndInputs) {
  const LiveHeadPlan plan = PlanLiveHead(kExample);
  EXPECT_EQ(plan.cameras.kind, OpenCvStereoSpec::Kind::kTwoFiles);  // device paths
  EXPECT_EQ(plan.cameras.left_file, "/dev/video0");
  EXPECT_EQ(plan.cameras.right_file, "/dev/video1");
  EXPECT_DOUBLE_EQ(plan.cameras.frame_rate_hz, 30.0);
  EXPECT_DOUBLE_EQ(plan.cameras.exposure_latency_s, 0.033);
  // What each camera device is asked for.
  EXPECT_EQ(plan.cameras.left_capture.width, 320);
  EXPECT_EQ(plan.cameras.right_capture.height, 240);
  EXPECT_DOUBLE_EQ(plan.cameras.right_capture.fps, 30.0);
  EXPECT_DOUBLE_EQ(plan.cameras.left_capture.exposure, -1.0);
  EXPECT_EQ(plan.devices.motors.driver, "dynamixel");
  EXPECT_EQ(plan.devices.zoom.port, "/tmp/ttyVISCA");
  EXPECT_EQ(plan.devices.gaze_source, "vision");
  // Inputs: the head file, both cameras, the calibration (no output may replace them).
  EXPECT_EQ(plan.inputs.size(), 4u);
  EXPECT_EQ(plan.inputs[0], kExample);
}

TEST(LiveHeadPlan, DeviceIndicesAndTheStereoPairsOneRateAndLatency) {
  std::string text = Replaced(ExampleText(), "\"/dev/video0\"", "\"0\"");
  text = Replaced(text, "\"/dev/video1\"", "\"2\"");
  text = Replaced(text, "\"../cameras/default_320x240.yml\"",
                  "\"" + std::string(AG_RESOURCE_DIR) + "/cameras/default_320x240.yml\"");
  const LiveHeadPlan plan = PlanLiveHead(WriteHead("indices.yml", text));
  EXPECT_EQ(plan.cameras.kind, OpenCvStereoSpec::Kind::kTwoDevices);
  EXPECT_EQ(plan.cameras.left_device, 0);
  EXPECT_EQ(plan.cameras.right_device, 2);
  const auto error = [](const std::string& path) {
    try {
      PlanLiveHead(path);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string rate =
      WriteHead("rates.yml", Replaced(text, "device: \"2\", width: 320, height: 240, fps: 30",
                                      "device: \"2\", width: 320, height: 240, fps: 25"));
  EXPECT_NE(error(rate).find("cameras.left.fps 30 and cameras.right.fps 25 differ"),
            std::string::npos)
      << error(rate);
  const std::string late =
      WriteHead("latency.yml", Replaced(text, "exposure: -1, latency_s: 0.033 }\n  right",
                                        "exposure: -1, latency_s: 0.05 }\n  right"));
  EXPECT_NE(error(late).find("latency_s 0.05 and cameras.right.latency_s 0.033 differ"),
            std::string::npos)
      << error(late);
  EXPECT_NE(error(kExample + ".missing").find("missing"), std::string::npos);
  EXPECT_THROW(PlanLiveHead(kExample, "simulated"), std::invalid_argument);
  // calibration.kinematics: the head kinematics file is read into the plan (before any device
  // opens), relative to the head file.
  const std::string with_kinematics =
      Replaced(text, "calibration:\n", "calibration:\n  kinematics: \"head_geometry.yml\"\n");
  const std::string kinematics = WriteHead("kinematics.yml", with_kinematics);
  const std::string geometry_path =
      (std::filesystem::path(kinematics).parent_path() / "head_geometry.yml").string();
  HeadGeometry g = HeadGeometry::Default();
  g.baseline_m = 0.287;
  g.right_camera_rotation = {0.0, 0.0, 0.02};
  WriteHeadGeometryYaml(geometry_path, g);
  const LiveHeadPlan calibrated = PlanLiveHead(kinematics);
  ASSERT_TRUE(calibrated.kinematics.has_value());
  EXPECT_EQ(calibrated.kinematics->baseline_m, 0.287);
  EXPECT_NEAR(calibrated.kinematics->right_camera_rotation.z(), 0.02, 1e-15);
  EXPECT_EQ(calibrated.inputs.back(), geometry_path);
  EXPECT_FALSE(plan.kinematics.has_value());  // none named: the default geometry
  // A malformed one stops the plan, naming the kinematics file and its field.
  {
    std::ofstream(geometry_path) << "%YAML:1.0\n---\nmodel: activegaze_head_kinematics\n"
                                    "baseline_m: 7\n";
  }
  EXPECT_NE(error(kinematics).find(geometry_path + ": field 'baseline_m'"), std::string::npos)
      << error(kinematics);
  std::filesystem::remove(geometry_path);
  EXPECT_NE(error(kinematics).find("head_geometry.yml"), std::string::npos) << error(kinematics);
  // The head file's motor limits narrow the kinematics' joint limits; limits that do not overlap
  // them at all are refused by name (pan: -80 to 80 deg in the example).
  g.limits[0] = {DegToRadForTest(85.0), DegToRadForTest(120.0)};
  WriteHeadGeometryYaml(geometry_path, g);
  EXPECT_NE(error(kinematics).find("field 'motors.pan': the limits [-80, 80] deg do not overlap"),
            std::string::npos)
      << error(kinematics);
  std::filesystem::remove(geometry_path);
}

}  // namespace
}  // namespace ag
