// A recording (activegaze-cli run --record DIR) fed back through the engine as a stepped session:
// frames, joint states and gaze samples as recorded, each frame at its recorded time, the head
// held (nothing moves on a replay). With the recording's scenario.json beside it, the scenario's
// camera, kinematics and world give the geometry and the ground truth for scoring; without it (a
// live session's recording) the default kinematics and the recording's camera.yml (or the
// default camera), and the report is unscored. A calibration (EngineCalibration) replaces either
// for the engine.
#pragma once

#include <memory>
#include <string>

#include "core/control/held_motor_driver.h"
#include "core/pipeline/engine_calibration.h"
#include "core/pipeline/gaze_source.h"
#include "core/pipeline/report.h"
#include "core/pipeline/session.h"
#include "core/sensors/recording.h"
#include "core/util/clock.h"

namespace ag {

class ReplaySession : public Session {
 public:
  // Throws CheckError (naming the file) on a missing or malformed recording, or a calibration
  // camera whose resolution is not the recording's. `calibration` (`replay --camera/--kinematics`)
  // replaces what the engine believes; the scoring keeps the scenario's truth.
  ReplaySession(const std::string& dir, const std::string& face_photo_path,
                const EngineOptions& options, const EngineCalibration& calibration = {});
  ~ReplaySession() override;

  // Replays to the last frame and returns the report (scored when the scenario is known).
  RunReport Run();
  RunReport Report() const;

  Engine& GetEngine() override { return *engine_; }
  std::string Describe() const override { return "recording " + dir_; }
  bool Stepped() const override { return true; }
  bool Advance(double dt_s) override;
  double NowSeconds() const override { return clock_.NowSeconds(); }
  double DurationSeconds() const override { return duration_s_; }
  double FrameRateHz() const override { return source_->FrameRateHz(); }
  std::optional<double> NextFrameTime() const override { return source_->NextFrameTime(); }
  const HeadKinematics& Kinematics() const override { return kinematics_; }
  const StereoZoomCamera& Cameras() const override { return cameras_; }
  const sim::World* GroundTruth() const override { return world_.get(); }

 private:
  std::string dir_;
  EngineOptions options_;
  std::unique_ptr<sim::World> world_;
  HeadKinematics kinematics_;  // the engine's: the calibration's, else the recording's own
  StereoZoomCamera cameras_;
  std::string camera_name_ = "default", right_camera_name_ = "default",
              kinematics_name_ = "default";  // for the report
  double duration_s_ = 0.0;
  VirtualClock clock_;
  std::unique_ptr<RecordingSource> source_;
  std::unique_ptr<RecordedGazeSource> gaze_;
  HeldMotorDriver motors_;
  std::unique_ptr<Engine> engine_;
};

}  // namespace ag
