// The kinematic part of `activegaze-cli calibrate --scenario`: the simulated head moves through
// the kinematic joint plan at the scenario's kinematic stations, the hand-eye calibration fits the
// head geometry, views left out check it, and the report gets `hand_eye` (and the errors against
// the truth). Not thread-safe (drives the capture).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/calibration/procedure.h"
#include "core/sim/sim_calibration_capture.h"

namespace ag::cli {

// Returns the calibrated geometry, or nullopt with the reason in `problems`. `cameras`: the left
// and right calibrated camera models (the views are taken at their widest zoom).
std::optional<HeadGeometry> CalibrateKinematics(sim::SimCalibrationCapture& capture,
                                                const std::vector<int>& stations,
                                                const calib::BoardSpec& spec,
                                                const std::array<ZoomCameraModel, 2>& cameras,
                                                double max_rms_px, nlohmann::json* report,
                                                std::vector<std::string>* problems);

}  // namespace ag::cli
