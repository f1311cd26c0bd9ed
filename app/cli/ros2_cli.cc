#include "app/cli/ros2_cli.h"

#include <cstdio>
#include <stdexcept>

namespace ag::cli {

const char kRos2Usage[] =
    "  --ros2                 publish the run on ROS 2 topics and take look_at/stop/resume\n"
    "                         commands (docs/ros2.md)\n"
    "  --ros2-domain N        the ROS 2 domain id, 0-232 (default: ROS_DOMAIN_ID, else 0)\n"
    "  --ros2-loopback        keep every DDS packet on this machine (loopback interface,\n"
    "                         no multicast), instead of CYCLONEDDS_URI\n"
    "  --ros2-images HZ       also publish the stereo images, at most HZ a second\n";

void AddRos2Options(std::set<std::string>* valued, std::set<std::string>* switches) {
  valued->insert({"ros2-domain", "ros2-images"});
  switches->insert({"ros2", "ros2-loopback"});
}

ros2::Ros2Options ParseRos2Options(const CommandLine& cl) {
  ros2::Ros2Options o;
  o.enabled = cl.Has("ros2");
  for (const char* name : {"ros2-domain", "ros2-images", "ros2-loopback"})
    if (cl.Has(name) && !o.enabled)
      throw std::invalid_argument(std::string("--") + name + " needs --ros2");
  if (!o.enabled) return o;
  if (const auto domain = cl.Value("ros2-domain")) {
    const auto id = ros2::ParseDomainId(*domain);
    if (!id) throw std::invalid_argument("--ros2-domain must be a whole number from 0 to 232");
    o.domain_id = *id;
  } else {
    o.domain_id = ros2::DefaultDomainId();
  }
  o.loopback = cl.Has("ros2-loopback");
  o.image_rate_hz = cl.Number("ros2-images", 0.0);
  std::string error;
  if (!o.Check(&error)) throw std::invalid_argument("--ros2: " + error);
  return o;
}

std::unique_ptr<ros2::Ros2Bridge> StartRos2Bridge(const ros2::Ros2Options& options,
                                                  Session* session) {
  if (!options.enabled) return nullptr;
  auto bridge = std::make_unique<ros2::Ros2Bridge>(options, session);
  std::fprintf(stderr, "ros2: %s\n", bridge->Describe().c_str());
  return bridge;
}

void PrintRos2Summary(const ros2::Ros2Bridge& bridge) {
  const ros2::BridgeCounters c = bridge.Counters();
  std::fprintf(stderr,
               "ros2: published %llu joint states, %llu image pairs, %llu marker arrays, %llu "
               "events; %llu commands applied, %llu rejected; %llu samples dropped\n",
               static_cast<unsigned long long>(c.joint_states),
               static_cast<unsigned long long>(c.images / 2),
               static_cast<unsigned long long>(c.markers),
               static_cast<unsigned long long>(c.events),
               static_cast<unsigned long long>(c.commands_applied),
               static_cast<unsigned long long>(c.commands_rejected),
               static_cast<unsigned long long>(c.dropped));
}

}  // namespace ag::cli
