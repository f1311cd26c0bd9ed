// The ROS 2 bridge's command-line options, shared by `run` and `live` (docs/ros2.md):
//   --ros2                 publish and subscribe on ROS 2 topics (off by default)
//   --ros2-domain N        the ROS 2 domain id (default: ROS_DOMAIN_ID, else 0)
//   --ros2-loopback        keep every DDS packet on this machine (loopback, no multicast)
//   --ros2-images HZ       publish the stereo images at most HZ times a second (default 0: none)
#pragma once

#include <memory>
#include <set>
#include <string>

#include "app/cli/command_line.h"
#include "bridge/ros2_bridge.h"

namespace ag::cli {

extern const char kRos2Usage[];
// The valued options and the switches above, to add to a command's own.
void AddRos2Options(std::set<std::string>* valued, std::set<std::string>* switches);
// The options given; throws std::invalid_argument naming the bad one (a --ros2-* option without
// --ros2 is an error, not ignored).
ros2::Ros2Options ParseRos2Options(const CommandLine& cl);
// The bridge on the session, when --ros2 was given (its line on stderr says where it publishes).
std::unique_ptr<ros2::Ros2Bridge> StartRos2Bridge(const ros2::Ros2Options& options,
                                                  Session* session);
// The bridge's counts at the end of a run, on stderr.
void PrintRos2Summary(const ros2::Ros2Bridge& bridge);

}  // namespace ag::cli
