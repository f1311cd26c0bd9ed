// activegaze-cli: the headless ActiveGaze tool. `activegaze-cli COMMAND [options]`; see
// docs/cli.md. With no command it runs the default walkthrough (`kinematics`).
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/resources.h"
#include "app/cli/ros2_cli.h"
#include "core/util/allocator.h"

namespace {

void PrintUsage() {
  std::cout << "activegaze-cli " AG_VERSION " - headless ActiveGaze\n\n"
            << "usage: activegaze-cli [COMMAND] [options]\n\n"
            << "commands:\n"
            << "  kinematics   trace a gaze line with the head's inverse kinematics (default)\n"
            << "  landmarks    dlib face detection and 68 landmarks on an image\n"
            << "  render       render a scenario's stereo images and ground truth\n"
            << "  run          run a scenario through the engine and write a report\n"
            << "  replay       feed a recording back through the engine\n"
            << "  attend       motion + skin attention on one camera's images or video\n"
            << "  track-face   monocular face tracking and head pose on images or a video\n"
            << "  skin-chart   build the skin chrominance chart from labelled pixels\n"
            << "  calibrate    calibrate cameras and zoom from views of a board\n"
            << "  live         a live session on a real head (its head file)\n"
            << "  emulate      a Dynamixel or VISCA device emulator on a pseudo-terminal\n\n"
            << "  --help, --version\n\n"
            << ag::cli::kKinematicsUsage << "\n"
            << ag::cli::kLandmarksUsage << "\n"
            << ag::cli::kRenderUsage << "\n"
            << ag::cli::kRunUsage << "\n"
            << ag::cli::kReplayUsage << "\n"
            << ag::cli::kAttendUsage << "\n"
            << ag::cli::kTrackFaceUsage << "\n"
            << ag::cli::kSkinChartUsage << "\n"
            << ag::cli::kCalibrateUsage << "\n"
            << ag::cli::kLiveUsage << "\n"
            << "run and live, the ROS 2 bridge:\n"
            << ag::cli::kRos2Usage << "\n"
            << ag::cli::kEmulateUsage;
}

}  // namespace

int main(int argc, char** argv) {
  ag::ConfigureAllocatorForImages();
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string command = "kinematics";
  if (!args.empty() && args[0].rfind("--", 0) != 0) {
    command = args[0];
    args.erase(args.begin());
  }
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    PrintUsage();
    return 0;
  }
  if (!args.empty() && args[0] == "--version") {
    std::cout << "activegaze-cli " AG_VERSION "\nresources: " << ag::cli::ResourceDir() << "\n";
    return 0;
  }
  try {
    if (command == "kinematics") return ag::cli::KinematicsCommand(args);
    if (command == "landmarks") return ag::cli::LandmarksCommand(args);
    if (command == "render") return ag::cli::RenderCommand(args);
    if (command == "run") return ag::cli::RunCommand(args);
    if (command == "replay") return ag::cli::ReplayCommand(args);
    if (command == "attend") return ag::cli::AttendCommand(args);
    if (command == "track-face") return ag::cli::TrackFaceCommand(args);
    if (command == "skin-chart") return ag::cli::SkinChartCommand(args);
    if (command == "emulate") return ag::cli::EmulateCommand(args);
    if (command == "calibrate") return ag::cli::CalibrateCommand(args);
    if (command == "live") return ag::cli::LiveCommand(args);
    std::cerr << "activegaze-cli: unknown command '" << command << "' (try --help)\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "activegaze-cli: " << e.what() << " (try --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "activegaze-cli: error: " << e.what() << "\n";
    return 1;
  }
}
