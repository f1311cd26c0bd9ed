// Per-frame ground truth of the simulator: everything later stages are measured against.
// JSON keys are a contract (docs/scenarios.md): activegaze-cli render writes one line per frame.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/camera_model.h"
#include "core/geometry/head_kinematics.h"
#include "core/sim/person_model.h"
#include "core/sim/world.h"

namespace ag::sim {

struct ProjectedPoint {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  bool in_image = false;  // projects inside the image, in front of the camera
};

struct CameraTruth {
  std::array<ProjectedPoint, kNumFaceFeatures> features;
  ProjectedPoint right_eye_centre, left_eye_centre, head_origin, gaze_target;
};

struct FrameTruth {
  int frame = 0;
  double t_s = 0.0;
  JointState joints;  // the head's joints at exposure
  double zoom = 1.0;
  bool person_present = false;
  Eigen::Isometry3d world_from_head = Eigen::Isometry3d::Identity();
  Eigen::Vector3d gaze_origin_m = Eigen::Vector3d::Zero();   // head origin
  Eigen::Vector3d gaze_direction = Eigen::Vector3d::Zero();  // unit, combined
  double gaze_yaw_deg = 0.0, gaze_pitch_deg = 0.0;           // docs/geometry.md convention
  std::array<Eigen::Vector3d, 2> eye_origin_m;               // right, left eyeball centres
  std::array<Eigen::Vector3d, 2> eye_direction;
  std::string gaze_target_id;      // object id, "head", or ""
  std::optional<RayHit> gaze_hit;  // where the combined gaze ray lands
  Eigen::Vector3d right_hand_m = Eigen::Vector3d::Zero(), left_hand_m = Eigen::Vector3d::Zero();
  bool waving = false;
  bool face_covered = false;  // a hand in front of the face (scenario occlusions)
  std::vector<ObjectState> objects;
  CameraTruth left, right;
};

FrameTruth ComputeTruth(const World& world, const WorldState& state, int frame,
                        const HeadKinematics& kinematics, const JointState& joints, double zoom,
                        const CameraIntrinsics& left, const CameraIntrinsics& right);

std::string TruthToJsonLine(const FrameTruth& truth);

}  // namespace ag::sim
