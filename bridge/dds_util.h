// Small helpers over Cyclone DDS's C API for the bridge: errors as exceptions that name what
// failed, the ROS 2 QoS profiles, and taking every sample a reader holds.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <dds/dds.h>

namespace ag::ros2 {

// Throws std::runtime_error("WHAT: Cyclone's reason") when `rc` is an error code (< 0).
inline dds_entity_t CheckDds(dds_entity_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error(what + ": " + dds_strretcode(rc));
  return rc;
}

enum class QosProfile {
  kDefault,        // ROS 2's default: reliable, volatile, keep last 10
  kTransientLast,  // reliable, transient local, keep last 1 (a latched topic: /tf_static, state)
};

// A writer's or reader's QoS. Writers never block (max_blocking_time 0): a sample that cannot be
// queued is dropped by the caller, not waited for on an engine thread.
inline dds_qos_t* MakeQos(QosProfile profile) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, 0);
  if (profile == QosProfile::kDefault) {
    dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  } else {
    dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  }
  return qos;
}

// Every valid sample `reader` holds, each turned into a T by `copy` (the loaned samples are
// returned before this returns).
template <typename Sample, typename T, typename Copy>
std::vector<T> TakeAll(dds_entity_t reader, Copy copy) {
  std::vector<T> out;
  constexpr int kBatch = 16;
  for (;;) {
    void* samples[kBatch] = {nullptr};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
    if (n <= 0) break;
    for (int i = 0; i < n; ++i)
      if (infos[i].valid_data) out.push_back(copy(*static_cast<const Sample*>(samples[i])));
    dds_return_loan(reader, samples, n);
    if (n < kBatch) break;
  }
  return out;
}

}  // namespace ag::ros2
