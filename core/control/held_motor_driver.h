// A MotorDriver for a head without motors (fixed cameras, videos, replays): it reports a fixed
// joint state and accepts commands without moving, counting them. Thread-safe.
#pragma once

#include <atomic>
#include <cmath>
#include <mutex>

#include "core/control/motor_driver.h"
#include "core/util/check.h"

namespace ag {

class HeldMotorDriver : public MotorDriver {
 public:
  explicit HeldMotorDriver(const JointState& joints = JointState()) : joints_(joints) {}
  void CommandPosition(const JointState& target) override {
    THROW_CHECK_MSG(target.AllFinite(), "position command is not finite");
    ++commands_;
  }
  void CommandVelocity(const JointRates& r) override {
    THROW_CHECK_MSG(
        std::isfinite(r.pan_rad_s + r.tilt_rad_s + r.left_vergence_rad_s + r.right_vergence_rad_s),
        "velocity command is not finite");
    ++commands_;
  }
  void Stop() override {}
  EncoderReading Read() override {
    std::lock_guard<std::mutex> lock(mutex_);
    EncoderReading r;
    r.position = joints_;
    return r;
  }
  DriverStatus Status() const override { return DriverStatus::kOk; }
  long Commands() const { return commands_.load(); }

 private:
  std::mutex mutex_;
  JointState joints_;
  std::atomic<long> commands_{0};
};

}  // namespace ag
