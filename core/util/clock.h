// Clocks. Every component takes time from a Clock so that the same code runs in real time and in
// the deterministic stepped mode (a VirtualClock advanced by the engine, as fast as the CPU
// allows). Times are seconds as double, counted from the clock's own epoch (its construction for
// the real clock, zero for the virtual clock); internally nanoseconds so stepping never drifts.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace ag {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual double NowSeconds() const = 0;
  // Blocks until NowSeconds() >= t_s (returns at once if already there).
  virtual void SleepUntil(double t_s) = 0;
};

// Monotonic wall clock (std::chrono::steady_clock). Thread-safe.
class RealTimeClock : public Clock {
 public:
  RealTimeClock();
  double NowSeconds() const override;
  void SleepUntil(double t_s) override;

 private:
  std::chrono::steady_clock::time_point epoch_;
};

// Stepped virtual clock: time only moves when Advance/AdvanceTo is called. SleepUntil blocks until
// another thread advances the clock far enough, or Interrupt() is called. Thread-safe.
class VirtualClock : public Clock {
 public:
  explicit VirtualClock(double start_s = 0.0);
  double NowSeconds() const override;
  void SleepUntil(double t_s) override;

  void Advance(double dt_s);
  // Moves time forward to t_s; a time in the past is ignored (virtual time never runs backwards).
  void AdvanceTo(double t_s);
  // Wakes all sleepers (used at shutdown); later SleepUntil calls return at once.
  void Interrupt();

 private:
  static std::int64_t ToNs(double t_s);
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::int64_t now_ns_ = 0;
  bool interrupted_ = false;
};

}  // namespace ag
