// The kinematic part of `activegaze-cli calibrate`: views of a still board at known joint
// readings, from the simulated head (which moves through the kinematic joint plan at the
// scenario's kinematic stations) or from a folder (DIR/joints.csv with DIR/left and DIR/right,
// core/calibration/joint_readings.h); the hand-eye fit; views left out of it to check it; the
// report's `hand_eye` (and, on the simulator, the errors against the true head). Not thread-safe.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/calibration/procedure.h"
#include "core/sim/sim_calibration_capture.h"

namespace ag::cli {

// Views for the fit, and stereo pairs left out of it (every fifth joint state of each station),
// with the views rejected on the way.
struct KinematicSet : calib::KinematicSet {
  nlohmann::json rejected = nlohmann::json::array();
};

// The head (simulated or live) at `zoom` through calib::KinematicJointPlan at each station, then
// through calib::KinematicCheckJoints at each of `check_zooms`; every frame goes to `sink` too
// (when set).
KinematicSet CaptureKinematicSet(calib::CalibrationCapture& capture,
                                 const std::vector<int>& stations, const calib::BoardSpec& spec,
                                 double zoom, const std::vector<double>& check_zooms,
                                 const calib::FrameSink& sink, std::vector<std::string>* problems);

// The files a folder's kinematic views are read from (DIR/joints.csv and the images it names).
// Throws std::invalid_argument on a malformed joints.csv.
std::vector<std::string> KinematicInputs(const std::string& dir);
// Reads and detects them; an unreadable image or a board not found costs that joint state only.
// Views whose row gives a zoom more than 1 % from `zoom` (the fit's) check the fit at theirs.
KinematicSet LoadKinematicSet(const std::string& dir, const calib::BoardSpec& spec, double zoom);

// The hand-eye fit at `zoom` (each camera's intrinsics from its model there) and its checks,
// those at other zooms included, into report["hand_eye"]; nullopt with the reason in `problems`.
std::optional<HeadGeometry> FitKinematics(const KinematicSet& set,
                                          const std::array<const ZoomCameraModel*, 2>& models,
                                          double zoom, double max_rms_px, nlohmann::json* report,
                                          std::vector<std::string>* problems);

// hand_eye_rotation_error_deg, hand_eye_translation_error_m, hand_eye_baseline_error_m and
// truth.head.
void ReportKinematicTruth(const HeadGeometry& got, const HeadGeometry& truth,
                          nlohmann::json* report);

}  // namespace ag::cli
