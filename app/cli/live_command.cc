// `activegaze-cli live --head HEAD.yml --report OUT.json [--duration S] [--record DIR]
//  [--overwrite] [--gaze-source vision|none] [--search fast|stepping]`: a live session on a real
// head (docs/devices.md): the head file's cameras (devices or video files), motors and zoom, the
// whole pipeline in real time, until the duration, the end of the video, or SIGINT/SIGTERM. The
// report is unscored (no ground truth) and names the devices' status.
#include <signal.h>

#include <cstdio>
#include <filesystem>
#include <ctime>
#include <stdexcept>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/cli/resources.h"
#include "app/cli/ros2_cli.h"
#include "core/geometry/camera_io.h"
#include "core/geometry/kinematics_io.h"
#include "core/pipeline/live_head.h"
#include "core/sensors/recording.h"
#include "core/util/file_io.h"

namespace ag::cli {

const char kLiveUsage[] =
    "live options:\n"
    "  --head HEAD.yml        the head file: cameras, motors, zoom, calibration (required)\n"
    "  --report OUT.json      the session's report, written at the end (required)\n"
    "  --duration S           stop after S seconds (default: the video's end, or SIGINT)\n"
    "  --record DIR           record the session (frames, telemetry, events)\n"
    "  --overwrite            replace the recording in --record DIR\n"
    "  --gaze-source vision|none  gaze from the images (default) or none\n"
    "  --search stepping|fast the gaze-line search (default fast)\n"
    "  --reconnect-s S        while the motors are disconnected, try to connect them again\n"
    "                         every S seconds and give the head back to the behaviour\n"
    "                         (default 0: never)\n";

int LiveCommand(const std::vector<std::string>& args) {
  std::set<std::string> valued = {"head",        "report", "duration",   "record",
                                  "gaze-source", "search", "reconnect-s"};
  std::set<std::string> switches = {"overwrite"};
  AddRos2Options(&valued, &switches);
  const CommandLine cl(args, valued, switches);
  const ros2::Ros2Options ros2_options = ParseRos2Options(cl);
  const auto head_path = cl.Value("head"), report_path = cl.Value("report");
  if (!head_path || !report_path)
    throw std::invalid_argument("live needs --head HEAD.yml --report OUT.json");
  const double duration = cl.Number("duration", -1.0);
  if (cl.Has("duration") && !(duration > 0 && duration <= 1e6))
    throw std::invalid_argument("--duration needs 0 < S <= 1e6 seconds");
  const double reconnect_s = cl.Number("reconnect-s", 0.0);
  if (!(reconnect_s == 0 || (reconnect_s >= 0.1 && reconnect_s <= 3600)))
    throw std::invalid_argument("--reconnect-s needs 0 (never) or 0.1 to 3600 seconds");
  // Outputs are checked before anything opens: the head file and every file it names are inputs.
  const LiveHeadPlan plan =
      PlanLiveHead(*head_path, cl.Value("gaze-source").value_or("vision"));
  const HeadConfig& head = plan.head;
  CheckOutputPath(*report_path, "--report", plan.inputs);
  EngineOptions engine;
  const std::string search = cl.Value("search").value_or("fast");
  if (search != "fast" && search != "stepping")
    throw std::invalid_argument("--search must be stepping or fast");
  engine.behaviour.search = search == "fast" ? SearchMethod::kFast : SearchMethod::kStepping;
  engine.behaviour.skin_chart_path = ResourceDir() + "/skin/skin_chart.yml";
  std::unique_ptr<RecordingWriter> recorder;
  if (const auto dir = cl.Value("record")) {
    // The recording's files never replace an input (the calibration as DIR/camera.yml).
    for (const char* f : {"/camera.yml", "/camera_right.yml", "/kinematics.yml", "/telemetry.csv",
                          "/events.json", "/recording.json"})
      for (const std::string& input : plan.inputs) {
        std::error_code ec;
        if (std::filesystem::equivalent(*dir + f, input, ec))
          throw std::invalid_argument("--record " + *dir + ": its " + std::string(f + 1) +
                                      " would replace " + input + ", an input");
      }
    recorder = std::make_unique<RecordingWriter>(*dir, cl.Has("overwrite"));
  }
  // Signals end the session: block them before the engine's threads start, wait with sigtimedwait.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  const std::unique_ptr<CameraSession> live = OpenLiveHead(plan, engine);
  CameraSession& session = *live;
  if (recorder) {
    recorder->WriteCameraModel(ZoomCameraToYamlString(session.Camera()), session.Camera().width,
                               session.Camera().height);
    if (!session.Cameras().Alike())
      recorder->WriteRightCameraModel(ZoomCameraToYamlString(session.Cameras().right));
    recorder->WriteHeadKinematics(HeadGeometryToYamlString(session.Kinematics().Geometry()));
    session.GetEngine().SetRecorder(recorder.get());
  }
  std::fprintf(stderr, "live session on %s: %s, motors %s, zoom %s\n", head.name.c_str(),
               session.Describe().c_str(), head.motors.driver.c_str(), head.zoom.driver.c_str());
  const std::unique_ptr<ros2::Ros2Bridge> bridge = StartRos2Bridge(ros2_options, &session);
  session.StartLive();
  bool signalled = false;
  double last_reconnect = -1e9;
  while (!session.GetEngine().SourceEnded() && (duration < 0 || session.NowSeconds() < duration)) {
    // A port that went away (an adapter unplugged, a power cut on the bus) may come back: try
    // again now and then. A fault (a servo's hardware error) needs the operator, not a retry.
    Engine& engine = session.GetEngine();
    if (reconnect_s > 0 && engine.Safety().Status() == DriverStatus::kDisconnected &&
        session.NowSeconds() - last_reconnect >= reconnect_s) {
      last_reconnect = session.NowSeconds();
      // Reconnecting holds the head where it stands (manual); unattended, as asked, the
      // behaviour takes it again.
      if (engine.ReconnectMotors()) {
        engine.SetManualTarget(std::nullopt);
        std::fprintf(stderr, "motors reconnected\n");
      }
    }
    const timespec ts{0, 50000000};
    if (sigtimedwait(&set, nullptr, &ts) > 0) {
      signalled = true;
      break;
    }
  }
  session.StopLive();
  if (bridge) PrintRos2Summary(*bridge);
  const RunReport report = session.Report();
  const std::string json = ReportToJson(report) + "\n";
  if (const auto dir = cl.Value("record")) ReplaceTextFile(*dir + "/events.json", json, "events");
  ReplaceTextFile(*report_path, json, "report");
  std::fprintf(stderr, "%llu frames in %.1f s%s; %zu searches; motors %s; zoom %s\n",
               static_cast<unsigned long long>(report.frames), report.sim_s,
               signalled ? " (stopped by a signal)" : "", report.searches.size(),
               report.motor_status.c_str(), report.zoom_status.c_str());
  if (const auto error = session.SourceError(); error && !session.GetEngine().SourceEnded())
    std::fprintf(stderr, "cameras: %s\n", error->c_str());
  if (report.camera_status.rfind("disconnected", 0) == 0)
    std::fprintf(stderr, "cameras: %s\n", report.camera_status.c_str());
  return report.motor_status == "ok" && report.zoom_status == "ok" &&
                 report.camera_status.rfind("disconnected", 0) != 0
             ? 0
             : 1;
}

}  // namespace ag::cli
