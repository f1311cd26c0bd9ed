// `activegaze-cli replay DIR [--search stepping|fast] [--camera CAMERA.yml]
// [--right-camera CAMERA.yml] [--kinematics HEAD_KINEMATICS.yml] [--report OUT.json]`: feeds a
// recording (activegaze-cli run --record DIR) back through the same pipeline as a CameraSource,
// with the recorded gaze samples and a fixed head (the recorded joints come with every frame). With
// the recording's scenario.json the report is scored against the simulator's truth.
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/cli/resources.h"
#include "core/pipeline/replay_session.h"
#include "core/util/file_io.h"

namespace ag::cli {

const char kReplayUsage[] =
    "replay DIR options:\n"
    "  --search stepping|fast the gaze-line search (default fast)\n"
    "  --camera CAMERA.yml    the engine's camera model (the recording's resolution)\n"
    "  --right-camera CAMERA.yml  the engine's right camera model, when it differs\n"
    "  --kinematics HEAD_KINEMATICS.yml  the engine's head geometry\n"
    "  --report OUT.json      the run report\n";

int ReplayCommand(const std::vector<std::string>& args) {
  if (args.empty() || args[0].rfind("--", 0) == 0)
    throw std::invalid_argument("replay needs a recording folder");
  const std::string dir = args[0];
  const CommandLine cl(std::vector<std::string>(args.begin() + 1, args.end()),
                       {"search", "report", "camera", "right-camera", "kinematics"}, {});
  EngineOptions options;
  const std::string search = cl.Value("search").value_or("fast");
  if (search != "fast" && search != "stepping")
    throw std::invalid_argument("--search must be stepping or fast");
  options.behaviour.search = search == "fast" ? SearchMethod::kFast : SearchMethod::kStepping;
  const std::string camera_path = cl.Value("camera").value_or("");
  const std::string right_camera_path = cl.Value("right-camera").value_or("");
  const std::string kinematics_path = cl.Value("kinematics").value_or("");
  const auto report_path = cl.Value("report");
  if (report_path) {
    std::vector<std::string> inputs = {dir + "/telemetry.csv", dir + "/gaze.csv",
                                       dir + "/scenario.json", dir + "/recording.json",
                                       dir + "/events.json"};
    for (const std::string& p : {camera_path, right_camera_path, kinematics_path})
      if (!p.empty()) inputs.push_back(p);
    CheckOutputPath(*report_path, "--report", inputs);
  }
  // What the engine believes instead of the recording's scenario (or default) camera and head;
  // the scoring keeps the scenario's truth.
  const EngineCalibration calibration =
      EngineCalibration::Load(camera_path, kinematics_path, right_camera_path);
  ReplaySession session(dir, FaceTexturePath(), options, calibration);
  const RunReport report = session.Run();
  if (report_path) ReplaceTextFile(*report_path, ReportToJson(report) + "\n", "report");
  if (report.scored) {
    std::fprintf(stderr, "replayed %llu frames of %s: %zu searches, success %.2f\n",
                 static_cast<unsigned long long>(report.frames), dir.c_str(),
                 report.searches.size(), report.success_rate);
  } else {
    std::fprintf(stderr, "replayed %llu frames of %s: %zu searches, not scored (no ground truth)\n",
                 static_cast<unsigned long long>(report.frames), dir.c_str(),
                 report.searches.size());
  }
  return 0;
}

}  // namespace ag::cli
