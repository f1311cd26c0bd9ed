#include "core/util/clock.h"

#include <cmath>
#include <thread>

#include "core/util/check.h"

namespace ag {

RealTimeClock::RealTimeClock() : epoch_(std::chrono::steady_clock::now()) {}

double RealTimeClock::NowSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
}

void RealTimeClock::SleepUntil(double t_s) {
  const auto deadline = epoch_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                     std::chrono::duration<double>(t_s));
  std::this_thread::sleep_until(deadline);
}

VirtualClock::VirtualClock(double start_s) : now_ns_(ToNs(start_s)) {}

std::int64_t VirtualClock::ToNs(double t_s) {
  THROW_CHECK_MSG(std::isfinite(t_s), "virtual clock time must be finite, got " << t_s);
  return static_cast<std::int64_t>(std::llround(t_s * 1e9));
}

double VirtualClock::NowSeconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<double>(now_ns_) * 1e-9;
}

void VirtualClock::SleepUntil(double t_s) {
  const std::int64_t target = ToNs(t_s);
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [&] { return now_ns_ >= target || interrupted_; });
}

void VirtualClock::Advance(double dt_s) {
  THROW_CHECK_MSG(dt_s >= 0.0, "virtual clock cannot step backwards (dt = " << dt_s << " s)");
  const std::int64_t dt = ToNs(dt_s);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    now_ns_ += dt;
  }
  cv_.notify_all();
}

void VirtualClock::AdvanceTo(double t_s) {
  const std::int64_t target = ToNs(t_s);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (target > now_ns_) now_ns_ = target;
  }
  cv_.notify_all();
}

void VirtualClock::Interrupt() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    interrupted_ = true;
  }
  cv_.notify_all();
}

}  // namespace ag
