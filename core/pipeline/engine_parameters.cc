#include "core/pipeline/engine_parameters.h"

#include <cmath>
#include <sstream>

#include "core/util/check.h"

namespace ag {

const std::vector<ParameterDescriptor>& EngineParameters() {
  static const std::vector<ParameterDescriptor> kAll = {
      {"behaviour.steady.window_s", AG_TR_NOOP("Parameters", "Steady gaze"),
       AG_TR_NOOP("Parameters", "Window t0"), "s", 0.5, 10.0, 2,
       [](EngineOptions& o) -> double& { return o.behaviour.steady.window_s; }},
      {"behaviour.steady.yaw_threshold_deg", AG_TR_NOOP("Parameters", "Steady gaze"),
       AG_TR_NOOP("Parameters", "Yaw threshold"), "deg", 0.5, 30.0, 1,
       [](EngineOptions& o) -> double& { return o.behaviour.steady.yaw_threshold_deg; }},
      {"behaviour.steady.pitch_threshold_deg", AG_TR_NOOP("Parameters", "Steady gaze"),
       AG_TR_NOOP("Parameters", "Pitch threshold"), "deg", 0.5, 30.0, 1,
       [](EngineOptions& o) -> double& { return o.behaviour.steady.pitch_threshold_deg; }},
      {"behaviour.zdf.fovea_radius_px", AG_TR_NOOP("Parameters", "Zero-disparity filter"),
       AG_TR_NOOP("Parameters", "Fovea radius at 320 px"), "px", 10.0, 160.0, 0,
       [](EngineOptions& o) -> double& { return o.behaviour.zdf.fovea_radius_px; }},
      {"behaviour.line_start_m", AG_TR_NOOP("Parameters", "Search"),
       AG_TR_NOOP("Parameters", "Stepping search from"), "m", 0.05, 2.0, 3,
       [](EngineOptions& o) -> double& { return o.behaviour.line_start_m; }},
      {"behaviour.line_end_m", AG_TR_NOOP("Parameters", "Search"),
       AG_TR_NOOP("Parameters", "Stepping search to"), "m", 0.1, 3.0, 3,
       [](EngineOptions& o) -> double& { return o.behaviour.line_end_m; }},
      {"behaviour.line_step_m", AG_TR_NOOP("Parameters", "Search"),
       AG_TR_NOOP("Parameters", "Step along the line"), "m", 0.001, 0.1, 4,
       [](EngineOptions& o) -> double& { return o.behaviour.line_step_m; }},
      {"behaviour.fast_line_start_m", AG_TR_NOOP("Parameters", "Search"),
       AG_TR_NOOP("Parameters", "Fast search from"), "m", 0.05, 2.0, 3,
       [](EngineOptions& o) -> double& { return o.behaviour.fast_line_start_m; }},
      {"behaviour.fast_line_end_m", AG_TR_NOOP("Parameters", "Search"),
       AG_TR_NOOP("Parameters", "Fast search to"), "m", 0.1, 3.0, 3,
       [](EngineOptions& o) -> double& { return o.behaviour.fast_line_end_m; }},
      {"behaviour.show_s", AG_TR_NOOP("Parameters", "Search"),
       AG_TR_NOOP("Parameters", "Show the object for"), "s", 0.0, 30.0, 1,
       [](EngineOptions& o) -> double& { return o.behaviour.show_s; }},
      {"behaviour.repeat_search_deg", AG_TR_NOOP("Parameters", "Search"),
       AG_TR_NOOP("Parameters", "Same fixation within"), "deg", 0.0, 45.0, 1,
       [](EngineOptions& o) -> double& { return o.behaviour.repeat_search_deg; }},
      {"behaviour.settle_timeout_s", AG_TR_NOOP("Parameters", "Search"),
       AG_TR_NOOP("Parameters", "Settle timeout"), "s", 0.1, 10.0, 2,
       [](EngineOptions& o) -> double& { return o.behaviour.settle_timeout_s; }},
      {"behaviour.attention_hold_s", AG_TR_NOOP("Parameters", "Attention"),
       AG_TR_NOOP("Parameters", "Attention after"), "s", 0.0, 5.0, 2,
       [](EngineOptions& o) -> double& { return o.behaviour.attention_hold_s; }},
      {"behaviour.lost_hold_s", AG_TR_NOOP("Parameters", "Attention"),
       AG_TR_NOOP("Parameters", "Person lost after"), "s", 0.1, 10.0, 2,
       [](EngineOptions& o) -> double& { return o.behaviour.lost_hold_s; }},
      {"behaviour.person.attention.filter.noise_px", AG_TR_NOOP("Parameters", "Attention"),
       AG_TR_NOOP("Parameters", "Particle noise w at 320 px"), "px", 0.0, 80.0, 1,
       [](EngineOptions& o) -> double& { return o.behaviour.person.attention.filter.noise_px; }},
      {"behaviour.person.attention.filter.presence_threshold",
       AG_TR_NOOP("Parameters", "Attention"), AG_TR_NOOP("Parameters", "Presence threshold p_o"),
       "", 0.01, 0.99, 3,
       [](EngineOptions& o) -> double& {
         return o.behaviour.person.attention.filter.presence_threshold;
       }},
      {"behaviour.person.keep_threshold", AG_TR_NOOP("Parameters", "Attention"),
       AG_TR_NOOP("Parameters", "Keep tracking down to p_o"), "", 0.01, 0.99, 3,
       [](EngineOptions& o) -> double& { return o.behaviour.person.keep_threshold; }},
      {"behaviour.person.attention.background_skin_min", AG_TR_NOOP("Parameters", "Attention"),
       AG_TR_NOOP("Parameters", "Still skin is background from p_s"), "", 0.0, 1.0, 2,
       [](EngineOptions& o) -> double& {
         return o.behaviour.person.attention.background_skin_min;
       }},
      {"behaviour.person.attention.k_v", AG_TR_NOOP("Parameters", "Attention"),
       AG_TR_NOOP("Parameters", "Ego-motion gain k_v"), "", 0.0, 2.0, 2,
       [](EngineOptions& o) -> double& { return o.behaviour.person.attention.k_v; }},
      {"behaviour.person.gain_per_s", AG_TR_NOOP("Parameters", "Attention"),
       AG_TR_NOOP("Parameters", "Pan/tilt gain"), "1/s", 0.1, 30.0, 2,
       [](EngineOptions& o) -> double& { return o.behaviour.person.gain_per_s; }},
      {"behaviour.person.lead_s", AG_TR_NOOP("Parameters", "Attention"),
       AG_TR_NOOP("Parameters", "Aim ahead by"), "s", 0.0, 0.5, 3,
       [](EngineOptions& o) -> double& { return o.behaviour.person.lead_s; }},
      {"behaviour.person.kalman.sigma_v", AG_TR_NOOP("Parameters", "Attention"),
       AG_TR_NOOP("Parameters", "Kalman process noise"), "m²/s⁴", 0.01, 1000.0, 2,
       [](EngineOptions& o) -> double& { return o.behaviour.person.kalman.sigma_v; }},
      {"control.watchdog_s", AG_TR_NOOP("Parameters", "Control"),
       AG_TR_NOOP("Parameters", "Watchdog"), "s", 0.05, 2.0, 2,
       [](EngineOptions& o) -> double& { return o.control.watchdog_s; }},
      {"safety.limit_margin_rad", AG_TR_NOOP("Parameters", "Control"),
       AG_TR_NOOP("Parameters", "Joint limit margin"), "rad", 0.0, 0.2, 4,
       [](EngineOptions& o) -> double& { return o.safety.limit_margin_rad; }},
  };
  return kAll;
}

const ParameterDescriptor* FindEngineParameter(const std::string& key) {
  for (const auto& d : EngineParameters())
    if (key == d.key) return &d;
  return nullptr;
}

bool SetEngineParameter(EngineOptions* options, const std::string& key, double value,
                        std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = key + ": " + why;
    return false;
  };
  const ParameterDescriptor* d = FindEngineParameter(key);
  if (!d) return fail("unknown parameter");
  if (!std::isfinite(value)) return fail("not a number");
  if (value < d->min || value > d->max) {
    std::ostringstream why;
    why << value << " is outside " << d->min << " .. " << d->max << " " << d->unit;
    return fail(why.str());
  }
  EngineOptions trial = *options;
  d->field(trial) = value;
  if (!trial.Check()) return fail("inconsistent with the other parameters");
  *options = trial;
  return true;
}

double GetEngineParameter(const EngineOptions& options, const std::string& key) {
  const ParameterDescriptor* d = FindEngineParameter(key);
  THROW_CHECK_MSG(d != nullptr, "unknown parameter " << key);
  EngineOptions copy = options;
  return d->field(copy);
}

}  // namespace ag
