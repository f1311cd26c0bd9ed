// `activegaze-cli run --scenario FILE [--search stepping|fast] [--gaze-source simulated|vision]
//  [--seed N] [--realtime] [--camera CAMERA.yml] [--kinematics HEAD_KINEMATICS.yml]
//  [--record DIR | --telemetry OUT.csv] --report OUT.json`: runs a scenario to its end through the
//  engine (stepped on a
// virtual clock by default, or threaded in real time) and writes the JSON report (docs/report.md).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/cli/resources.h"
#include "app/cli/ros2_cli.h"
#include "core/pipeline/engine_parameters.h"
#include "core/pipeline/head_config.h"
#include "core/pipeline/sim_session.h"
#include "core/sim/stereo_rig.h"
#include "core/util/bounded_text.h"
#include "core/util/file_io.h"
#include "core/util/strict_number.h"

namespace ag::cli {

const char kRunUsage[] =
    "run options:\n"
    "  --scenario FILE        scenario JSON, or a shipped scenario's name (look_at_cup)\n"
    "  --search stepping|fast the gaze-line search (default fast)\n"
    "  --gaze-source simulated|vision  the simulated gaze sensor (default) or gaze from the\n"
    "                         images: face tracker, eye gaze, face zoom\n"
    "  --seed N               override the scenario's seed\n"
    "  --set KEY=V[,KEY=V..]  engine parameters (the GUI's parameter keys, docs/cli.md)\n"
    "  --realtime             threaded real-time mode (default: deterministic stepped mode)\n"
    "  --motors SPEC          simulated (default), dynamixel:emulated (the servo emulator on a\n"
    "                         pty in this process), or dynamixel:PORT[,ids=1,2,3,4][,baud=N]\n"
    "                         (a serial device; needs --realtime): the simulator renders from\n"
    "                         the joint angles the servos report\n"
    "  --zoom SPEC            simulated (default), visca:emulated or visca:PORT[,baud=N]\n"
    "                         (needs --realtime): the zoom through the VISCA driver\n"
    "  --head HEAD.yml        the motors and zoom of a head file (docs/devices.md; its\n"
    "                         cameras are not used: the simulator renders), and its\n"
    "                         calibration.camera, calibration.right_camera and\n"
    "                         calibration.kinematics for the engine\n"
    "  --camera CAMERA.yml    the engine's camera model (docs/file_formats.md; the\n"
    "                         scenario's resolution); the simulator renders with the truth\n"
    "  --right-camera CAMERA.yml  the engine's right camera model, when it differs from\n"
    "                         --camera's (which otherwise serves both cameras)\n"
    "  --kinematics HEAD_KINEMATICS.yml  the engine's head geometry (docs/file_formats.md);\n"
    "                         the simulator, the motors and the scoring keep the truth\n"
    "  --record DIR           write frames (PNG), telemetry.csv and events.json (a folder\n"
    "                         that holds a recording is refused unless --overwrite)\n"
    "  --overwrite            replace the recording in --record DIR\n"
    "  --telemetry OUT.csv    write only the per-frame telemetry (no images)\n"
    "  --report OUT.json      the run report (required)\n";
// The bridge's options follow the run's in the usage (kRos2Usage, app/cli/ros2_cli.h).

static void ApplyParameterSettings(const std::string& list, EngineOptions* options) {
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t end = std::min(list.find(',', begin), list.size());
    const std::string item = list.substr(begin, end - begin);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("--set: expected KEY=VALUE, got '" + item + "'");
    const std::string key = item.substr(0, eq), text = item.substr(eq + 1);
    double value = 0;
    const auto parsed = ParseStrictDouble(text);
    if (!parsed)
      throw std::invalid_argument("--set " + key + ": not a number: '" + QuoteForError(text) + "'");
    value = *parsed;
    std::string error;
    if (!SetEngineParameter(options, key, value, &error))
      throw std::invalid_argument("--set " + error);
    begin = end + 1;
  }
}

int RunCommand(const std::vector<std::string>& args) {
  std::set<std::string> valued = {"scenario", "search",    "gaze-source",  "seed",      "set",
                                  "record",   "telemetry", "report",       "motors",    "zoom",
                                  "head",     "camera",    "right-camera", "kinematics"};
  std::set<std::string> switches = {"realtime", "overwrite"};
  AddRos2Options(&valued, &switches);
  const CommandLine cl(args, valued, switches);
  const ros2::Ros2Options ros2_options = ParseRos2Options(cl);
  std::optional<std::string> scenario_path = cl.Value("scenario");
  if (scenario_path) scenario_path = ScenarioPath(*scenario_path);
  const auto report_path = cl.Value("report");
  if (!scenario_path || !report_path)
    throw std::invalid_argument("run needs --scenario FILE --report OUT.json");
  // Outputs are checked before the run, so a long run is never lost to an unwritable path.
  CheckOutputPath(*report_path, "--report", {*scenario_path});
  if (const auto csv = cl.Value("telemetry")) CheckOutputPath(*csv, "--telemetry", {*scenario_path});
  if (cl.Has("record") && cl.Has("telemetry"))
    throw std::invalid_argument("--record writes its own telemetry; give one of --record, --telemetry");
  const std::string scenario_text = ReadBoundedText(*scenario_path, "scenario file");
  sim::Scenario scenario = sim::ParseScenario(scenario_text, *scenario_path);
  if (cl.Has("seed")) {
    const double seed = cl.Number("seed", 0);
    if (seed < 0 || seed > 4294967295.0 || seed != std::floor(seed))
      throw std::invalid_argument("--seed must be a whole number from 0 to 4294967295");
    scenario.seed = static_cast<unsigned>(seed);
  }
  SimRunOptions options;
  const std::string search = cl.Value("search").value_or("fast");
  if (search != "fast" && search != "stepping")
    throw std::invalid_argument("--search must be stepping or fast");
  options.engine.behaviour.search =
      search == "fast" ? SearchMethod::kFast : SearchMethod::kStepping;
  options.realtime = cl.Has("realtime");
  options.gaze_source = cl.Value("gaze-source").value_or("simulated");
  if (options.gaze_source != "simulated" && options.gaze_source != "vision")
    throw std::invalid_argument("--gaze-source must be simulated or vision");
  if (const auto set = cl.Value("set")) ApplyParameterSettings(*set, &options.engine);
  std::optional<HeadConfig> head_config;
  if (const auto head = cl.Value("head")) {
    if (cl.Has("motors") || cl.Has("zoom"))
      throw std::invalid_argument("--head gives the motors and zoom; not with --motors or --zoom");
    head_config = LoadHeadConfig(*head);
    const HeadConfig& config = *head_config;
    std::vector<std::string> inputs = {*scenario_path, *head};
    for (const auto* c : {&config.left, &config.right})
      if (*c) inputs.push_back((*c)->device);
    for (const std::string& p : {config.camera_calibration, config.right_camera_calibration,
                                 config.kinematics_calibration})
      if (!p.empty()) inputs.push_back(p);
    CheckOutputPath(*report_path, "--report", inputs);
    if (const auto csv = cl.Value("telemetry")) CheckOutputPath(*csv, "--telemetry", inputs);
    options.motors = config.motors;
    options.dynamixel = config.dynamixel;
    options.zoom = config.zoom;
    const bool device = options.motors.driver != "simulated" || options.zoom.driver != "simulated";
    if (device && !options.realtime)
      throw std::invalid_argument("--head " + *head + " drives devices in real time: add --realtime");
  }
  if (const auto zoom = cl.Value("zoom")) {
    options.zoom = ParseZoomSpec(*zoom);
    if (options.zoom.driver == "visca" && !options.realtime)
      throw std::invalid_argument("--zoom " + *zoom + " needs --realtime (the VISCA driver "
                                  "answers on wall-clock time)");
  }
  if (const auto motors = cl.Value("motors")) {
    options.motors = ParseMotorSpec(*motors);
    if (options.motors.driver == "dynamixel" && !options.motors.Emulated() && !options.realtime)
      throw std::invalid_argument("--motors " + *motors +
                                  " drives a device in real time: add --realtime");
  }
  // What the engine believes: the head file's calibration, overridden by --camera/--kinematics.
  // Read (and the camera's resolution checked) before anything is written.
  std::string camera_path = head_config ? head_config->camera_calibration : "";
  std::string right_camera_path = head_config ? head_config->right_camera_calibration : "";
  std::string kinematics_path = head_config ? head_config->kinematics_calibration : "";
  if (const auto c = cl.Value("camera")) {
    camera_path = *c;
    right_camera_path.clear();  // the head file's right camera goes with its left one
  }
  if (const auto c = cl.Value("right-camera")) right_camera_path = *c;
  if (const auto k = cl.Value("kinematics")) kinematics_path = *k;
  if (cl.Has("camera") || cl.Has("right-camera") || cl.Has("kinematics")) {
    std::vector<std::string> inputs = {*scenario_path};
    for (const std::string& p : {camera_path, right_camera_path, kinematics_path})
      if (!p.empty()) inputs.push_back(p);
    CheckOutputPath(*report_path, "--report", inputs);
    if (const auto csv = cl.Value("telemetry")) CheckOutputPath(*csv, "--telemetry", inputs);
  }
  options.calibration = EngineCalibration::Load(camera_path, kinematics_path, right_camera_path);
  options.calibration.CamerasFor(sim::ScenarioCameras(scenario));
  SimSession session(scenario, FaceTexturePath(), options);
  std::unique_ptr<RecordingWriter> recorder;
  if (const auto dir = cl.Value("record")) {
    recorder = std::make_unique<RecordingWriter>(*dir, cl.Has("overwrite"));
    // The scenario goes with the recording, with its fingerprint and the seed the run used, so a
    // replay is scored against the same truth.
    recorder->WriteScenario(scenario_text, scenario.seed, scenario.width, scenario.height);
  } else if (const auto csv = cl.Value("telemetry")) {
    recorder = RecordingWriter::TelemetryOnly(*csv);
  }
  if (recorder) session.GetEngine().SetRecorder(recorder.get());
  const std::unique_ptr<ros2::Ros2Bridge> bridge = StartRos2Bridge(ros2_options, &session);
  const RunReport report = session.Run();
  if (bridge) PrintRos2Summary(*bridge);
  const std::string json = ReportToJson(report) + "\n";
  if (const auto dir = cl.Value("record")) ReplaceTextFile(*dir + "/events.json", json, "events");
  ReplaceTextFile(*report_path, json, "report");
  std::fprintf(
      stderr,
      "%s (%s search, %s, motors %s): %zu searches, success %.2f, worst error %.3f m, worst t_search %.2f s, "
      "%llu frames in %.1f s\n",
      report.scenario.c_str(), report.search.c_str(), report.mode.c_str(), report.motors.c_str(),
      report.searches.size(),
      report.success_rate, report.object_error_m, report.t_search_s,
      static_cast<unsigned long long>(report.frames), report.wall_s);
  if (report.motor_status != "ok" || report.zoom_status != "ok") {
    if (report.motor_status != "ok") std::fprintf(stderr, "motors: %s\n", report.motor_status.c_str());
    if (report.zoom_status != "ok") std::fprintf(stderr, "zoom: %s\n", report.zoom_status.c_str());
    return 1;
  }
  return 0;
}

}  // namespace ag::cli
