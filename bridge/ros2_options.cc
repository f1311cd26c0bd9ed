#include "bridge/ros2_options.h"

#include <cstdlib>
#include <stdexcept>

#include "core/util/strict_number.h"

namespace ag::ros2 {

bool Ros2Options::Check(std::string* error) const {
  if (domain_id < 0 || domain_id > 232) {
    *error = "the ROS 2 domain id must be 0-232, not " + std::to_string(domain_id);
    return false;
  }
  if (!(image_rate_hz >= 0.0 && image_rate_hz <= 1000.0)) {
    *error = "the image rate must be 0-1000 Hz";
    return false;
  }
  if (ns.empty() || ns[0] != '/' || ns.back() == '/') {
    *error = "the topic namespace must start with '/' and not end with one: '" + ns + "'";
    return false;
  }
  return true;
}

std::optional<int> ParseDomainId(const std::string& text) {
  const auto value = ParseStrictDouble(text);
  if (!value || *value < 0 || *value > 232 || *value != static_cast<int>(*value))
    return std::nullopt;
  return static_cast<int>(*value);
}

int DefaultDomainId() {
  const char* env = std::getenv("ROS_DOMAIN_ID");
  if (!env || !*env) return 0;
  const auto id = ParseDomainId(env);
  if (!id)
    throw std::invalid_argument(std::string("ROS_DOMAIN_ID='") + env +
                                "' is not a ROS 2 domain id (0-232)");
  return *id;
}

std::string LoopbackConfig() {
  return "<CycloneDDS><Domain id=\"any\">"
         "<General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
         "<AllowMulticast>false</AllowMulticast></General>"
         "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
         "<MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>"
         "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
         "</Domain></CycloneDDS>";
}

}  // namespace ag::ros2
