// A ROS 2 node's side of the bridge, for the tests: a Cyclone DDS participant that subscribes and
// publishes with the same ROS 2 types and QoS as a stock ROS 2 node (rmw_cyclonedds). Waiting is
// by events (a waitset); the timeout is only a hang guard.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <dds/dds.h>

#include "bridge/dds_util.h"

extern "C" {
#include "geometry_msgs.h"
#include "sensor_msgs.h"
#include "std_msgs.h"
#include "tf2_msgs.h"
#include "visualization_msgs.h"
}

namespace ag::ros2::test {

inline dds_entity_t Must(dds_entity_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error(what + ": " + dds_strretcode(rc));
  return rc;
}

class Peer {
 public:
  // Joins `domain`, which the caller has created (or lets Cyclone create with its defaults).
  explicit Peer(int domain) {
    participant_ =
        Must(dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr),
             "peer participant");
  }
  ~Peer() { dds_delete(participant_); }
  Peer(const Peer&) = delete;
  Peer& operator=(const Peer&) = delete;

  // ROS 2's default QoS (reliable, volatile, keep last `depth`); transient local for the latched
  // topics.
  dds_entity_t Reader(const dds_topic_descriptor_t* desc, const std::string& topic,
                      bool transient_local = false, int depth = 10) {
    const dds_entity_t t =
        Must(dds_create_topic(participant_, desc, topic.c_str(), nullptr, nullptr), topic);
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_durability(qos,
                        transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, depth);
    const dds_entity_t r = dds_create_reader(participant_, t, qos, nullptr);
    dds_delete_qos(qos);
    return Must(r, "reader on " + topic);
  }
  dds_entity_t Writer(const dds_topic_descriptor_t* desc, const std::string& topic) {
    const dds_entity_t t =
        Must(dds_create_topic(participant_, desc, topic.c_str(), nullptr, nullptr), topic);
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
    const dds_entity_t w = dds_create_writer(participant_, t, qos, nullptr);
    dds_delete_qos(qos);
    return Must(w, "writer on " + topic);
  }

  // Every sample a reader holds now, copied by `copy` (the bridge's own TakeAll).
  template <typename Sample, typename T>
  static std::vector<T> Take(dds_entity_t reader, const std::function<T(const Sample&)>& copy) {
    return TakeAll<Sample, T>(reader, copy);
  }

  // Waits until `entity` shows `status` (DDS_DATA_AVAILABLE_STATUS,
  // DDS_PUBLICATION_MATCHED_STATUS, ...) or `guard_s` passes; true when it did.
  static bool WaitFor(dds_entity_t entity, uint32_t status, double guard_s) {
    Must(dds_set_status_mask(entity, status), "status mask");
    const dds_entity_t ws = dds_create_waitset(dds_get_participant(entity));
    dds_waitset_attach(ws, entity, entity);
    dds_attach_t triggered = 0;
    const dds_return_t n =
        dds_waitset_wait(ws, &triggered, 1, static_cast<dds_duration_t>(guard_s * 1e9));
    dds_delete(ws);
    return n > 0;
  }

  // Publication matched count of a writer (how many readers it has found).
  static uint32_t Matched(dds_entity_t writer) {
    dds_publication_matched_status_t st;
    if (dds_get_publication_matched_status(writer, &st) != DDS_RETCODE_OK) return 0;
    return st.current_count;
  }

 private:
  dds_entity_t participant_ = 0;
};

}  // namespace ag::ros2::test
