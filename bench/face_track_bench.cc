// The stereo face tracker's per-frame cost at 320x240 (head_pose_sweep, zoom 3, the head fixating
// the face; frames 1-89: still, then the start of a 30 deg turn): one tracking step (six features
// searched in the left image, stereo-matched in the right, the pose fitted) with and without the
// per-patch tilt search, the recovery search (from nothing, and after a loss with the face where
// it was), and the BGR-to-grey conversion of one stereo pair as the baseline
// every frame pays anyway; and the eye gaze on the tracked poses, by the eyeball-model fit (the
// default) and by the older dark-disc method. One OpenCV thread (one core). The issue aims at >=
// 1000 frames/s for the tracking step; the paper took 30 ms. Compare the rows of one run:
//   ./build/bench/face_track_bench --benchmark_min_time=0.5
#include <benchmark/benchmark.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include <vector>

#include "core/geometry/head_ik.h"
#include "core/sim/stereo_rig.h"
#include "core/vision/eye_gaze.h"
#include "core/vision/face_tracker.h"

namespace ag {
namespace {

struct Sequence {
  std::vector<cv::Mat> left, right, left_bgr, right_bgr;
  std::vector<StereoCameras> cameras;
  FaceModel model;  // eyeballs calibrated on frame 0 (the person looks at the head)
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> poses;  // tracked, per frame (identity where lost)
};

const Sequence& Frames() {
  static const Sequence seq = [] {
    Sequence out;
    const sim::Scenario s =
        sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/head_pose_sweep.json");
    const sim::World world(s, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
    const HeadKinematics kin = sim::ScenarioKinematics(s);
    sim::StereoRig rig(world, kin, sim::ScenarioCamera(s));
    const CameraIntrinsics k = rig.Intrinsics(3.0);
    for (int i = 0; i < 90; ++i) {
      const double t = i / s.frame_rate_hz;
      const IkResult ik = SolveFixationIk(kin, world.StateAt(t).person.HeadOrigin());
      const sim::StereoImages im = rig.Render(t, ik.joints, 3.0, i);
      out.left_bgr.push_back(im.left);
      out.right_bgr.push_back(im.right);
      out.left.push_back(ToGrey(im.left));
      out.right.push_back(ToGrey(im.right));
      out.cameras.push_back(StereoCameras::FromHead(kin, ik.joints, k, k));
    }
    const FaceLandmarkDetector detector;
    const FaceAcquisition a =
        AcquireFaceModel(out.left_bgr[0], out.right_bgr[0], out.cameras[0], detector);
    if (!a.model) throw std::runtime_error("acquisition failed: " + a.error);
    out.model = *a.model;
    out.start = a.world_from_model;
    CalibrateEyeballs(&out.model, out.left[0], out.right[0], out.cameras[0], out.start,
                      world.RobotHeadPoint());
    FaceTracker tracker(out.model);
    tracker.StartAt(out.start);
    out.poses.push_back(out.start);
    for (std::size_t i = 1; i < out.left.size(); ++i) {
      const FaceTrackResult r = tracker.Process(out.left[i], out.right[i], out.cameras[i]);
      out.poses.push_back(r.pose_valid ? r.world_from_model : Eigen::Isometry3d::Identity());
    }
    return out;
  }();
  return seq;
}

void TrackStep(benchmark::State& state, double tilt_step_deg, bool refine_on_pixels = true,
               bool stereo_refine_lk = true) {
  cv::setNumThreads(1);
  const Sequence& seq = Frames();
  FaceTrackerOptions options;
  options.tilt_step_deg = tilt_step_deg;
  options.refine_on_pixels = refine_on_pixels;
  options.stereo_refine_lk = stereo_refine_lk;
  FaceTracker tracker(seq.model, options);
  tracker.StartAt(seq.start);
  std::size_t i = 1;
  long lost = 0;
  for (auto _ : state) {
    const FaceTrackResult r = tracker.Process(seq.left[i], seq.right[i], seq.cameras[i]);
    if (!r.pose_valid) ++lost;
    if (++i == seq.left.size()) {
      state.PauseTiming();
      i = 1;
      tracker.StartAt(seq.start);
      state.ResumeTiming();
    }
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["lost"] = static_cast<double>(lost);
}

void BM_TrackStep(benchmark::State& state) { TrackStep(state, FaceTrackerOptions().tilt_step_deg); }
void BM_TrackStepNoTiltSearch(benchmark::State& state) { TrackStep(state, 0.0); }
// Without the Lucas-Kanade step of the stereo match: what it costs.
void BM_TrackStepNoStereoLk(benchmark::State& state) {
  TrackStep(state, FaceTrackerOptions().tilt_step_deg, true, false);
}
// The spring fit alone: what the pose refinement on the pixels costs.
void BM_TrackStepSpringFitOnly(benchmark::State& state) {
  TrackStep(state, FaceTrackerOptions().tilt_step_deg, false);
}

// The recovery search from nothing (a fresh tracker: the whole-face template at 10 scales, then
// the features along their epipolar lines), and after a loss with the face still where it was
// last tracked (tracked again from the last pose first).
void BM_Recovery(benchmark::State& state) {
  cv::setNumThreads(1);
  const Sequence& seq = Frames();
  long found = 0;
  for (auto _ : state) {
    state.PauseTiming();
    FaceTracker tracker(seq.model);
    state.ResumeTiming();
    const FaceTrackResult r = tracker.Process(seq.left[10], seq.right[10], seq.cameras[10]);
    if (r.recovered) ++found;
  }
  state.counters["found"] = static_cast<double>(found) / state.iterations();
}

void BM_RecoveryFromLastPose(benchmark::State& state) {
  cv::setNumThreads(1);
  const Sequence& seq = Frames();
  FaceTracker tracker(seq.model);
  tracker.StartAt(seq.poses[10]);
  long found = 0;
  for (auto _ : state) {
    tracker.Lose();
    const FaceTrackResult r = tracker.Process(seq.left[10], seq.right[10], seq.cameras[10]);
    if (r.recovered) ++found;
  }
  state.counters["found"] = static_cast<double>(found) / state.iterations();
}

void EyeGaze(benchmark::State& state, bool fit) {
  cv::setNumThreads(1);
  const Sequence& seq = Frames();
  EyeGazeOptions options;
  options.fit_eye_model = fit;
  std::size_t i = 0;
  long valid = 0;
  for (auto _ : state) {
    const GazeMeasurement g =
        MeasureGaze(seq.left[i], seq.right[i], seq.cameras[i], seq.model, seq.poses[i], options);
    if (g.valid) ++valid;
    i = (i + 1) % seq.left.size();
  }
  state.counters["valid"] = static_cast<double>(valid) / state.iterations();
}
void BM_EyeGazeModelFit(benchmark::State& state) { EyeGaze(state, true); }
void BM_EyeGazeDarkDisc(benchmark::State& state) { EyeGaze(state, false); }

void BM_GreyConversionBaseline(benchmark::State& state) {
  cv::setNumThreads(1);
  const Sequence& seq = Frames();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ToGrey(seq.left_bgr[i]));
    benchmark::DoNotOptimize(ToGrey(seq.right_bgr[i]));
    i = (i + 1) % seq.left_bgr.size();
  }
}

BENCHMARK(BM_GreyConversionBaseline)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TrackStep)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TrackStepNoTiltSearch)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TrackStepNoStereoLk)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TrackStepSpringFitOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Recovery)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RecoveryFromLastPose)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EyeGazeModelFit)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EyeGazeDarkDisc)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace ag

BENCHMARK_MAIN();
