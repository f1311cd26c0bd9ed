#include "core/dynamixel/dynamixel_motor_driver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/dynamixel/control_table.h"
#include "core/util/check.h"

namespace ag {

using namespace dxl::x_series;

namespace {

constexpr Joint kJoints[kNumJoints] = {Joint::kPan, Joint::kTilt, Joint::kLeftVergence,
                                       Joint::kRightVergence};

}  // namespace

bool DynamixelHeadOptions::Check() const {
  for (int i = 0; i < kNumJoints; ++i) {
    if (joints[i].id >= dxl::kBroadcastId) return false;
    if (joints[i].direction != 1 && joints[i].direction != -1) return false;
    if (!std::isfinite(joints[i].offset_rad)) return false;
    // The X-series' Velocity Limit (44) is 0-1023 units of 0.229 rpm: 24.5 rad/s.
    if (!(max_velocity_rad_s[i] > 0 && max_velocity_rad_s[i] <= 1023 * kRadPerSPerUnit))
      return false;
    for (int j = 0; j < i; ++j)
      if (joints[j].id == joints[i].id) return false;
  }
  return bus.Check() && failures_to_disconnect >= 1;
}

DynamixelMotorDriver::DynamixelMotorDriver(ByteLink* link, const HeadKinematics& kinematics,
                                           Clock* clock, const DynamixelHeadOptions& options)
    : kinematics_(kinematics), clock_(clock), options_(options), bus_(link, options.bus) {
  THROW_CHECK_MSG(options.Check(),
                  "Dynamixel head options: IDs 0-252 and distinct, directions +-1, offsets "
                  "finite, velocities in (0, 50) rad/s");
  std::lock_guard<std::mutex> lock(mutex_);
  Connect();
}

DynamixelMotorDriver::~DynamixelMotorDriver() = default;

std::int32_t DynamixelMotorDriver::TicksOf(Joint joint, double angle_rad) const {
  const DynamixelJoint& j = options_.joints[static_cast<int>(joint)];
  return static_cast<std::int32_t>(
      std::lround(kCentreTick + j.direction * (angle_rad - j.offset_rad) / kRadPerTick));
}

double DynamixelMotorDriver::AngleOf(Joint joint, std::int64_t ticks) const {
  const DynamixelJoint& j = options_.joints[static_cast<int>(joint)];
  return j.offset_rad + j.direction * (ticks - kCentreTick) * kRadPerTick;
}

JointLimit DynamixelMotorDriver::LimitOf(int i) const {
  JointLimit lim = kinematics_.Geometry().limits[i];
  if (const auto& narrow = options_.limits[i]) {
    lim.min_rad = std::max(lim.min_rad, narrow->min_rad);
    lim.max_rad = std::min(lim.max_rad, narrow->max_rad);
    THROW_CHECK_MSG(lim.min_rad < lim.max_rad,
                    JointName(kJoints[i])
                        << ": the configured limits [" << narrow->min_rad * 180 / M_PI << ", "
                        << narrow->max_rad * 180 / M_PI << "] deg do not overlap the head's ["
                        << kinematics_.Geometry().limits[i].min_rad * 180 / M_PI << ", "
                        << kinematics_.Geometry().limits[i].max_rad * 180 / M_PI << "] deg");
  }
  return lim;
}

std::vector<std::uint8_t> DynamixelMotorDriver::Ids() const {
  std::vector<std::uint8_t> ids;
  for (const auto& j : options_.joints) ids.push_back(j.id);
  return ids;
}

std::string DynamixelMotorDriver::JointOf(std::uint8_t id) const {
  for (int i = 0; i < kNumJoints; ++i)
    if (options_.joints[i].id == id) return JointName(kJoints[i]);
  return "unknown joint";
}

namespace {
constexpr double kConnectReplyTimeoutS = 0.1;
}  // namespace

void DynamixelMotorDriver::Connect() {
  const std::string port = bus_.LinkName();
  // Connecting waits longer for each reply than a control tick does: a USB adapter's latency
  // timer (FTDI: 16 ms by default) or a loaded machine running an emulator can delay the first
  // answers past the tick's timeout, and a connection that fails on that is a false alarm.
  const double tick_timeout = bus_.ReplyTimeout();
  bus_.SetReplyTimeout(std::max(tick_timeout, kConnectReplyTimeoutS));
  struct Restore {
    dxl::DynamixelBus& bus;
    double timeout;
    ~Restore() { bus.SetReplyTimeout(timeout); }
  } restore{bus_, tick_timeout};
  auto check = [&](const dxl::BusResult& r, int i, const std::string& what) {
    if (r.ok()) return;
    throw std::runtime_error(std::string(JointName(kJoints[i])) + " (servo " +
                             std::to_string(options_.joints[i].id) + " on " + port + "): " + what +
                             ": " + r.message);
  };
  for (int i = 0; i < kNumJoints; ++i) {
    const std::uint8_t id = options_.joints[i].id;
    std::uint16_t model = 0;
    check(bus_.Ping(id, &model), i,
          "does not answer a ping (check its ID, power, baud rate and the cable)");
    std::vector<std::uint8_t> hw;
    check(bus_.Read(id, kHardwareErrorStatus.address, 1, &hw), i, "reading its error status");
    if (hw[0] != 0)
      throw std::runtime_error(
          std::string(JointName(kJoints[i])) + " (servo " + std::to_string(id) + " on " + port +
          "): hardware error: " + dxl::HardwareErrorText(hw[0]) + " (power-cycle or reboot it)");
    // Limits in ticks: the joint's range mapped through direction and offset, inside 0-4095.
    const JointLimit lim = LimitOf(i);
    const std::int32_t a = TicksOf(kJoints[i], lim.min_rad), b = TicksOf(kJoints[i], lim.max_rad);
    const std::int32_t lo = std::min(a, b), hi = std::max(a, b);
    if (lo < 0 || hi > 4095)
      throw std::runtime_error(std::string(JointName(kJoints[i])) + " (servo " +
                               std::to_string(id) + " on " + port + "): its joint range needs ticks " +
                               std::to_string(lo) + " to " + std::to_string(hi) +
                               ", outside the servo's 0-4095: fix the joint's offset_deg or its limits");
    check(bus_.WriteValue(id, kTorqueEnable.address, 0, 1), i, "torque off");
    check(bus_.WriteValue(id, kOperatingMode.address, kPositionMode, 1), i, "position mode");
    // No return delay (the default is 500 us per servo): a tick's sync read of four servos then
    // takes the bus 1.3 ms at 1 Mbaud instead of 3.3 ms (bench/control_tick).
    check(bus_.WriteValue(id, kReturnDelayTime.address, 0, 1), i, "return delay time");
    check(bus_.WriteValue(id, kMaxPositionLimit.address, hi, 4), i, "max position limit");
    check(bus_.WriteValue(id, kMinPositionLimit.address, lo, 4), i, "min position limit");
    const long v_units =
        std::max(1L, std::lround(options_.max_velocity_rad_s[i] / kRadPerSPerUnit));
    check(bus_.WriteValue(id, kVelocityLimit.address, v_units, 4), i, "velocity limit");
    check(bus_.WriteValue(id, kProfileAcceleration.address, 0, 4), i, "profile acceleration");
    check(bus_.WriteValue(id, kProfileVelocity.address, 0, 4), i, "profile velocity");
    const std::string hold = HoldHereLocked(i);
    if (!hold.empty()) throw std::runtime_error(hold);
    check(bus_.WriteValue(id, kTorqueEnable.address, 1, 1), i, "torque on");
  }
  mode_ = kPositionMode;
  torque_on_ = true;
  std::map<std::uint8_t, std::vector<std::uint8_t>> data;
  const double t0 = clock_->NowSeconds();
  const dxl::BusResult r = bus_.SyncRead(kPresentVelocity.address, 8, Ids(), &data);
  if (!r.ok() || data.size() != kNumJoints)
    throw std::runtime_error("Dynamixel head on " + port + ": first reading failed: " + r.message);
  last_.t_s = 0.5 * (t0 + clock_->NowSeconds());
  for (int i = 0; i < kNumJoints; ++i)
    last_.position[kJoints[i]] =
        AngleOf(kJoints[i], dxl::FromLittleEndian(data[options_.joints[i].id].data() + 4, 4, true));
  {
    std::lock_guard<std::mutex> state(state_mutex_);
    status_ = DriverStatus::kOk;
    last_error_.clear();
  }
  failures_ = 0;
}

void DynamixelMotorDriver::SetTorqueErrorLocked(const std::string& message) {
  std::lock_guard<std::mutex> state(state_mutex_);
  last_torque_error_ = message;
}

std::string DynamixelMotorDriver::HoldHereLocked(int i) {
  // The servo goes to its Goal Position when the torque comes on, wherever it was turned to in the
  // meantime: make the goal where it stands first (with the torque still off).
  const std::uint8_t id = options_.joints[i].id;
  const std::string who = std::string(JointName(kJoints[i])) + " (servo " + std::to_string(id) +
                          " on " + bus_.LinkName() + ")";
  std::vector<std::uint8_t> d;
  const dxl::BusResult r = bus_.Read(id, kPresentPosition.address, 4, &d);
  if (!r.ok()) return who + ": reading its position before the torque goes on: " + r.message;
  const std::int64_t here = dxl::FromLittleEndian(d.data(), 4, true);
  const dxl::BusResult w = bus_.WriteValue(id, kGoalPosition.address, here, 4);
  if (!w.ok()) {
    const JointLimit lim = LimitOf(i);
    return who + ": stands at " + std::to_string(AngleOf(kJoints[i], here) * 180.0 / M_PI) +
           " deg, outside its limits " + std::to_string(lim.min_rad * 180.0 / M_PI) + " to " +
           std::to_string(lim.max_rad * 180.0 / M_PI) +
           " deg: turn it back by hand before the torque goes on (" + w.message + ")";
  }
  return "";
}

bool DynamixelMotorDriver::Reconnect() {
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    // The port may have gone and come back (a USB adapter replugged): a fresh descriptor.
    bus_.ReopenLink();
    Connect();
    return true;
  } catch (const std::exception& e) {
    FailLocked(DriverStatus::kDisconnected, e.what());
    return false;
  }
}

void DynamixelMotorDriver::FailLocked(DriverStatus status, const std::string& message) {
  std::lock_guard<std::mutex> state(state_mutex_);
  status_ = status;
  last_error_ = message;
}

void DynamixelMotorDriver::SetModeLocked(std::uint8_t mode) {
  if (mode_ == mode) return;
  for (std::uint8_t id : Ids()) {
    for (const auto& [address, value] : {std::pair<std::uint16_t, int>{kTorqueEnable.address, 0},
                                         {kOperatingMode.address, mode},
                                         {kTorqueEnable.address, 1}}) {
      const dxl::BusResult r = bus_.WriteValue(id, address, value, 1);
      if (!r.ok()) {
        FailLocked(DriverStatus::kFault,
                   "switching to " + std::string(mode == kVelocityMode ? "velocity" : "position") +
                       " mode: " + r.message + " (" + JointOf(id) + ")");
        return;
      }
    }
  }
  mode_ = mode;
  ++mode_switches_;
}

void DynamixelMotorDriver::CommandPosition(const JointState& target) {
  THROW_CHECK_MSG(target.AllFinite(), "position command with a non-finite value");
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_ == DriverStatus::kDisconnected || !torque_on_) return;
  SetModeLocked(kPositionMode);
  std::vector<std::vector<std::uint8_t>> data;
  for (int i = 0; i < kNumJoints; ++i) {
    const JointLimit lim = LimitOf(i);
    const double q = std::clamp(target[kJoints[i]], lim.min_rad, lim.max_rad);
    data.push_back(dxl::LittleEndian(TicksOf(kJoints[i], q), 4));
  }
  try {
    bus_.SyncWrite(kGoalPosition.address, Ids(), data);
  } catch (const LinkError& e) {
    FailLocked(DriverStatus::kDisconnected, e.what());
  }
}

void DynamixelMotorDriver::CommandVelocity(const JointRates& rates) {
  const Eigen::Vector4d v(rates.pan_rad_s, rates.tilt_rad_s, rates.left_vergence_rad_s,
                          rates.right_vergence_rad_s);
  THROW_CHECK_MSG(v.allFinite(), "velocity command with a non-finite value");
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_ == DriverStatus::kDisconnected || !torque_on_) return;
  SetModeLocked(kVelocityMode);
  std::vector<std::vector<std::uint8_t>> data;
  for (int i = 0; i < kNumJoints; ++i) {
    // In velocity mode the servos do not keep their position limits: stop at them here.
    const JointLimit lim = LimitOf(i);
    const double q = last_.position[kJoints[i]];
    double w = std::clamp(v(i), -options_.max_velocity_rad_s[i], options_.max_velocity_rad_s[i]);
    if ((q >= lim.max_rad && w > 0) || (q <= lim.min_rad && w < 0)) w = 0.0;
    data.push_back(
        dxl::LittleEndian(std::lround(options_.joints[i].direction * w / kRadPerSPerUnit), 4));
  }
  try {
    bus_.SyncWrite(kGoalVelocity.address, Ids(), data);
  } catch (const LinkError& e) {
    FailLocked(DriverStatus::kDisconnected, e.what());
  }
}

void DynamixelMotorDriver::Stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  // Tried whatever the status: the servos that still hear the bus stop (in velocity mode they
  // keep no position limits of their own).
  try {
    if (mode_ == kVelocityMode) {
      bus_.SyncWrite(kGoalVelocity.address, Ids(),
                     std::vector<std::vector<std::uint8_t>>(kNumJoints, dxl::LittleEndian(0, 4)));
    } else {
      std::vector<std::vector<std::uint8_t>> data;
      for (int i = 0; i < kNumJoints; ++i)
        data.push_back(dxl::LittleEndian(TicksOf(kJoints[i], last_.position[kJoints[i]]), 4));
      bus_.SyncWrite(kGoalPosition.address, Ids(), data);
    }
  } catch (const LinkError& e) {
    FailLocked(DriverStatus::kDisconnected, e.what());
  }
}

EncoderReading DynamixelMotorDriver::Read() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_ == DriverStatus::kDisconnected && failures_ >= options_.failures_to_disconnect)
    return last_;
  std::map<std::uint8_t, std::vector<std::uint8_t>> data;
  const double t0 = clock_->NowSeconds();
  dxl::BusResult r;
  try {
    // Present velocity (128, 4 bytes) and present position (132, 4 bytes) in one sync read.
    r = bus_.SyncRead(kPresentVelocity.address, 8, Ids(), &data);
  } catch (const LinkError& e) {
    failures_ = options_.failures_to_disconnect;
    FailLocked(DriverStatus::kDisconnected, e.what());
    return last_;
  }
  const double t1 = clock_->NowSeconds();
  EncoderReading reading = last_;
  reading.t_s = 0.5 * (t0 + t1);
  bool complete = true;
  for (int i = 0; i < kNumJoints; ++i) {
    const auto it = data.find(options_.joints[i].id);
    if (it == data.end()) {
      complete = false;
      continue;
    }
    const double w = dxl::FromLittleEndian(it->second.data(), 4, true) * kRadPerSPerUnit;
    reading.position[kJoints[i]] =
        AngleOf(kJoints[i], dxl::FromLittleEndian(it->second.data() + 4, 4, true));
    const double jw = options_.joints[i].direction * w;
    switch (i) {
      case 0:
        reading.velocity.pan_rad_s = jw;
        break;
      case 1:
        reading.velocity.tilt_rad_s = jw;
        break;
      case 2:
        reading.velocity.left_vergence_rad_s = jw;
        break;
      default:
        reading.velocity.right_vergence_rad_s = jw;
        break;
    }
  }
  if (!complete || !r.ok()) {
    ++failures_;
    if (failures_ >= options_.failures_to_disconnect)
      FailLocked(DriverStatus::kDisconnected, r.message + " (" + JointOf(r.id) + "; " +
                                                  std::to_string(failures_) +
                                                  " reads in a row failed)");
    return complete ? reading : last_;
  }
  failures_ = 0;
  last_ = reading;
  if (r.error & dxl::kAlertBit) {
    std::vector<std::uint8_t> hw;
    const dxl::BusResult e = bus_.Read(r.id, kHardwareErrorStatus.address, 1, &hw);
    FailLocked(DriverStatus::kFault,
               "servo " + std::to_string(r.id) + " (" + JointOf(r.id) + ") on " + bus_.LinkName() +
                   ": hardware error: " +
                   (e.ok() ? dxl::HardwareErrorText(hw[0]) : std::string("unreadable")) +
                   " (the servo turned its torque off)");
  } else if (status_ == DriverStatus::kDisconnected) {
    std::lock_guard<std::mutex> state(state_mutex_);
    status_ = DriverStatus::kOk;  // answering again after a passing failure
  }
  return reading;
}

DriverStatus DynamixelMotorDriver::Status() const {
  std::lock_guard<std::mutex> lock(state_mutex_);
  return status_;
}

std::string DynamixelMotorDriver::LastError() const {
  std::lock_guard<std::mutex> lock(state_mutex_);
  return last_error_.empty() ? last_torque_error_ : last_error_;
}

bool DynamixelMotorDriver::SetTorque(bool on) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_ == DriverStatus::kDisconnected) return false;
  try {
    if (on) {
      // Back on in position mode (with the torque still off, as the servos require), never in the
      // velocity mode left from before, each goal where the servo stands: no joint moves. One
      // joint turned beyond its limits by hand refuses the whole head (it stays limp).
      for (int i = 0; i < kNumJoints; ++i) {
        const std::uint8_t id = options_.joints[i].id;
        if (mode_ != kPositionMode) {
          const dxl::BusResult m = bus_.WriteValue(id, kOperatingMode.address, kPositionMode, 1);
          if (!m.ok()) {
            SetTorqueErrorLocked("torque on: position mode: " + m.message + " (" + JointOf(id) +
                                 ")");
            return false;
          }
        }
        const std::string hold = HoldHereLocked(i);
        if (!hold.empty()) {
          SetTorqueErrorLocked("torque on: " + hold);
          return false;
        }
      }
      mode_ = kPositionMode;
    }
    bool ok = true;
    for (std::uint8_t id : Ids()) {
      const dxl::BusResult r = bus_.WriteValue(id, kTorqueEnable.address, on ? 1 : 0, 1);
      if (!r.ok()) {
        FailLocked(DriverStatus::kFault, "torque " + std::string(on ? "on" : "off") + ": " +
                                             r.message + " (" + JointOf(id) + ")");
        ok = false;
      }
    }
    torque_on_ = on;
    SetTorqueErrorLocked("");
    return ok;
  } catch (const LinkError& e) {  // the adapter went away during the switch
    FailLocked(DriverStatus::kDisconnected, e.what());
    return false;
  }
}

dxl::BusCounters DynamixelMotorDriver::Counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return bus_.Counters();
}

}  // namespace ag
