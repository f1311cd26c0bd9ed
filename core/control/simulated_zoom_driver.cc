#include <algorithm>
#include <cmath>

#include "core/control/simulated_motor_driver.h"
#include "core/util/check.h"

namespace ag {

SimulatedZoomDriver::SimulatedZoomDriver(double zoom_min, double zoom_max, Clock* clock,
                                         double initial, double rate)
    : zoom_min_(zoom_min), zoom_max_(zoom_max), rate_(rate), clock_(clock) {
  THROW_CHECK_MSG(clock_ != nullptr, "the zoom driver needs a clock");
  THROW_CHECK_MSG(zoom_min > 0 && zoom_max >= zoom_min && rate > 0, "invalid zoom range or rate");
  THROW_CHECK_MSG(std::isfinite(initial), "initial zoom is not finite");
  t_s_ = clock_->NowSeconds();
  zoom_ = target_ = std::clamp(initial, zoom_min_, zoom_max_);
}

void SimulatedZoomDriver::CommandZoom(double zoom) {
  THROW_CHECK_MSG(std::isfinite(zoom), "zoom command is not finite; the zoom holds");
  std::lock_guard<std::mutex> lock(mutex_);
  AdvanceLocked(clock_->NowSeconds());
  target_ = std::clamp(zoom, zoom_min_, zoom_max_);
}

ZoomReading SimulatedZoomDriver::Read() {
  std::lock_guard<std::mutex> lock(mutex_);
  AdvanceLocked(clock_->NowSeconds());
  return {t_s_, zoom_};
}

void SimulatedZoomDriver::AdvanceLocked(double t) {
  if (t <= t_s_) return;
  const double step = rate_ * (t - t_s_);
  zoom_ = zoom_ < target_ ? std::min(target_, zoom_ + step) : std::max(target_, zoom_ - step);
  t_s_ = t;
}

}  // namespace ag
