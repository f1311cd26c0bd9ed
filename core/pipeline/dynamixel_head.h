// The head's motors on a Dynamixel bus, for a session: `--motors dynamixel:PORT[,ids=1,2,3,4]
// [,baud=N]` (docs/devices.md). PORT "emulated" runs the servo emulator on a pseudo-terminal in
// this process, on the session's clock, placed at the session's initial joints: every scenario
// then runs through the real driver, protocol, termios port and byte stream, stepped or in real
// time. Any other PORT is a serial device (real servos, or `activegaze-cli emulate dynamixel`)
// and needs a real-time session. Owns everything it opens; not thread-safe itself (the driver
// it hands out is).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/dynamixel/dynamixel_motor_driver.h"
#include "core/dynamixel/servo_emulator.h"
#include "core/serial/pty_device.h"
#include "core/serial/serial_port.h"

namespace ag {

struct MotorSpec {
  std::string driver = "simulated";              // "simulated" or "dynamixel"
  std::string port;                              // dynamixel: a device path or "emulated"
  std::vector<std::uint8_t> ids = {1, 2, 3, 4};  // pan, tilt, left vergence, right vergence
  int baud = 1000000;
  bool Emulated() const { return driver == "dynamixel" && port == "emulated"; }
};

// "simulated", "dynamixel:PORT", "dynamixel:PORT,ids=1,2,3,4,baud=1000000". Throws
// std::invalid_argument naming what is wrong.
MotorSpec ParseMotorSpec(const std::string& text);

class EmulatorPacedLink;

class DynamixelHead {
 public:
  // Throws std::runtime_error (from the driver: the servo, joint and port) when the bus does not
  // come up.
  DynamixelHead(const MotorSpec& spec, const HeadKinematics& kinematics, Clock* clock,
                const JointState& initial, const DynamixelHeadOptions& options = {});
  ~DynamixelHead();

  DynamixelMotorDriver& Driver() { return *driver_; }
  // The emulator (port "emulated"), for fault injection and ground truth; null otherwise.
  dxl::ServoEmulator* Emulator() { return emulator_.get(); }
  std::string PortName() const { return port_name_; }

 private:
  std::unique_ptr<PtyDevice> pty_;
  std::unique_ptr<dxl::ServoEmulator> emulator_;
  std::unique_ptr<SerialPort> port_;
  std::unique_ptr<EmulatorPacedLink> paced_;  // port_ paced by the emulator (port "emulated")
  std::unique_ptr<DynamixelMotorDriver> driver_;
  std::string port_name_;
};

}  // namespace ag
