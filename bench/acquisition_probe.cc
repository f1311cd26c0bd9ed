// Why a face acquisition fails on a scene: at time T the head fixates the person's true face
// (midway between the eyes) at zoom Z, and the automatic acquisition runs on that stereo pair;
// prints, per feature, the detector's point against the true projection, the stereo match's
// correlation and the triangulated point's error against the truth; with OUT_DIR, writes the pair
// and each feature's left patch and matched right patch (x4) as PNG. For docs/face_tracking.md.
//   ./build/bench/acquisition_probe SCENARIO.json T_S [ZOOM=1] [OUT_DIR]
#include <cstdio>
#include <cstdlib>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/geometry/head_ik.h"
#include "core/sim/stereo_rig.h"
#include "core/vision/eye_gaze.h"
#include "core/vision/face_acquisition.h"

using namespace ag;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: acquisition_probe SCENARIO.json T_S [ZOOM] [OUT_DIR]\n");
    return 2;
  }
  const sim::Scenario s = sim::LoadScenario(argv[1]);
  const double t = std::atof(argv[2]);
  const double zoom = argc > 3 ? std::atof(argv[3]) : 1.0;
  const std::string out_dir = argc > 4 ? argv[4] : "";
  const sim::World world(s, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
  const HeadKinematics kin = sim::ScenarioKinematics(s);
  sim::StereoRig rig(world, kin, sim::ScenarioCameras(s));
  const sim::WorldState st = world.StateAt(t);
  const auto& pm = world.Person();
  std::array<Eigen::Vector3d, kNumFaceFeatures> truth;
  for (int f = 0; f < kNumFaceFeatures; ++f)
    truth[f] = st.person.world_from_head * pm.Features()[f];
  const Eigen::Vector3d face = 0.5 * (truth[kRightEyeInner] + truth[kLeftEyeInner]);
  const JointState q = SolveFixationIk(kin, face).joints;
  const sim::StereoImages im = rig.Render(t, q, zoom, 7);
  const StereoCameras cams = StereoCameras::FromHead(kin, q, rig.Intrinsics(Eye::kLeft, zoom),
                                                     rig.Intrinsics(Eye::kRight, zoom));
  FaceLandmarkDetector detector;
  const FaceAcquisition a = AcquireFaceModel(im.left, im.right, cams, detector);
  std::printf("t=%.2f zoom %.2f: %s (%s), face box %d px\n", t, zoom,
              a.model ? "model" : a.error.c_str(), AcquisitionFailureName(a.failure),
              a.face_box_left.width);
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    const auto tl = cams.Project(Eye::kLeft, truth[f]), tr = cams.Project(Eye::kRight, truth[f]);
    const StereoFeature& sf = a.features[f];
    std::printf(
        "%-16s left %6.1f %6.1f (truth %6.1f %6.1f) right %6.1f %6.1f (truth %6.1f %6.1f) "
        "ncc %.2f valid %d point err %.1f mm\n",
        FaceFeatureName(f), sf.left_px.x(), sf.left_px.y(), tl->x(), tl->y(), sf.right_px.x(),
        sf.right_px.y(), tr->x(), tr->y(), sf.right_ncc, sf.valid,
        (sf.point_m - truth[f]).norm() * 1000);
  }
  if (a.model && std::getenv("AG_PROBE_GAZE")) {
    // The eyeballs calibrated as the engine does (the person looks at the head), then the gaze
    // measured at later times with the pose carried by the person's true head motion.
    FaceModel m = *a.model;
    const bool cal = CalibrateEyeballs(&m, ToGrey(im.left), ToGrey(im.right), cams,
                                       a.world_from_model, cams.Midpoint());
    const Eigen::Isometry3d head_from_model =
        st.person.world_from_head.inverse() * a.world_from_model;
    const Eigen::Vector3d re = head_from_model.inverse() * pm.RightEyeCentre(),
                          le = head_from_model.inverse() * pm.LeftEyeCentre();
    std::printf(
        "eyeballs calibrated %d: right %.1f mm, left %.1f mm from the truth (before %.1f, %.1f)\n",
        cal, (m.right_eyeball_m - re).norm() * 1000, (m.left_eyeball_m - le).norm() * 1000,
        (a.model->right_eyeball_m - re).norm() * 1000,
        (a.model->left_eyeball_m - le).norm() * 1000);
    for (double t2 = 1.0; t2 <= 8.01; t2 += 0.5) {
      const sim::WorldState s2 = world.StateAt(t2);
      const Eigen::Isometry3d wfm = s2.person.world_from_head * head_from_model;
      const Eigen::Vector3d f2 =
          s2.person.world_from_head *
          (0.5 * (pm.Features()[kRightEyeInner] + pm.Features()[kLeftEyeInner]));
      const JointState q2 = SolveFixationIk(kin, f2).joints;
      const sim::StereoImages im2 = rig.Render(t2, q2, zoom, 11);
      const StereoCameras c2 = StereoCameras::FromHead(kin, q2, rig.Intrinsics(Eye::kLeft, zoom),
                                                       rig.Intrinsics(Eye::kRight, zoom));
      const GazeMeasurement g = MeasureGaze(ToGrey(im2.left), ToGrey(im2.right), c2, m, wfm);
      const GazeMeasurement g0 =
          MeasureGaze(ToGrey(im2.left), ToGrey(im2.right), c2, *a.model, wfm);
      const Eigen::Vector3d truth = s2.person.GazeDirection();
      auto err = [&](const GazeMeasurement& x) {
        return x.valid ? std::acos(std::clamp(x.direction.dot(truth), -1.0, 1.0)) * 180 / M_PI
                       : -1.0;
      };
      std::printf("  t=%.1f gaze error %.2f deg (uncalibrated %.2f)\n", t2, err(g), err(g0));
    }
  }
  if (!out_dir.empty()) {
    cv::imwrite(out_dir + "/left.png", im.left);
    cv::imwrite(out_dir + "/right.png", im.right);
    const cv::Mat lg = ToGrey(im.left), rg = ToGrey(im.right);
    for (int f = 0; f < kNumFaceFeatures; ++f) {
      const StereoFeature& sf = a.features[f];
      const int h = 12;
      cv::Mat l, r;
      cv::getRectSubPix(lg, {2 * h + 1, 2 * h + 1}, cv::Point2f(sf.left_px.x(), sf.left_px.y()), l);
      cv::getRectSubPix(rg, {2 * h + 1, 2 * h + 1}, cv::Point2f(sf.right_px.x(), sf.right_px.y()),
                        r);
      cv::Mat both;
      cv::hconcat(l, r, both);
      cv::resize(both, both, {}, 8, 8, cv::INTER_NEAREST);
      cv::imwrite(out_dir + "/" + FaceFeatureName(f) + ".png", both);
    }
  }
  return 0;
}
