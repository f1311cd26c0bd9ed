// A run that a front end (the GUI, the CLI) drives: an engine with its camera source, motors, gaze
// source and clock, assembled. Two kinds:
//  - stepped (the simulator, a recording): Advance() runs the engine on its virtual clock by any
//    amount, so a front end can play it paced to the wall clock, pause it, or single-step it, with
//    the same results as one uninterrupted run;
//  - live (cameras): StartLive()/StopLive() run the engine's threaded real-time workers.
// Not thread-safe: one thread drives a session; the engine's snapshots are safe to read anywhere.
#pragma once

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/head_kinematics.h"
#include "core/geometry/stereo_zoom_camera.h"
#include "core/pipeline/engine.h"

namespace ag {
namespace sim {
class World;
}

// Attention's skin chart when none is set: the shipped one beside the face photo's folder
// (resources/skin/ beside resources/faces/), as every session finds it.
inline void UseShippedSkinChart(BehaviourOptions* behaviour, const std::string& face_photo_path) {
  if (!behaviour->skin_chart_path.empty()) return;
  const auto chart =
      std::filesystem::path(face_photo_path).parent_path().parent_path() / "skin/skin_chart.yml";
  if (std::filesystem::exists(chart)) behaviour->skin_chart_path = chart.string();
}

// One device of a session as a front end shows it (the GUI's status bar) and the report records it.
struct DeviceState {
  std::string role;    // "motors", "zoom", "cameras"
  std::string name;    // "simulated", "none", "dynamixel:/dev/ttyUSB0", "visca:...", the cameras
  std::string status;  // "ok", or "disconnected: WHY" / "fault: WHY" (DriverStatusText)
  bool ok() const { return status == "ok"; }
};

class Session {
 public:
  virtual ~Session() = default;
  virtual Engine& GetEngine() = 0;
  virtual std::string Describe() const = 0;
  virtual bool Stepped() const = 0;
  // Stepped sessions: run on to NowSeconds() + dt_s. False once the run has ended (the scenario's
  // duration or the source's last frame); after that Advance does nothing.
  virtual bool Advance(double dt_s) = 0;
  virtual void StartLive() {}
  virtual void StopLive() {}
  virtual double NowSeconds() const = 0;
  virtual double DurationSeconds() const { return std::numeric_limits<double>::infinity(); }
  virtual double FrameRateHz() const = 0;
  // Stepped sessions whose frames come at their own times (a recording of a live session): when
  // the next frame comes, or the run's end after the last; nullopt: every 1 / FrameRateHz().
  virtual std::optional<double> NextFrameTime() const { return std::nullopt; }
  // The head kinematics and camera models the engine works with (a calibration's when one is
  // given; a simulated session's truth may differ: SimSession::TrueKinematics()).
  virtual const HeadKinematics& Kinematics() const = 0;
  virtual const StereoZoomCamera& Cameras() const = 0;
  // The left camera's model (both cameras' when they are alike).
  const ZoomCameraModel& Camera() const { return Cameras().left; }
  // The joints the head homes to (the run's initial pose).
  virtual JointState HomeJoints() const { return JointState(); }
  // The motors, the zoom and the cameras with their status now. Thread-safe (the drivers' status
  // is read without waiting for a transaction in progress).
  virtual std::vector<DeviceState> Devices() const { return {}; }
  // Simulator ground truth (the true objects, the person); nullptr for real data.
  virtual const sim::World* GroundTruth() const { return nullptr; }
};

}  // namespace ag
