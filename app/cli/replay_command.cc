// `activegaze-cli replay DIR [--search stepping|fast] [--report OUT.json]`: feeds a recording
// (activegaze-cli run --record DIR) back through the same pipeline as a CameraSource, with the
// recorded gaze samples and a fixed head (the recorded joints come with every frame). With the
// recording's scenario.json the report is scored against the simulator's truth.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/cli/resources.h"
#include "core/control/held_motor_driver.h"
#include "core/pipeline/engine.h"
#include "core/pipeline/report.h"
#include "core/sensors/recording.h"
#include "core/sim/stereo_rig.h"

namespace ag::cli {

const char kReplayUsage[] =
    "replay DIR options:\n"
    "  --search stepping|fast the gaze-line search (default fast)\n"
    "  --report OUT.json      the run report\n";

int ReplayCommand(const std::vector<std::string>& args) {
  if (args.empty() || args[0].rfind("--", 0) == 0)
    throw std::invalid_argument("replay needs a recording folder");
  const std::string dir = args[0];
  const CommandLine cl(std::vector<std::string>(args.begin() + 1, args.end()), {"search", "report"},
                       {});
  RecordingSource source(dir);
  RecordedGazeSource gaze(ReadRecordedGaze(dir));
  std::unique_ptr<sim::World> world;
  HeadKinematics kin;
  ZoomCameraModel camera = DefaultZoomCamera();
  if (std::filesystem::exists(dir + "/scenario.json")) {
    const sim::Scenario s = sim::LoadScenario(dir + "/scenario.json");
    world = std::make_unique<sim::World>(s, FaceTexturePath());
    kin = sim::ScenarioKinematics(s);
    camera = sim::ScenarioCamera(s);
  }
  EngineOptions options;
  const std::string search = cl.Value("search").value_or("fast");
  if (search != "fast" && search != "stepping")
    throw std::invalid_argument("--search must be stepping or fast");
  options.behaviour.search = search == "fast" ? SearchMethod::kFast : SearchMethod::kStepping;
  HeldMotorDriver motors;
  VirtualClock clock;
  Engine engine(kin, camera, &source, &motors, &gaze, &clock, options);
  engine.RunStepped(&clock, 1e9);
  if (source.Error()) throw std::runtime_error(*source.Error());
  RunReport report;
  report.scenario = world ? world->GetScenario().name : dir;
  report.search = search;
  report.gaze_source = gaze.Name();
  report.mode = "replay";
  report.frames = engine.Frames();
  report.sim_s = clock.NowSeconds();
  report.events = engine.Events();
  if (world) {
    Summarise(*world, engine.Searches(), &report);
  } else {
    for (const auto& r : engine.Searches()) {
      SearchEvaluation e;
      e.record = r;
      if (r.completed) e.t_search_s = r.t_found_s - r.t_steady_s;
      report.searches.push_back(e);
    }
  }
  if (const auto path = cl.Value("report")) {
    std::ofstream out(*path, std::ios::trunc);
    if (!out) throw std::runtime_error(*path + ": cannot write");
    out << ReportToJson(report) << "\n";
  }
  std::fprintf(stderr, "replayed %llu frames of %s: %zu searches, success %.2f\n",
               static_cast<unsigned long long>(report.frames), dir.c_str(), report.searches.size(),
               report.success_rate);
  return 0;
}

}  // namespace ag::cli
