// The device dialog's finds and tests against the emulators on pseudo-terminals (the servo and
// the VISCA camera behave like the devices) and a real video file: each test names the device
// and what it found; a wrong baud rate, a missing port or a missing camera give a clear message.
#include "core/pipeline/device_probe.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/dynamixel/servo_emulator.h"
#include "core/serial/pty_device.h"
#include "core/util/clock.h"
#include "core/visca/visca_emulator.h"

namespace ag {
namespace {

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(DeviceProbeTest, PingsTheServosOnAPseudoTerminal) {
  PtyDevice pty;
  RealTimeClock clock;
  dxl::ServoEmulator servos({1, 2, 3, 4}, &clock);
  servos.Start(&pty);
  const ProbeResult r = PingServos(pty.SlavePath(), 1000000, {1, 2, 3, 4});
  servos.Stop();
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(Contains(r.message, "servo 1: XM430-W350 (model 1020), firmware 45")) << r.message;
  EXPECT_TRUE(Contains(r.message, "4 of 4 servos answered on " + pty.SlavePath())) << r.message;
}

TEST(DeviceProbeTest, TheServosAnswerEveryClientInTurn) {
  // A device outlives its clients: a second program opening the port after the first closed it
  // (the pty's slave side closed and opened again) finds the servos as the first did.
  PtyDevice pty;
  RealTimeClock clock;
  dxl::ServoEmulator servos({1, 2, 3, 4}, &clock);
  servos.Start(&pty);
  for (int client = 0; client < 3; ++client) {
    const ProbeResult r = PingServos(pty.SlavePath(), 1000000, {1, 2, 3, 4});
    EXPECT_TRUE(r.ok) << "client " << client << ": " << r.message;
  }
  servos.Stop();
}

TEST(DeviceProbeTest, AMissingServoIsNamedAndTheOthersStillAnswer) {
  PtyDevice pty;
  RealTimeClock clock;
  dxl::ServoEmulator servos({1, 2, 4}, &clock);
  servos.Start(&pty);
  const ProbeResult r = PingServos(pty.SlavePath(), 1000000, {1, 2, 3, 4});
  servos.Stop();
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(Contains(r.message, "servo 3: ")) << r.message;
  EXPECT_TRUE(Contains(r.message, "3 of 4 servos answered")) << r.message;
}

TEST(DeviceProbeTest, AWrongBaudRateFindsNoServo) {
  PtyDevice pty;
  pty.SetDeviceBaud(57600);  // the servos are set to 57600; the test asks at 1 Mbaud
  RealTimeClock clock;
  dxl::ServoEmulator servos({1}, &clock);
  servos.Start(&pty);
  const ProbeResult r = PingServos(pty.SlavePath(), 1000000, {1});
  servos.Stop();
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(Contains(r.message, "0 of 1 servos answered")) << r.message;
}

TEST(DeviceProbeTest, AMissingPortIsNamed) {
  const ProbeResult r = PingServos("/dev/ttyUSB_no_such_port", 1000000, {1});
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(Contains(r.message, "/dev/ttyUSB_no_such_port")) << r.message;
  const ProbeResult z = TestZoom("/dev/ttyUSB_no_such_port", 9600);
  EXPECT_FALSE(z.ok);
  EXPECT_TRUE(Contains(z.message, "/dev/ttyUSB_no_such_port")) << z.message;
}

TEST(DeviceProbeTest, MovesTheZoomOfAnEmulatedCameraAndBack) {
  PtyDevice pty;
  RealTimeClock clock;
  ViscaEmulator camera(pty, &clock);
  camera.Start();
  const ProbeResult r = TestZoom(pty.SlavePath(), 9600, 2.0);
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(Contains(r.message, "zoomed 1.00x -> 2.0x in ")) << r.message;
}

TEST(DeviceProbeTest, GrabsAFrameFromAVideoAndNamesAMissingCamera) {
  const std::string video = std::string(AG_TEST_DATA_DIR) + "/video/vtest_384x288.avi";
  const ProbeResult r = GrabFrame(video);
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.image.cols, 384);
  EXPECT_EQ(r.image.rows, 288);
  EXPECT_TRUE(Contains(r.message, "384x288")) << r.message;
  const ProbeResult missing = GrabFrame("/dev/video_no_such_camera");
  EXPECT_FALSE(missing.ok);
  EXPECT_EQ(missing.message, "/dev/video_no_such_camera: not found");
}

TEST(DeviceProbeTest, ListsAnEmulatorsPortAndOnlyCaptureCameras) {
  PtyDevice pty;
  const auto ports = ListSerialPorts({pty.SlavePath(), "/nonexistent/ttyX"});
  EXPECT_NE(std::find(ports.begin(), ports.end(), pty.SlavePath()), ports.end());
  EXPECT_EQ(std::find(ports.begin(), ports.end(), "/nonexistent/ttyX"), ports.end());
  for (const auto& c : ListCameras()) EXPECT_EQ(c.path.rfind("/dev/video", 0), 0u) << c.path;
}

}  // namespace
}  // namespace ag
