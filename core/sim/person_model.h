// The simulated person's appearance: a head whose front carries a photographic face texture, with
// the six facial features of the stereo face-tracking paper (outer and inner eye corners, mouth
// corners) and both eyeball centres known in head coordinates; separate eyeballs (sclera, iris,
// pupil) seen through holes in the face texture, so eye gaze shows in the images; neck, torso,
// arms and hands. Built once from the face photo; immutable; thread-safe to share.
//
// Head frame: origin midway between the eyeball centres, x to the person's LEFT, y up, z out of the
// face (the direction the person faces).
#pragma once

#include <array>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "core/sim/mesh.h"
#include "core/sim/texture.h"
#include "core/vision/face_features.h"

namespace ag::sim {

// The six features (core/vision/face_features.h), in the same order.
using ag::FaceFeature;
using ag::FaceFeatureIbugIndex;
using ag::FaceFeatureName;
using ag::kNumFaceFeatures;

class PersonModel {
 public:
  // Loads the face photo (resources/faces/astronaut.png). Throws CheckError if unreadable.
  static std::shared_ptr<const PersonModel> Build(const std::string& face_photo_path);

  // Features and eyeball centres in the head frame, m.
  const std::array<Eigen::Vector3d, kNumFaceFeatures>& Features() const { return features_; }
  const Eigen::Vector3d& RightEyeCentre() const { return right_eye_centre_; }
  const Eigen::Vector3d& LeftEyeCentre() const { return left_eye_centre_; }
  double EyeRadius() const { return eye_radius_m_; }
  // Head ellipsoid (head frame): centre and semi-axes, for ray casting and sizing.
  const Eigen::Vector3d& HeadCentre() const { return head_centre_; }
  const Eigen::Vector3d& HeadSemiAxes() const { return head_semi_axes_; }

  Mesh head_front, head_back, eyeball, socket, neck, torso, upper_arm, forearm, hand, thigh, shin;
  Texture face, hair, eye, socket_skin, skin, shirt, trousers;

 private:
  PersonModel() = default;
  std::array<Eigen::Vector3d, kNumFaceFeatures> features_;
  Eigen::Vector3d right_eye_centre_, left_eye_centre_;
  Eigen::Vector3d head_centre_, head_semi_axes_;
  double eye_radius_m_ = 0.012;
};

}  // namespace ag::sim
