#include "core/pipeline/replay_session.h"

#include <filesystem>

#include "core/sim/stereo_rig.h"
#include "core/sim/world.h"

namespace ag {

ReplaySession::ReplaySession(const std::string& dir, const std::string& face_photo_path,
                             const EngineOptions& options)
    : dir_(dir), options_(options), camera_(DefaultZoomCamera()) {
  source_ = std::make_unique<RecordingSource>(dir);
  gaze_ = std::make_unique<RecordedGazeSource>(ReadRecordedGaze(dir));
  if (std::filesystem::exists(dir + "/scenario.json")) {
    world_ =
        std::make_unique<sim::World>(sim::LoadScenario(dir + "/scenario.json"), face_photo_path);
    kinematics_ = sim::ScenarioKinematics(world_->GetScenario());
    camera_ = sim::ScenarioCamera(world_->GetScenario());
  }
  duration_s_ = static_cast<double>(source_->FrameCount()) / source_->FrameRateHz();
  engine_ = std::make_unique<Engine>(kinematics_, camera_, source_.get(), &motors_, gaze_.get(),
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
  report.frames = engine_->Frames();
  report.sim_s = clock_.NowSeconds();
  report.events = engine_->Events();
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
