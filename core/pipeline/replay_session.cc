#include "core/pipeline/replay_session.h"

#include <filesystem>

#include "core/geometry/camera_io.h"
#include "core/geometry/kinematics_io.h"
#include "core/sim/stereo_rig.h"
#include "core/sim/world.h"
#include "core/util/bounded_text.h"
#include "core/util/check.h"
#include "core/util/logging.h"

namespace ag {

ReplaySession::ReplaySession(const std::string& dir, const std::string& face_photo_path,
                             const EngineOptions& options, const EngineCalibration& calibration)
    : dir_(dir), options_(options), cameras_(DefaultZoomCamera()) {
  const std::optional<RecordingManifest> manifest = ReadRecordingManifest(dir);
  const std::string scenario_path = dir + "/scenario.json";
  if (std::filesystem::exists(scenario_path)) {
    // The truth is the scenario the recording was made from, or none: a scenario.json that is
    // not the recorded one (or cannot be shown to be) would score the run against another world.
    const std::string text = ReadBoundedText(scenario_path, "scenario file");
    THROW_CHECK_MSG(manifest && !manifest->scenario_fnv1a64.empty(),
                    dir << ": scenario.json but no recording.json naming its fingerprint; the "
                           "replay cannot tell that it is the scenario this was recorded from");
    THROW_CHECK_MSG(Fnv1a64Hex(text) == manifest->scenario_fnv1a64,
                    scenario_path << ": not the scenario this recording was made from (its "
                                     "fingerprint "
                                  << Fnv1a64Hex(text) << ", recorded " << manifest->scenario_fnv1a64
                                  << ")");
    sim::Scenario scenario = sim::ParseScenario(text, scenario_path);
    if (manifest->seed) scenario.seed = *manifest->seed;
    world_ = std::make_unique<sim::World>(scenario, face_photo_path);
    kinematics_ = sim::ScenarioKinematics(world_->GetScenario());
    cameras_ = sim::ScenarioCameras(world_->GetScenario());
    camera_name_ = right_camera_name_ = kinematics_name_ = "scenario";
  } else {
    AG_LOG(WARNING) << dir << ": no scenario.json: the replay is not scored (no ground truth)";
    // A live session's recording carries the camera models it ran on (camera_right.yml when
    // the right camera's differs from camera.yml).
    const std::string camera_path = dir + "/camera.yml";
    if (std::filesystem::exists(camera_path)) {
      cameras_ = ReadZoomCameraYaml(camera_path);
      camera_name_ = right_camera_name_ = camera_path;
    }
    const std::string right_path = dir + "/camera_right.yml";
    if (std::filesystem::exists(right_path)) {
      cameras_.right = ReadZoomCameraYaml(right_path);
      right_camera_name_ = right_path;
      const std::string mismatch = cameras_.Mismatch();
      THROW_CHECK_MSG(mismatch.empty(), right_path << ": " << mismatch);
    }
    // ... and the head kinematics (recordings made before it was kept: the default head).
    const std::string kinematics_path = dir + "/kinematics.yml";
    if (std::filesystem::exists(kinematics_path)) {
      kinematics_ = HeadKinematics(ReadHeadGeometryYaml(kinematics_path));
      kinematics_name_ = kinematics_path;
    }
  }
  UseShippedSkinChart(&options_.behaviour, face_photo_path);  // attention as the run had it
  if (manifest) {
    THROW_CHECK_MSG(manifest->image_width == cameras_.left.width &&
                        manifest->image_height == cameras_.left.height,
                    dir << ": recorded at " << manifest->image_width << "x"
                        << manifest->image_height << ", but the camera model is "
                        << cameras_.left.width << "x" << cameras_.left.height);
  }
  // The recording's frames are of its own camera's size; the engine's camera must match it. The
  // scoring needs no camera or head (Summarise works on the world and the engine's searches).
  cameras_ = calibration.CamerasFor(cameras_);
  kinematics_ = calibration.KinematicsFor(kinematics_);
  right_camera_name_ = calibration.RightCameraName(right_camera_name_);
  camera_name_ = calibration.CameraName(camera_name_);
  kinematics_name_ = calibration.KinematicsName(kinematics_name_);
  source_ =
      std::make_unique<RecordingSource>(dir, cv::Size(cameras_.left.width, cameras_.left.height));
  gaze_ = std::make_unique<RecordedGazeSource>(ReadRecordedGaze(dir));
  // A recording started during a run (the GUI's Record) begins late: the replay starts there.
  clock_.AdvanceTo(source_->StartTimeS());
  duration_s_ = source_->EndTimeS();  // frames at their recorded times (a live session's irregular)
  engine_ = std::make_unique<Engine>(kinematics_, cameras_, source_.get(), &motors_, gaze_.get(),
                                     &clock_, options_);
}

ReplaySession::~ReplaySession() = default;

bool ReplaySession::Advance(double dt_s) {
  if (engine_->SourceEnded()) return false;
  engine_->RunStepped(&clock_, clock_.NowSeconds() + dt_s);
  if (source_->Error()) throw std::runtime_error(*source_->Error());
  return !engine_->SourceEnded();
}

RunReport ReplaySession::Run() {
  engine_->RunStepped(&clock_, 1e9);
  if (source_->Error()) throw std::runtime_error(*source_->Error());
  return Report();
}

RunReport ReplaySession::Report() const {
  RunReport report;
  report.scenario = world_ ? world_->GetScenario().name : dir_;
  report.search = SearchMethodName(options_.behaviour.search);
  report.gaze_source = gaze_->Name();
  report.mode = "replay";
  report.engine_camera = camera_name_;
  report.engine_right_camera = right_camera_name_;
  report.engine_kinematics = kinematics_name_;
  report.cameras = "recording " + dir_;
  report.frames = engine_->Frames();
  report.sim_s = clock_.NowSeconds();
  report.events = engine_->Events();
  report.scored = world_ != nullptr;
  if (world_) {
    Summarise(*world_, engine_->Searches(), &report);
  } else {
    for (const auto& r : engine_->Searches()) {
      SearchEvaluation e;
      e.record = r;
      if (r.completed) e.t_search_s = r.t_found_s - r.t_steady_s;
      report.searches.push_back(e);
    }
  }
  return report;
}

}  // namespace ag
