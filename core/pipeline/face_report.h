// The face-tracking part of the run report (docs/report.md), with --gaze-source vision: the
// tracked head pose and the measured eye gaze against the simulator's truth.
//  - head_translation_rmse_m, head_rotation_rmse_deg: the tracked model pose against the true head
//    pose carried by the rigid offset fixed when that model was acquired (the model frame is the
//    tracker's own; a re-acquired model gets its own offset);
//  - eye_gaze_median_err_deg: the angle between the gaze the engine got (smoothed) and the true
//    gaze (both eyes' directions averaged); eye_gaze_raw_median_err_deg: unsmoothed;
//  - track_lost_count: times the track was lost after the first acquisition; t_recover_s: after
//    each occlusion (the scenario's hand over the face), the time from the face reappearing
//    (face_covered ends) to the first tracked frame, the worst over the occlusions; without
//    occlusions, the longest time from losing the face to tracking it again (-1: never lost).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/pipeline/vision_gaze_source.h"
#include "core/sim/world.h"
#include "core/util/running_stats.h"

namespace ag {

struct FaceReport {
  bool evaluated = false;
  double head_translation_rmse_m = -1.0;
  double head_rotation_rmse_deg = -1.0;
  double eye_gaze_median_err_deg = -1.0;
  double eye_gaze_raw_median_err_deg = -1.0;
  int track_lost_count = 0;
  double t_recover_s = -1.0;
  int occlusions = 0;             // occlusions seen after the first acquisition
  double t_first_model_s = -1.0;  // when the first model was acquired (-1: never)
  // When an acquisition attempt first found a face (a model, or a failure after the detector
  // found one: weak, too small, stereo, implausible; -1: never).
  double t_face_first_seen_s = -1.0;
  // Acquisition attempts (successful or not) and the failed ones by reason
  // (AcquisitionFailureName), the last failure's message: why there is no model yet.
  int acquisition_attempts = 0;
  std::map<std::string, int> acquisition_failures;
  std::string last_acquisition_error;
  int models_acquired = 0;
  int models_anchored = 0;  // later re-measurements of a model's points (a new generation each)
  double tracked_fraction = 0.0;  // of the frames after the first acquisition
};

// The face report built frame by frame in constant memory (the medians from fixed histograms,
// to 0.05 %). Holds a reference to the world: it must outlive it. Not thread-safe.
class FaceAccumulator {
 public:
  explicit FaceAccumulator(const sim::World& world) : world_(world) {}
  void Add(const FaceObservation& observation);
  FaceReport Report() const;

 private:
  const sim::World& world_;
  FaceReport counts_;                                 // the counters, updated as observations come
  std::map<int, Eigen::Isometry3d> head_from_model_;  // per model generation (a few per run)
  double sum_t2_ = 0, sum_r2_ = 0;
  int posed_ = 0, after_first_ = 0, tracked_ = 0;
  StreamingMedian gaze_err_, raw_err_;
  bool was_tracking_ = false, covered_ = false;
  double lost_since_ = -1.0, longest_loss_ = -1.0;
  double reappeared_s_ = -1.0;  // the face came out from behind the hand; not yet tracked
  double worst_after_occlusion_ = -1.0;
};

// The same over a list of observations.
FaceReport EvaluateFaceTracking(const sim::World& world,
                                const std::vector<FaceObservation>& observations);

}  // namespace ag
