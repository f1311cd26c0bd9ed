// `activegaze-cli render --scenario FILE --frames N --out DIR [--resolution 320x240|640x480]`:
// renders the scenario's stereo images with the head held at the scenario's initial joint state and
// writes DIR/left_NNNNN.png, DIR/right_NNNNN.png and DIR/ground_truth.jsonl (one JSON line per
// frame, keys in docs/scenarios.md).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/cli/resources.h"
#include "core/sim/ground_truth.h"
#include "core/sim/stereo_rig.h"

namespace ag::cli {

const char kRenderUsage[] =
    "render options:\n"
    "  --scenario FILE        scenario JSON (resources/scenarios/*.json)\n"
    "  --frames N             number of frames (at the scenario's frame rate)\n"
    "  --out DIR              output folder (created)\n"
    "  --resolution WxH       320x240 or 640x480 (default: the scenario's)\n";

int RenderCommand(const std::vector<std::string>& args) {
  const CommandLine cl(args, {"scenario", "frames", "out", "resolution"}, {});
  const auto scenario_path = cl.Value("scenario");
  const auto out_dir = cl.Value("out");
  if (!scenario_path || !out_dir || !cl.Has("frames"))
    throw std::invalid_argument("render needs --scenario FILE --frames N --out DIR");
  const double frames_d = cl.Number("frames", 0);
  if (frames_d < 1 || frames_d > 1e6 || frames_d != static_cast<int>(frames_d))
    throw std::invalid_argument("--frames must be a whole number from 1 to 1000000");
  const int frames = static_cast<int>(frames_d);
  sim::Scenario scenario = sim::LoadScenario(*scenario_path);
  if (const auto res = cl.Value("resolution")) {
    if (*res == "320x240") {
      scenario.width = 320, scenario.height = 240;
    } else if (*res == "640x480") {
      scenario.width = 640, scenario.height = 480;
    } else {
      throw std::invalid_argument("--resolution must be 320x240 or 640x480");
    }
  }
  std::filesystem::create_directories(*out_dir);
  const sim::World world(scenario, FaceTexturePath());
  const HeadKinematics kin = sim::ScenarioKinematics(scenario);
  sim::StereoRig rig(world, kin, sim::ScenarioCameras(scenario));
  const JointState q = sim::InitialJoints(world, kin);
  const double zoom = scenario.head.initial_zoom;
  const CameraIntrinsics kl = rig.Intrinsics(Eye::kLeft, zoom);
  const CameraIntrinsics kr = rig.Intrinsics(Eye::kRight, zoom);
  std::ofstream truth(*out_dir + "/ground_truth.jsonl", std::ios::trunc);
  if (!truth) throw std::runtime_error(*out_dir + "/ground_truth.jsonl: cannot write");
  char name[64];
  for (int f = 0; f < frames; ++f) {
    const double t = f / scenario.frame_rate_hz;
    const sim::StereoImages images = rig.Render(t, q, zoom, f);
    std::snprintf(name, sizeof(name), "/left_%05d.png", f);
    if (!cv::imwrite(*out_dir + name, images.left))
      throw std::runtime_error(*out_dir + name + ": cannot write");
    std::snprintf(name, sizeof(name), "/right_%05d.png", f);
    if (!cv::imwrite(*out_dir + name, images.right))
      throw std::runtime_error(*out_dir + name + ": cannot write");
    truth << sim::TruthToJsonLine(
                 sim::ComputeTruth(world, world.StateAt(t), f, kin, q, zoom, kl, kr))
          << "\n";
  }
  std::fprintf(stderr, "rendered %d stereo frames of %s at %dx%d into %s\n", frames,
               scenario.name.c_str(), scenario.width, scenario.height, out_dir->c_str());
  return 0;
}

}  // namespace ag::cli
