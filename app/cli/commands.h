// activegaze-cli subcommands. Each takes the arguments after its name and returns the exit code
// (0 ok, 1 failure, 2 usage error).
#pragma once

#include <string>
#include <vector>

namespace ag::cli {

int KinematicsCommand(const std::vector<std::string>& args);
extern const char kKinematicsUsage[];

int LandmarksCommand(const std::vector<std::string>& args);
extern const char kLandmarksUsage[];

int RenderCommand(const std::vector<std::string>& args);
extern const char kRenderUsage[];

int RunCommand(const std::vector<std::string>& args);
extern const char kRunUsage[];

int ReplayCommand(const std::vector<std::string>& args);
extern const char kReplayUsage[];

int SkinChartCommand(const std::vector<std::string>& args);
extern const char kSkinChartUsage[];

int AttendCommand(const std::vector<std::string>& args);
extern const char kAttendUsage[];

int TrackFaceCommand(const std::vector<std::string>& args);
extern const char kTrackFaceUsage[];

int LiveCommand(const std::vector<std::string>& args);
extern const char kLiveUsage[];

int CalibrateCommand(const std::vector<std::string>& args);
extern const char kCalibrateUsage[];

int EmulateCommand(const std::vector<std::string>& args);
extern const char kEmulateUsage[];

}  // namespace ag::cli
