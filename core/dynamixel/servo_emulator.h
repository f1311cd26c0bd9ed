// An emulated chain of X-series servos on a Dynamixel Protocol 2.0 bus, for tests, the CLI's
// `emulate dynamixel` and hardware-in-the-loop runs. Each servo has the control table (defaults
// of an XM430-W350), position mode with profile velocity and acceleration, velocity mode, its own
// position limits (goals outside them are refused with a data limit error, as the servo does),
// torque enable (EEPROM items writable only with the torque off), status return level, return
// delay, homing offset, and the hardware error status (an overload turns the torque off and sets
// the alert bit in every status packet until a reboot). Time comes from a Clock: motion is
// integrated up to the clock's present whenever the bus or a caller looks (1 ms steps).
// Faults can be injected while serving. Thread-safe: Serve runs on its own thread.
#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include "core/dynamixel/control_table.h"
#include "core/dynamixel/protocol.h"
#include "core/serial/byte_link.h"
#include "core/util/clock.h"

namespace ag::dxl {

struct ServoPhysics {
  double max_velocity_rad_s = 4.8;        // no-load speed at 12 V (46 rpm)
  double max_acceleration_rad_s2 = 80.0;  // with profile acceleration 0 (no profile)
  std::uint16_t model_number = 1020;      // XM430-W350
  std::uint8_t firmware = 45;
};

struct EmulatorFaults {
  double drop_byte_probability = 0.0;      // of each reply byte
  double corrupt_byte_probability = 0.0;   // of each reply byte (one bit flipped)
  double late_reply_s = 0.0;               // extra delay before every reply
  std::vector<std::uint8_t> silent_ids;    // these servos stop answering
  std::vector<std::uint8_t> overload_ids;  // these servos report an overload (torque off)
  unsigned seed = 1;
};

struct ServoTruth {
  double position_rad = 0.0;  // from the centre tick (2048), without the homing offset
  double velocity_rad_s = 0.0;
  bool torque = false;
};

class ServoEmulator {
 public:
  ServoEmulator(const std::vector<std::uint8_t>& ids, Clock* clock,
                const ServoPhysics& physics = {});
  ~ServoEmulator();

  // Serves the link on a thread until Stop(); a link that fails ends serving (Serving() false).
  void Start(ByteLink* link);
  void Stop();
  bool Serving() const { return serving_; }

  // Handles one instruction packet's bytes and returns the reply bytes (in-process use and tests).
  std::vector<std::uint8_t> Handle(const std::vector<std::uint8_t>& instruction_bytes);

  void SetFaults(const EmulatorFaults& faults);
  // The servo's true state at the clock's present (for the simulator's rendering and tests).
  ServoTruth Truth(std::uint8_t id);
  // Puts a servo at a position (ticks from the centre), at rest: the head as it was powered up.
  void Place(std::uint8_t id, double position_rad);
  // Turns a limp servo by hand (torque off; CheckError otherwise): its goal stays what it was.
  void MoveByHand(std::uint8_t id, double position_rad);
  long PacketsHandled() const { return packets_; }
  // Bytes read from the link and handled (every complete packet among them answered). A driver
  // on a virtual clock waits for its bytes here after each write: a real servo acts on a packet
  // within microseconds, so in virtual time it acts at once, however the threads are scheduled.
  std::uint64_t BytesHandled() const;
  // Waits until BytesHandled() >= bytes, or serving ends, or timeout_s passes (wall clock);
  // true when the bytes were handled.
  bool WaitHandled(std::uint64_t bytes, double timeout_s) const;

 private:
  struct Servo {
    std::array<std::uint8_t, x_series::kTableSize> table{};
    double q = 0.0, v = 0.0;  // rad from the centre tick, rad/s
  };
  std::int64_t Get(const Servo& s, const Item& item) const;
  void Set(Servo* s, const Item& item, std::int64_t value);
  void AdvanceLocked(double t_s);
  void StepLocked(Servo* s, double dt);
  void ApplyOverloadsLocked();
  // The reply packets to one instruction (none for sync write or a silent servo).
  std::vector<Packet> ProcessLocked(const Packet& p);
  std::optional<Packet> WriteLocked(std::uint8_t id, Servo* s, std::uint16_t address,
                                    const std::vector<std::uint8_t>& data, bool reply);
  std::uint8_t ErrorByte(const Servo& s, std::uint8_t error) const;
  bool Silent(std::uint8_t id) const;
  std::vector<std::uint8_t> Garble(const std::vector<std::uint8_t>& bytes);
  void ServeLoop(ByteLink* link);

  Clock* clock_;
  ServoPhysics physics_;
  std::mutex mutex_;
  std::map<std::uint8_t, Servo> servos_;
  double t_s_;
  EmulatorFaults faults_;
  std::mt19937 rng_;
  std::thread thread_;
  std::atomic<bool> stop_{false}, serving_{false};
  std::atomic<long> packets_{0};
  mutable std::mutex handled_mutex_;
  mutable std::condition_variable handled_cv_;
  std::uint64_t bytes_handled_ = 0;  // under handled_mutex_
};

}  // namespace ag::dxl
