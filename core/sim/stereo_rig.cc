#include "core/sim/stereo_rig.h"

#include <opencv2/imgproc.hpp>

#include "core/geometry/head_ik.h"
#include "core/geometry/rotation.h"
#include "core/util/check.h"

namespace ag::sim {

StereoRig::StereoRig(const World& world, const HeadKinematics& kinematics,
                     const StereoZoomCamera& cameras)
    : world_(world), kinematics_(kinematics), cameras_(cameras) {}

StereoImages StereoRig::Render(double t, const JointState& q, double zoom, std::uint64_t frame) {
  const NoiseSpec& noise = world_.GetScenario().noise;
  const int samples = noise.motion_blur && noise.exposure_s > 0 ? 4 : 1;
  StereoImages out;
  Lighting lighting;
  // Normalised in float, as Lighting's default is, so the default room renders as before.
  lighting.direction_to_light = world_.GetScenario().lighting.direction.cast<float>().normalized();
  lighting.intensity = static_cast<float>(world_.GetScenario().lighting.intensity);
  if (samples == 1) world_.Scene(world_.StateAt(t), &scene_);  // one scene for both cameras
  for (int e = 0; e < 2; ++e) {
    const Eye eye = e == 0 ? Eye::kLeft : Eye::kRight;
    const CameraIntrinsics k = cameras_.AtZoom(eye, zoom);
    RenderOptions options;
    options.noise_sigma = 0.0;
    cv::Mat acc;
    for (int s = 0; s < samples; ++s) {
      const double ts = samples == 1 ? t : t - noise.exposure_s * (1.0 - s / (samples - 1.0));
      if (samples > 1) world_.Scene(world_.StateAt(ts), &scene_);
      RenderResult r =
          renderer_.Render(scene_, k, kinematics_.WorldFromCamera(q, eye), lighting, options);
      if (samples == 1) {
        acc = r.bgr;
      } else {
        if (acc.empty()) acc = cv::Mat::zeros(r.bgr.size(), CV_32FC3);
        cv::accumulate(r.bgr, acc);
      }
    }
    cv::Mat img;
    if (samples == 1) {
      img = acc;
    } else {
      acc.convertTo(img, CV_8UC3, 1.0 / samples);
    }
    if (noise.image_sigma > 0) {
      // Noise after blur, as on a sensor; seeded by scenario, frame and camera.
      const std::uint64_t seed =
          (static_cast<std::uint64_t>(world_.GetScenario().seed) << 32) ^ (frame * 2 + e);
      if (samples > 1) img = img.clone();
      renderer_.AddSensorNoise(&img, noise.image_sigma, seed);
    }
    (e == 0 ? out.left : out.right) = img;
  }
  return out;
}

HeadKinematics ScenarioKinematics(const Scenario& s) {
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();
  world_from_base.translation() = s.head.position_m;
  return HeadKinematics(s.head.geometry, world_from_base);
}

ZoomCameraModel ScenarioCamera(const Scenario& s) {
  if (s.camera) return CameraModelOf(*s.camera, s.width, s.height);
  return DefaultZoomCamera().Scaled(s.width / 320.0);
}

StereoZoomCamera ScenarioCameras(const Scenario& s) {
  const ZoomCameraModel left = ScenarioCamera(s);
  if (!s.right_camera) return StereoZoomCamera(left);
  return StereoZoomCamera(left, CameraModelOf(*s.right_camera, s.width, s.height));
}

JointState InitialJoints(const World& world, const HeadKinematics& kin) {
  const Scenario& s = world.GetScenario();
  const HeadSpec& h = s.head;
  if (h.initial_fixate.empty()) {
    return kin.Clamp({DegToRad(h.initial_joints_deg(0)), DegToRad(h.initial_joints_deg(1)),
                      DegToRad(h.initial_joints_deg(2)), DegToRad(h.initial_joints_deg(3))});
  }
  const WorldState state = world.StateAt(0.0);
  Eigen::Vector3d target = state.person.HeadOrigin();
  if (h.initial_fixate != "face") {
    for (const auto& o : state.objects)
      if (o.id == h.initial_fixate) target = o.centre_m;
  }
  const IkResult ik = SolveFixationIk(kin, target);
  THROW_CHECK_MSG(ik.ok() || ik.status == IkStatus::kJointLimit,
                  s.name << ": head.initial_fixate: cannot fixate '" << h.initial_fixate
                         << "': " << ik.message);
  return ik.joints;
}

}  // namespace ag::sim
