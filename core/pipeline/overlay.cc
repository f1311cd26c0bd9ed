#include "core/pipeline/overlay.h"

#include <algorithm>
#include <cmath>

namespace ag {
namespace {

std::optional<Eigen::Vector2d> ProjectWorld(const Eigen::Isometry3d& camera_from_world,
                                            const CameraIntrinsics& k, const Eigen::Vector3d& p) {
  if (!p.allFinite()) return std::nullopt;
  const Eigen::Vector3d c = camera_from_world * p;
  if (c.z() <= 0.01) return std::nullopt;  // behind or at the camera
  auto px = k.Project(c);
  if (px && !px->allFinite()) return std::nullopt;
  return px;
}

ImageOverlay OverlayFor(Eye eye, const Snapshot& s, const HeadKinematics& kin,
                        const CameraIntrinsics& k, const ZdfOptions& zdf, double line_start_m,
                        double line_end_m) {
  ImageOverlay o;
  const Eigen::Isometry3d camera_from_world = kin.WorldFromCamera(s.joints, eye).inverse();
  o.fovea_centre_px = Eigen::Vector2d(k.cx, k.cy);
  o.fovea_radius_px = zdf.RadiusFor(k.width);
  if (s.fixation_target_m) o.fixation_px = ProjectWorld(camera_from_world, k, *s.fixation_target_m);
  const std::optional<GazeLine> line = s.search_line ? s.search_line : s.last_line;
  if (line) {
    constexpr int kSamples = 40;
    for (int i = 0; i <= kSamples; ++i) {
      const double d = line_start_m + (line_end_m - line_start_m) * i / kSamples;
      if (auto px = ProjectWorld(camera_from_world, k, line->PointAt(d)))
        o.gaze_line_px.push_back(*px);
    }
    for (const auto& [d, score] : s.ncc_curve)
      if (auto px = ProjectWorld(camera_from_world, k, line->PointAt(d)))
        o.candidates_px.emplace_back(*px, score);
  }
  for (const auto& p : s.found_points_m)
    if (auto px = ProjectWorld(camera_from_world, k, p)) o.found_px.push_back(*px);
  o.face_px = ProjectWorld(camera_from_world, k, s.face_m);
  if (s.person) {
    const AttentionEstimate& e = eye == Eye::kLeft ? s.person->left : s.person->right;
    o.particles_px = eye == Eye::kLeft ? s.person->left_particles : s.person->right_particles;
    o.attention_px = e.centroid_px;
    o.p_o = e.p_o;
    o.person_present = e.present;
  }
  if (s.face) {
    o.face_tracked = s.face->pose_valid;
    for (const FaceView::Feature& f : s.face->features)
      if (f.matched)
        o.face_features_px.emplace_back(eye == Eye::kLeft ? f.left_px : f.right_px, f.weight);
    for (const auto& eye_pupils : s.face->pupils_px)
      if (const auto& px = eye_pupils[eye == Eye::kLeft ? 0 : 1]) o.pupils_px.push_back(*px);
  }
  return o;
}

}  // namespace

StereoOverlay ComputeOverlay(const Snapshot& snapshot, const HeadKinematics& kinematics,
                             const StereoZoomCamera& cameras, const ZdfOptions& zdf,
                             double line_start_m, double line_end_m) {
  StereoOverlay out;
  out.left = OverlayFor(Eye::kLeft, snapshot, kinematics, cameras.AtZoom(Eye::kLeft, snapshot.zoom),
                        zdf, line_start_m, line_end_m);
  out.right = OverlayFor(Eye::kRight, snapshot, kinematics,
                         cameras.AtZoom(Eye::kRight, snapshot.zoom), zdf, line_start_m, line_end_m);
  if (!snapshot.ncc_curve.empty()) {
    out.score_min = out.score_max = snapshot.ncc_curve.front().second;
    for (const auto& [d, score] : snapshot.ncc_curve) {
      out.score_min = std::min(out.score_min, score);
      out.score_max = std::max(out.score_max, score);
    }
  }
  return out;
}

}  // namespace ag
