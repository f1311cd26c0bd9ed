#include "core/dynamixel/servo_emulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/control/braking.h"
#include "core/util/check.h"

namespace ag::dxl {

using namespace x_series;

namespace {

constexpr double kStepS = 0.001;

bool ReadOnly(std::uint16_t a) { return a < 7 || a == 70 || (a >= 122 && a < kTableSize); }

// The items whose bytes must be written together (a partial write is a data length error).
constexpr Item kWholeItems[] = {kHomingOffset,     kVelocityLimit, kMaxPositionLimit,
                                kMinPositionLimit, kGoalVelocity,  kProfileAcceleration,
                                kProfileVelocity,  kGoalPosition};

}  // namespace

ServoEmulator::ServoEmulator(const std::vector<std::uint8_t>& ids, Clock* clock,
                             const ServoPhysics& physics)
    : clock_(clock), physics_(physics), t_s_(clock->NowSeconds()), rng_(1) {
  THROW_CHECK_MSG(!ids.empty(), "servo emulator: no IDs");
  for (std::uint8_t id : ids) {
    THROW_CHECK_MSG(id < kBroadcastId, "servo emulator: ID " << int(id) << " out of 0-252");
    THROW_CHECK_MSG(!servos_.count(id), "servo emulator: ID " << int(id) << " given twice");
    Servo& s = servos_[id];
    Set(&s, kModelNumber, physics.model_number);
    Set(&s, kFirmwareVersion, physics.firmware);
    Set(&s, kId, id);
    Set(&s, kBaudRate, 3);  // 1 Mbps
    Set(&s, kReturnDelayTime, 250);
    Set(&s, kOperatingMode, kPositionMode);
    Set(&s, kVelocityLimit, 200);
    Set(&s, kMaxPositionLimit, 4095);
    Set(&s, kMinPositionLimit, 0);
    Set(&s, kStatusReturnLevel, 2);
    Set(&s, kGoalPosition, kCentreTick);
  }
}

ServoEmulator::~ServoEmulator() { Stop(); }

std::int64_t ServoEmulator::Get(const Servo& s, const Item& item) const {
  return FromLittleEndian(s.table.data() + item.address, item.bytes, item.is_signed);
}

void ServoEmulator::Set(Servo* s, const Item& item, std::int64_t value) {
  const auto bytes = LittleEndian(value, item.bytes);
  std::copy(bytes.begin(), bytes.end(), s->table.begin() + item.address);
}

void ServoEmulator::SetFaults(const EmulatorFaults& faults) {
  std::lock_guard<std::mutex> lock(mutex_);
  faults_ = faults;
  rng_.seed(faults.seed);
  ApplyOverloadsLocked();
}

void ServoEmulator::ApplyOverloadsLocked() {
  for (std::uint8_t id : faults_.overload_ids) {
    auto it = servos_.find(id);
    if (it == servos_.end()) continue;
    Set(&it->second, kHardwareErrorStatus, Get(it->second, kHardwareErrorStatus) | kOverloadBit);
    Set(&it->second, kTorqueEnable, 0);
  }
}

ServoTruth ServoEmulator::Truth(std::uint8_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  AdvanceLocked(clock_->NowSeconds());
  const auto it = servos_.find(id);
  THROW_CHECK_MSG(it != servos_.end(), "servo emulator: no servo " << int(id));
  return {it->second.q, it->second.v, Get(it->second, kTorqueEnable) != 0};
}

void ServoEmulator::Place(std::uint8_t id, double position_rad) {
  std::lock_guard<std::mutex> lock(mutex_);
  AdvanceLocked(clock_->NowSeconds());
  auto it = servos_.find(id);
  THROW_CHECK_MSG(it != servos_.end(), "servo emulator: no servo " << int(id));
  it->second.q = position_rad;
  it->second.v = 0.0;
  Set(&it->second, kGoalPosition,
      std::lround(position_rad / kRadPerTick) + kCentreTick + Get(it->second, kHomingOffset));
}

void ServoEmulator::MoveByHand(std::uint8_t id, double position_rad) {
  std::lock_guard<std::mutex> lock(mutex_);
  AdvanceLocked(clock_->NowSeconds());
  auto it = servos_.find(id);
  THROW_CHECK_MSG(it != servos_.end(), "servo emulator: no servo " << int(id));
  THROW_CHECK_MSG(Get(it->second, kTorqueEnable) == 0,
                  "servo emulator: servo " << int(id) << " holds its position (torque on)");
  it->second.q = position_rad;
  it->second.v = 0.0;
}

void ServoEmulator::AdvanceLocked(double t_s) {
  while (t_s_ + kStepS <= t_s + 1e-12) {
    for (auto& [id, s] : servos_) StepLocked(&s, kStepS);
    t_s_ += kStepS;
  }
  for (auto& [id, s] : servos_) {
    const std::int64_t ticks = std::lround(s.q / kRadPerTick) + kCentreTick;
    Set(&s, kPresentPosition, ticks + Get(s, kHomingOffset));
    Set(&s, kPresentVelocity, std::lround(s.v / kRadPerSPerUnit));
    Set(&s, kMoving, std::abs(s.v) > 0.02 ? 1 : 0);
    Set(&s, kPresentCurrent, std::lround((0.02 + 0.01 * std::abs(s.v)) / kAmpPerUnit));
  }
}

void ServoEmulator::StepLocked(Servo* s, double dt) {
  if (Get(*s, kTorqueEnable) == 0) {
    s->v = 0.0;  // free-running with no load: it stops where it is
    return;
  }
  const std::int64_t pa = Get(*s, kProfileAcceleration);
  const double a = pa > 0 ? std::min(physics_.max_acceleration_rad_s2, pa * kRadPerS2PerUnit)
                          : physics_.max_acceleration_rad_s2;
  const double limit =
      std::min(physics_.max_velocity_rad_s, Get(*s, kVelocityLimit) * kRadPerSPerUnit);
  double v_want = 0.0;
  if (Get(*s, kOperatingMode) == kVelocityMode) {
    v_want = std::clamp(Get(*s, kGoalVelocity) * kRadPerSPerUnit, -limit, limit);
  } else {
    const std::int64_t pv = Get(*s, kProfileVelocity);
    const double vmax = pv > 0 ? std::min(limit, pv * kRadPerSPerUnit) : limit;
    const double goal =
        (Get(*s, kGoalPosition) - Get(*s, kHomingOffset) - kCentreTick) * kRadPerTick;
    const double e = goal - s->q;
    if (std::abs(e) < 1e-9 && std::abs(s->v) < a * dt) {
      s->q = goal;
      s->v = 0.0;
      return;
    }
    v_want = std::copysign(std::min(vmax, BrakingSpeed(std::abs(e), a, dt)), e);
  }
  s->v += std::clamp(v_want - s->v, -a * dt, a * dt);
  s->q += s->v * dt;
}

std::uint8_t ServoEmulator::ErrorByte(const Servo& s, std::uint8_t error) const {
  return static_cast<std::uint8_t>(error | (Get(s, kHardwareErrorStatus) ? kAlertBit : 0));
}

bool ServoEmulator::Silent(std::uint8_t id) const {
  return std::find(faults_.silent_ids.begin(), faults_.silent_ids.end(), id) !=
         faults_.silent_ids.end();
}

std::optional<Packet> ServoEmulator::WriteLocked(std::uint8_t id, Servo* s, std::uint16_t address,
                                                 const std::vector<std::uint8_t>& data,
                                                 bool reply) {
  auto status = [&](StatusError e) -> std::optional<Packet> {
    if (!reply) return std::nullopt;
    return StatusPacket(id, ErrorByte(*s, static_cast<std::uint8_t>(e)), {});
  };
  const std::size_t end = address + data.size();
  if (data.empty() || end > kTableSize) return status(StatusError::kDataLengthError);
  for (std::size_t a = address; a < end; ++a)
    if (ReadOnly(static_cast<std::uint16_t>(a))) return status(StatusError::kAccessError);
  if (address < kEepromEnd && Get(*s, kTorqueEnable) != 0) return status(StatusError::kAccessError);
  for (const Item& item : kWholeItems) {
    const std::size_t lo = item.address, hi = item.address + item.bytes;
    const bool overlaps = address < hi && end > lo;
    if (overlaps && (address > lo || end < hi)) return status(StatusError::kDataLengthError);
  }
  Servo next = *s;
  std::copy(data.begin(), data.end(), next.table.begin() + address);
  const std::int64_t mode = Get(next, kOperatingMode);
  if (mode != 0 && mode != 1 && mode != 3 && mode != 4 && mode != 5 && mode != 16)
    return status(StatusError::kDataRangeError);
  const std::int64_t vlimit = Get(next, kVelocityLimit);
  if (vlimit < 0 || vlimit > 1023) return status(StatusError::kDataRangeError);  // 0-1023 units
  const std::int64_t torque = Get(next, kTorqueEnable);
  if (torque > 1) return status(StatusError::kDataRangeError);
  const auto touches = [&](const Item& i) {
    return address < i.address + i.bytes && end > i.address;
  };
  if (touches(kGoalPosition)) {
    const std::int64_t goal = Get(next, kGoalPosition);
    if (mode == kPositionMode &&
        (goal > Get(next, kMaxPositionLimit) || goal < Get(next, kMinPositionLimit)))
      return status(StatusError::kDataLimitError);
  }
  if (touches(kGoalVelocity) && std::abs(Get(next, kGoalVelocity)) > Get(next, kVelocityLimit))
    return status(StatusError::kDataLimitError);
  if (torque == 1 && Get(*s, kTorqueEnable) == 0) {
    if (Get(next, kHardwareErrorStatus) != 0) return status(StatusError::kResultFail);
    // Enabling the torque keeps the goal: a servo turned by hand while limp goes back to its old
    // goal, as X-series servos do (pollen-robotics/reachy_mini#1136); a driver writes the goal
    // first.
  }
  *s = next;
  return status(StatusError::kNone);
}

std::vector<Packet> ServoEmulator::ProcessLocked(const Packet& p) {
  std::vector<Packet> out;
  if (p.IsStatus()) return out;  // another device's reply
  const bool broadcast = p.id == kBroadcastId;
  if (!broadcast && !servos_.count(p.id)) return out;
  const auto u16 = [&](std::size_t i) {
    return static_cast<std::uint16_t>(p.params[i] | (p.params[i + 1] << 8));
  };
  const auto answers = [&](std::uint8_t id, int level_needed) {
    return !Silent(id) && Get(servos_.at(id), kStatusReturnLevel) >= level_needed;
  };
  switch (static_cast<Instruction>(p.instruction)) {
    case Instruction::kPing:
      for (auto& [id, s] : servos_) {
        if ((broadcast || id == p.id) && !Silent(id))
          out.push_back(StatusPacket(
              id, ErrorByte(s, 0),
              {static_cast<std::uint8_t>(physics_.model_number & 0xFF),
               static_cast<std::uint8_t>(physics_.model_number >> 8), physics_.firmware}));
      }
      return out;
    case Instruction::kRead: {
      if (broadcast) return out;
      Servo& s = servos_.at(p.id);
      if (!answers(p.id, 1)) return out;
      if (p.params.size() != 4) {
        out.push_back(StatusPacket(p.id, ErrorByte(s, 5), {}));
        return out;
      }
      const std::uint16_t a = u16(0), n = u16(2);
      if (a + n > kTableSize || n == 0) {
        out.push_back(StatusPacket(p.id, ErrorByte(s, 4), {}));
        return out;
      }
      out.push_back(
          StatusPacket(p.id, ErrorByte(s, 0), {s.table.begin() + a, s.table.begin() + a + n}));
      return out;
    }
    case Instruction::kWrite: {
      if (p.params.size() < 3) {
        if (!broadcast && answers(p.id, 2))
          out.push_back(StatusPacket(p.id, ErrorByte(servos_.at(p.id), 5), {}));
        return out;
      }
      const std::vector<std::uint8_t> data(p.params.begin() + 2, p.params.end());
      for (auto& [id, s] : servos_) {
        if (!broadcast && id != p.id) continue;
        auto r = WriteLocked(id, &s, u16(0), data, !broadcast && answers(id, 2));
        if (r) out.push_back(*r);
      }
      return out;
    }
    case Instruction::kSyncRead: {
      if (!broadcast || p.params.size() < 5) return out;
      const std::uint16_t a = u16(0), n = u16(2);
      for (std::size_t i = 4; i < p.params.size(); ++i) {
        const std::uint8_t id = p.params[i];
        if (!servos_.count(id) || !answers(id, 1)) continue;
        Servo& s = servos_.at(id);
        if (a + n > kTableSize || n == 0)
          out.push_back(StatusPacket(id, ErrorByte(s, 4), {}));
        else
          out.push_back(
              StatusPacket(id, ErrorByte(s, 0), {s.table.begin() + a, s.table.begin() + a + n}));
      }
      return out;
    }
    case Instruction::kSyncWrite: {
      if (!broadcast || p.params.size() < 4) return out;
      const std::uint16_t a = u16(0), n = u16(2);
      if (n == 0) return out;
      for (std::size_t i = 4; i + n + 1 <= p.params.size(); i += n + 1) {
        const std::uint8_t id = p.params[i];
        if (!servos_.count(id)) continue;
        WriteLocked(id, &servos_.at(id), a,
                    {p.params.begin() + i + 1, p.params.begin() + i + 1 + n}, false);
      }
      return out;
    }
    case Instruction::kReboot: {
      if (broadcast) return out;
      Servo& s = servos_.at(p.id);
      if (answers(p.id, 2)) out.push_back(StatusPacket(p.id, ErrorByte(s, 0), {}));
      Set(&s, kHardwareErrorStatus, 0);
      Set(&s, kTorqueEnable, 0);
      faults_.overload_ids.erase(
          std::remove(faults_.overload_ids.begin(), faults_.overload_ids.end(), p.id),
          faults_.overload_ids.end());
      return out;
    }
    default:
      if (!broadcast && answers(p.id, 2))
        out.push_back(StatusPacket(p.id, ErrorByte(servos_.at(p.id), 2), {}));
      return out;
  }
}

std::vector<std::uint8_t> ServoEmulator::Garble(const std::vector<std::uint8_t>& bytes) {
  if (faults_.drop_byte_probability <= 0 && faults_.corrupt_byte_probability <= 0) return bytes;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::uint8_t> out;
  for (std::uint8_t b : bytes) {
    if (u(rng_) < faults_.drop_byte_probability) continue;
    if (u(rng_) < faults_.corrupt_byte_probability)
      b ^= static_cast<std::uint8_t>(1 << (rng_() % 8));
    out.push_back(b);
  }
  return out;
}

std::vector<std::uint8_t> ServoEmulator::Handle(const std::vector<std::uint8_t>& bytes) {
  Decoder decoder;
  decoder.Feed(bytes.data(), bytes.size());
  std::vector<std::uint8_t> reply;
  std::lock_guard<std::mutex> lock(mutex_);
  AdvanceLocked(clock_->NowSeconds());
  while (auto p = decoder.Next()) {
    ++packets_;
    for (const Packet& r : ProcessLocked(*p)) {
      const auto b = Garble(Encode(r));
      reply.insert(reply.end(), b.begin(), b.end());
    }
  }
  return reply;
}

void ServoEmulator::Start(ByteLink* link) {
  THROW_CHECK_MSG(!thread_.joinable(), "servo emulator already serving");
  stop_ = false;
  serving_ = true;
  thread_ = std::thread([this, link] { ServeLoop(link); });
}

void ServoEmulator::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  serving_ = false;
}

void ServoEmulator::ServeLoop(ByteLink* link) {
  Decoder decoder;
  std::uint8_t buf[512];
  try {
    while (!stop_) {
      const std::size_t n = link->Read(buf, sizeof buf, 0.02);
      if (n == 0) continue;
      decoder.Feed(buf, n);
      std::vector<std::pair<std::vector<std::uint8_t>, double>> replies;  // bytes, late by (s)
      while (auto p = decoder.Next()) {
        std::vector<std::uint8_t> reply;
        std::lock_guard<std::mutex> lock(mutex_);
        AdvanceLocked(clock_->NowSeconds());
        ++packets_;
        for (const Packet& r : ProcessLocked(*p)) {
          const auto b = Garble(Encode(r));
          reply.insert(reply.end(), b.begin(), b.end());
        }
        if (!reply.empty()) replies.emplace_back(std::move(reply), faults_.late_reply_s);
      }
      // Handled before any reply goes out: a late reply keeps the driver's reader waiting, as a
      // slow servo would, never the writer (EmulatorPacedLink waits here).
      {
        std::lock_guard<std::mutex> lock(handled_mutex_);
        bytes_handled_ += n;
      }
      handled_cv_.notify_all();
      for (const auto& [reply, late_s] : replies) {
        if (late_s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(late_s));
        link->Write(reply);
      }
    }
  } catch (const LinkError&) {
    // The port went away: nothing left to serve.
  }
  {
    std::lock_guard<std::mutex> lock(handled_mutex_);
    serving_ = false;
  }
  handled_cv_.notify_all();
}

std::uint64_t ServoEmulator::BytesHandled() const {
  std::lock_guard<std::mutex> lock(handled_mutex_);
  return bytes_handled_;
}

bool ServoEmulator::WaitHandled(std::uint64_t bytes, double timeout_s) const {
  std::unique_lock<std::mutex> lock(handled_mutex_);
  handled_cv_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                       [&] { return bytes_handled_ >= bytes || !serving_; });
  return bytes_handled_ >= bytes;
}

}  // namespace ag::dxl
