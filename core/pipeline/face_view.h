// What the stereo view shows of the face tracker in one frame (with gaze from the images): each
// feature's matches in both images and its weight, the pupils found, and the tracker's state.
// Plain values; published in the Snapshot.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/vision/face_acquisition.h"
#include "core/vision/face_features.h"
#include "core/vision/face_tracker.h"

namespace ag {

struct FaceView {
  FaceTrackState state = FaceTrackState::kInitialising;
  bool pose_valid = false;  // tracked and confirmed this frame
  double reliability = 0.0;
  struct Feature {
    bool matched = false;  // a left and a right match this frame
    Eigen::Vector2d left_px = Eigen::Vector2d::Zero();
    Eigen::Vector2d right_px = Eigen::Vector2d::Zero();
    double weight = 0.0;  // c1 c2, 0 when the pose fit did not use it
  };
  std::array<Feature, kNumFaceFeatures> features;
  // The pupils (or iris centres) found, per eye of the person (right, left) and per image (left,
  // right).
  std::array<std::array<std::optional<Eigen::Vector2d>, 2>, 2> pupils_px;
  // Why there is no model yet (issue 29): the acquisition attempts so far, when the first was
  // made and when one first found a face (-1: not yet), the last failure and its message.
  bool has_model = false;
  int acquisition_attempts = 0;
  double first_attempt_s = -1.0;
  double face_first_seen_s = -1.0;
  AcquisitionFailure last_failure = AcquisitionFailure::kNone;
  std::string last_error;
};

}  // namespace ag
