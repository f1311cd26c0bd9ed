#include "core/sim/ground_truth.h"

#include <nlohmann/json.hpp>

#include "core/geometry/gaze_line.h"
#include "core/geometry/rotation.h"

namespace ag::sim {
namespace {

using nlohmann::json;

ProjectedPoint ProjectInto(const CameraIntrinsics& k, const Eigen::Isometry3d& camera_from_world,
                           const Eigen::Vector3d& p_world) {
  ProjectedPoint out;
  const auto px = k.Project(camera_from_world * p_world);
  if (px) {
    out.pixel = *px;
    out.in_image = k.InImage(*px);
  }
  return out;
}

json Vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json Px(const ProjectedPoint& p) {
  return p.in_image ? json::array({p.pixel.x(), p.pixel.y()}) : json(nullptr);
}

json CameraJson(const CameraTruth& c) {
  json features = json::object();
  for (int f = 0; f < kNumFaceFeatures; ++f) features[FaceFeatureName(f)] = Px(c.features[f]);
  return {{"features_px", features},
          {"right_eye_centre_px", Px(c.right_eye_centre)},
          {"left_eye_centre_px", Px(c.left_eye_centre)},
          {"head_origin_px", Px(c.head_origin)},
          {"gaze_target_px", Px(c.gaze_target)}};
}

}  // namespace

FrameTruth ComputeTruth(const World& world, const WorldState& s, int frame,
                        const HeadKinematics& kin, const JointState& q, double zoom,
                        const CameraIntrinsics& left, const CameraIntrinsics& right) {
  FrameTruth t;
  t.frame = frame;
  t.t_s = s.t_s;
  t.joints = q;
  t.zoom = zoom;
  t.objects = s.objects;
  const PersonState& p = s.person;
  t.person_present = p.present;
  t.world_from_head = p.world_from_head;
  t.gaze_origin_m = p.HeadOrigin();
  t.gaze_direction = p.GazeDirection();
  double yaw, pitch;
  YawPitchFromGazeDirection(t.gaze_direction, &yaw, &pitch);
  t.gaze_yaw_deg = RadToDeg(yaw);
  t.gaze_pitch_deg = RadToDeg(pitch);
  const PersonModel& m = world.Person();
  t.eye_origin_m = {p.world_from_head * m.RightEyeCentre(), p.world_from_head * m.LeftEyeCentre()};
  t.eye_direction = {p.right_eye_gaze, p.left_eye_gaze};
  t.gaze_target_id = p.gaze_target_id;
  if (p.present) t.gaze_hit = world.CastRay(s, t.gaze_origin_m, t.gaze_direction);
  t.right_hand_m = p.right_hand_m;
  t.left_hand_m = p.left_hand_m;
  t.waving = p.waving;
  t.face_covered = p.face_covered;
  const CameraIntrinsics* ks[2] = {&left, &right};
  CameraTruth* cs[2] = {&t.left, &t.right};
  for (int e = 0; e < 2; ++e) {
    const Eigen::Isometry3d cam_from_world =
        kin.WorldFromCamera(q, e == 0 ? Eye::kLeft : Eye::kRight).inverse();
    if (!p.present) continue;
    for (int f = 0; f < kNumFaceFeatures; ++f)
      cs[e]->features[f] = ProjectInto(*ks[e], cam_from_world, p.world_from_head * m.Features()[f]);
    cs[e]->right_eye_centre = ProjectInto(*ks[e], cam_from_world, t.eye_origin_m[0]);
    cs[e]->left_eye_centre = ProjectInto(*ks[e], cam_from_world, t.eye_origin_m[1]);
    cs[e]->head_origin = ProjectInto(*ks[e], cam_from_world, t.gaze_origin_m);
    cs[e]->gaze_target = ProjectInto(*ks[e], cam_from_world, p.gaze_target_m);
  }
  return t;
}

std::string TruthToJsonLine(const FrameTruth& t) {
  json j;
  j["frame"] = t.frame;
  j["t_s"] = t.t_s;
  j["joints_deg"] = {RadToDeg(t.joints.pan_rad), RadToDeg(t.joints.tilt_rad),
                     RadToDeg(t.joints.left_vergence_rad), RadToDeg(t.joints.right_vergence_rad)};
  j["zoom"] = t.zoom;
  j["person_present"] = t.person_present;
  if (t.person_present) {
    const Eigen::Quaterniond q(t.world_from_head.linear());
    j["head"] = {{"position_m", Vec(t.world_from_head.translation())},
                 {"rotation_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
    j["gaze"] = {{"origin_m", Vec(t.gaze_origin_m)},
                 {"direction", Vec(t.gaze_direction)},
                 {"yaw_deg", t.gaze_yaw_deg},
                 {"pitch_deg", t.gaze_pitch_deg},
                 {"target_id", t.gaze_target_id},
                 {"right_eye",
                  {{"origin_m", Vec(t.eye_origin_m[0])}, {"direction", Vec(t.eye_direction[0])}}},
                 {"left_eye",
                  {{"origin_m", Vec(t.eye_origin_m[1])}, {"direction", Vec(t.eye_direction[1])}}}};
    j["looked_at_object_id"] = t.gaze_hit ? json(t.gaze_hit->id) : json(nullptr);
    j["gaze_hit_m"] = t.gaze_hit ? Vec(t.gaze_hit->point_m) : json(nullptr);
    j["hands_m"] = {{"right", Vec(t.right_hand_m)}, {"left", Vec(t.left_hand_m)}};
    j["waving"] = t.waving;
    j["face_covered"] = t.face_covered;
  }
  json objects = json::array();
  for (const auto& o : t.objects) {
    const Eigen::Quaterniond q(o.world_from_object.linear());
    objects.push_back({{"id", o.id},
                       {"position_m", Vec(o.world_from_object.translation())},
                       {"centre_m", Vec(o.centre_m)},
                       {"rotation_wxyz", {q.w(), q.x(), q.y(), q.z()}}});
  }
  j["objects"] = objects;
  if (t.person_present)
    j["cameras"] = {{"left", CameraJson(t.left)}, {"right", CameraJson(t.right)}};
  return j.dump();
}

}  // namespace ag::sim
