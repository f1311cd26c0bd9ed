// The ROS 2 bridge's settings: the command-line options (--ros2, --ros2-domain, --ros2-loopback,
// --ros2-images) and the Cyclone DDS configuration that keeps every packet on this machine.
#pragma once

#include <optional>
#include <string>

namespace ag::ros2 {

struct Ros2Options {
  bool enabled = false;
  // The ROS 2 domain (ROS_DOMAIN_ID); 0-232, as DDS allows. Default: ROS_DOMAIN_ID, else 0.
  int domain_id = 0;
  // Apply LoopbackConfig() to the domain instead of the user's CYCLONEDDS_URI (or Cyclone's
  // defaults): loopback only, no multicast, the one peer 127.0.0.1.
  bool loopback = false;
  // Publish the stereo images at most this often (Hz of the run's clock); 0: no images (their
  // camera_info still goes out, at 1 Hz).
  double image_rate_hz = 0.0;
  std::string ns = "/activegaze";  // the topics' namespace
  bool Check(std::string* error) const;
};

// ROS_DOMAIN_ID when set and valid, else 0; a set but invalid value is an error.
int DefaultDomainId();
// Parses a domain id given on a command line or in ROS_DOMAIN_ID ("0".."232").
std::optional<int> ParseDomainId(const std::string& text);

// The Cyclone DDS configuration (XML, CYCLONEDDS_URI's syntax) for loopback only: the loopback
// interface, multicast off, unicast discovery with the peer 127.0.0.1 and participant indices
// chosen automatically (so several processes on this machine find each other).
std::string LoopbackConfig();

}  // namespace ag::ros2
