// The fastest speed from which steps of constant deceleration `a` (explicit Euler, step dt) stop
// within distance d: v = n a dt with n (n + 1) a dt^2 / 2 <= d. Shared by the simulated motors and
// the head controller so both profiles stop exactly where they aim.
#pragma once

#include <algorithm>
#include <cmath>

namespace ag {

inline double BrakingSpeed(double d, double a, double dt) {
  return a * dt * (-0.5 + std::sqrt(0.25 + 2.0 * std::max(0.0, d) / (a * dt * dt)));
}

}  // namespace ag
