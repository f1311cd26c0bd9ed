#include "core/pipeline/vision_gaze_source.h"

#include <algorithm>
#include <cmath>

#include "core/util/check.h"
#include "core/util/logging.h"

namespace ag {

namespace {

// The tracker's matches as the stereo view draws them.
void ShowFeatures(const FaceTrackResult& r, FaceView* view) {
  view->reliability = r.reliability;
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    const FaceTrackFeature& tf = r.features[f];
    view->features[f] = {tf.match.valid, tf.match.left_px, tf.match.right_px,
                         tf.inlier ? tf.weight : 0.0};
  }
}

double OuterEyePx(const StereoCameras& cameras, const FaceModel& model,
                  const Eigen::Isometry3d& world_from_model) {
  const auto a =
      cameras.Project(Eye::kLeft, world_from_model * model.features[kRightEyeOuter].position_m);
  const auto b =
      cameras.Project(Eye::kLeft, world_from_model * model.features[kLeftEyeOuter].position_m);
  return a && b ? (*a - *b).norm() : 0.0;
}

}  // namespace

bool VisionGazeOptions::Check() const {
  return acquisition.Check() && tracker.Check() && eyes.Check() && smoothing.Check() &&
         acquire_interval_s >= 0 && reacquire_below_eye_px >= 0 && look_at_head_deg > 0 &&
         eye_calibration_frames >= 1 && eye_calibration_window_s >= 0 && confirm_frames >= 1 &&
         redetect_after_s >= 0;
}

VisionGazeSource::VisionGazeSource(const HeadKinematics& kinematics,
                                   const StereoZoomCamera& cameras,
                                   const VisionGazeOptions& options)
    : kinematics_(kinematics), cameras_(cameras), options_(options), smoother_(options.smoothing) {
  THROW_CHECK_MSG(options_.Check(), "vision gaze: options out of range");
}

VisionGazeSource::~VisionGazeSource() = default;

void VisionGazeSource::SetModel(const FaceModel& model) {
  calibrating_eyes_ = false;  // a given model keeps its own eyeball calibration
  eye_calibrations_.clear();
  tracker_.emplace(model, options_.tracker);
  model_eye_px_ = 1e9;     // a given model is never replaced automatically ...
  anchored_eye_px_ = 0.0;  // ... but its points are measured on the first frame that allows it
  ++generation_;
  smoother_.Reset();
}

void VisionGazeSource::StartModel(const FaceModel& model, const Eigen::Isometry3d& world_from_model,
                                  const cv::Mat& left, const cv::Mat& right,
                                  const StereoCameras& cameras, FaceObservation* obs) {
  tracker_.emplace(model, options_.tracker);
  tracker_->StartAt(world_from_model);
  model_eye_px_ = OuterEyePx(cameras, model, world_from_model);
  anchored_eye_px_ = model_eye_px_;
  if (options_.anchor_model && model_eye_px_ >= options_.reacquire_below_eye_px)
    tracker_->AnchorModel(left, right, cameras);
  ++generation_;
  smoother_.Reset();
  obs->acquired = true;
}

bool VisionGazeSource::Acquire(const cv::Mat& left, const cv::Mat& right,
                               const StereoCameras& cameras, FaceObservation* obs) {
  if (!detector_) detector_ = std::make_unique<FaceLandmarkDetector>();
  FaceAcquisition a = AcquireFaceModel(left, right, cameras, *detector_, options_.acquisition);
  acquisition_face_m_.reset();
  FaceView& v = acquisition_view_;
  ++v.acquisition_attempts;
  if (v.first_attempt_s < 0) v.first_attempt_s = obs->t_s;
  if (v.face_first_seen_s < 0 && AcquisitionFoundFace(a.failure)) v.face_first_seen_s = obs->t_s;
  v.last_failure = a.failure;
  v.last_error = a.error;
  if (!a.model) {
    obs->acquisition_failure = a.failure;
    obs->acquisition_error = a.error;
    AG_LOG(INFO) << "face acquisition (zoom " << last_zoom_ << ", face box "
                 << a.face_box_left.width << " px): " << a.error;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (int f : {kRightEyeOuter, kRightEyeInner, kLeftEyeInner, kLeftEyeOuter})
      if (a.features[f].valid && a.features[f].point_m.allFinite())
        sum += a.features[f].point_m, ++n;
    if (n >= 2) acquisition_face_m_ = sum / n;
    return false;
  }
  // The person looks at the head while being acquired: calibrate the eyeballs on it (and on the
  // next frames: eye_calibration_frames).
  eye_calibrations_.clear();
  calibrating_eyes_ = false;
  const bool calibrated = CalibrateEyeballs(&*a.model, left, right, cameras, a.world_from_model,
                                            cameras.Midpoint(), options_.eyes);
  if (!calibrated) {
    AG_LOG(INFO) << "face acquisition: eyeballs not calibrated (no pupils found)";
  }
  StartModel(*a.model, a.world_from_model, left, right, cameras, obs);
  calibrating_eyes_ = options_.eye_calibration_frames > 1;
  calibration_start_s_ = obs->t_s;
  if (calibrated) AddEyeCalibration(*a.model);
  AG_LOG(INFO) << "face model acquired at t = " << obs->t_s << " s (generation " << generation_
               << ", outer eye corners " << model_eye_px_ << " px apart)";
  return true;
}

void VisionGazeSource::AddEyeCalibration(const FaceModel& calibrated) {
  const EyeCalibrationSample sample{{calibrated.right_eyeball_m, calibrated.left_eyeball_m},
                                    calibrated.iris_angle_rad};
  if (sample.centres[0].allFinite() && sample.centres[1].allFinite() &&
      std::isfinite(sample.angles[0]) && std::isfinite(sample.angles[1]))
    eye_calibrations_.push_back(sample);
  if (static_cast<int>(eye_calibrations_.size()) >= options_.eye_calibration_frames)
    FinishEyeCalibration();
}

void VisionGazeSource::FinishEyeCalibration() {
  const bool was_calibrating = calibrating_eyes_;
  calibrating_eyes_ = false;
  if (!was_calibrating || eye_calibrations_.empty() || !tracker_) return;
  // The median per coordinate (the upper middle one of an even count).
  auto median = [&](auto get) {
    std::vector<double> v;
    for (const auto& c : eye_calibrations_) v.push_back(get(c));
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  std::array<Eigen::Vector3d, 2> centres;
  std::array<double, 2> angles;
  for (int e = 0; e < 2; ++e) {
    for (int i = 0; i < 3; ++i)
      centres[e][i] = median([&](const EyeCalibrationSample& c) { return c.centres[e][i]; });
    angles[e] = median([&](const EyeCalibrationSample& c) { return c.angles[e]; });
  }
  tracker_->SetEyeballs(centres[0], centres[1], angles);
  AG_LOG(INFO) << "eyeballs calibrated on " << eye_calibrations_.size() << " frames";
  eye_calibrations_.clear();
}

bool VisionGazeSource::MaybeAnchor(double t_s, const cv::Mat& left, const cv::Mat& right,
                                   const StereoCameras& cameras, const FaceTrackResult& r) {
  if (!options_.anchor_model || !r.pose_valid || r.recovered ||
      still_zoom_frames_ < options_.anchor_still_frames ||
      model_eye_px_ < options_.reacquire_below_eye_px)  // a small model is acquired again instead
    return false;
  const FaceModel& model = tracker_->Model();
  const double eye_px = OuterEyePx(cameras, model, r.world_from_model);
  if (std::abs(eye_px / anchored_eye_px_ - 1.0) <= options_.anchor_size_change) return false;
  const Eigen::Isometry3d model_from_world = r.world_from_model.inverse();
  const Eigen::Vector3d camera_m = model_from_world * cameras.world_from_left.translation();
  const double max_cos = std::cos(options_.anchor_view_deg * M_PI / 180.0);
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    const FaceFeatureModel& fm = model.features[f];
    if (!r.features[f].inlier) return false;
    if ((camera_m - fm.position_m).normalized().dot(fm.view_m.normalized()) < max_cos) return false;
  }
  // Any point moved is a new model (a feature not matched again keeps its older point).
  if (tracker_->AnchorModel(left, right, cameras) == 0) return false;
  anchored_eye_px_ = eye_px;
  ++generation_;
  AG_LOG(INFO) << "face model points measured again at t = " << t_s << " s (generation "
               << generation_ << ", outer eye corners " << eye_px << " px apart)";
  return true;
}

FaceTrackResult VisionGazeSource::TrackAcquisitionFrame(const cv::Mat& left, const cv::Mat& right,
                                                        const StereoCameras& cameras,
                                                        FaceObservation* obs) {
  streak_ = options_.confirm_frames;  // a fresh model is its own confirmation
  confirmed_pose_.reset();
  const FaceTrackResult r = tracker_->Process(left, right, cameras);
  obs->pose_valid = r.pose_valid;
  obs->world_from_model = r.world_from_model;
  obs->reliability = r.reliability;
  obs->state = r.state;
  return r;
}

bool VisionGazeSource::Redetect(const cv::Mat& left, const cv::Mat& right,
                                const StereoCameras& cameras, FaceObservation* obs) {
  if (!detector_) detector_ = std::make_unique<FaceLandmarkDetector>();
  // Lost for long, the head may be looking anywhere (at the table, a skin-coloured wall): only a
  // full-score detection, no weak candidates.
  FaceAcquisitionOptions strict = options_.acquisition;
  strict.weak_detection_score = 0.0;
  FaceAcquisition a = AcquireFaceModel(left, right, cameras, *detector_, strict);
  if (!a.model) {
    obs->acquisition_failure = a.failure;
    obs->acquisition_error = a.error;
    return false;
  }
  FinishEyeCalibration();  // the old model's, if one was still going: its eyeballs are kept
  const FaceModel& old = tracker_->Model();
  a.model->right_eyeball_m = old.right_eyeball_m;
  a.model->left_eyeball_m = old.left_eyeball_m;
  a.model->iris_angle_rad = old.iris_angle_rad;
  if (!a.model->Check()) return false;
  StartModel(*a.model, a.world_from_model, left, right, cameras, obs);
  AG_LOG(INFO) << "face found again by dlib at t = " << obs->t_s << " s (generation " << generation_
               << ", eyeball calibration kept)";
  return true;
}

void VisionGazeSource::OnFrame(const StereoFrame& frame) {
  FaceObservation obs;
  obs.t_s = frame.t_s;
  const StereoCameras cameras =
      StereoCameras::FromHead(kinematics_, frame.joints, cameras_.AtZoom(Eye::kLeft, frame.zoom),
                              cameras_.AtZoom(Eye::kRight, frame.zoom));
  const double width_scale = 320.0 / cameras.left.width;
  // Grey once: acquisition, tracking and the gaze all work on grey images.
  const cv::Mat left = ToGrey(frame.left), right = ToGrey(frame.right);
  still_zoom_frames_ =
      last_zoom_ >= 0 && std::abs(frame.zoom - last_zoom_) < options_.anchor_still_zoom
          ? still_zoom_frames_ + 1
          : 0;
  last_zoom_ = frame.zoom;
  if (!tracker_) {
    if (frame.t_s - last_attempt_s_ >= options_.acquire_interval_s) {
      last_attempt_s_ = frame.t_s;
      Acquire(left, right, cameras, &obs);
    }
  }
  // Lost for long: find the face again with dlib.
  if (tracker_ && lost_since_s_ && options_.redetect_after_s > 0 &&
      frame.t_s - *lost_since_s_ >= options_.redetect_after_s &&
      frame.t_s - last_attempt_s_ >= options_.acquire_interval_s) {
    last_attempt_s_ = frame.t_s;
    if (Redetect(left, right, cameras, &obs)) lost_since_s_.reset();
  }
  FaceView view;
  std::optional<Eigen::Vector3d> face_only;  // a face position without a gaze
  if (!tracker_) face_only = acquisition_face_m_;
  if (tracker_ && !obs.acquired) {
    FaceTrackResult r = tracker_->Process(left, right, cameras);
    // A recovery far from where the face was last tracked is another face-like place (after a
    // search the head looks at the table and objects); a person who really moved is found again
    // by dlib (redetect_after_s).
    if (r.pose_valid && r.recovered && last_face_m_ &&
        (r.world_from_model.translation() - *last_face_m_).norm() > options_.face_guess_radius_m) {
      r.pose_valid = false;
      r.state = FaceTrackState::kSearching;
      tracker_->Lose();
    }
    // A whole-face template match counts only near where the face was last tracked (a hand in
    // front of the face matches it too).
    // The template's scale steps are coarse, so its depth is too: compare directions, and keep
    // the last tracked range.
    if (r.face_guess_m && last_face_m_) {
      const Eigen::Vector3d mid = cameras.Midpoint();
      const double range = (*last_face_m_ - mid).norm();
      const Eigen::Vector3d dir = (*r.face_guess_m - mid).normalized();
      const Eigen::Vector3d guess = mid + range * dir;
      if ((guess - *last_face_m_).norm() <= options_.face_guess_radius_m) face_only = guess;
    }
    obs.state = r.state;
    obs.pose_valid = r.pose_valid;
    obs.world_from_model = r.world_from_model;
    obs.reliability = r.reliability;
    obs.recovered = r.recovered;
    for (int f = 0; f < kNumFaceFeatures; ++f) obs.left_px[f] = r.features[f].match.left_px;
    ShowFeatures(r, &view);
    streak_ = r.pose_valid ? (r.recovered ? 1 : streak_ + 1) : 0;
    if (!r.pose_valid && !lost_since_s_) lost_since_s_ = frame.t_s;
    if (r.pose_valid) lost_since_s_.reset();
    if (r.pose_valid && streak_ < options_.confirm_frames) {
      obs.pose_valid = false;
      obs.confirming = true;
    }
    if (r.pose_valid && streak_ >= options_.confirm_frames) {
      confirmed_pose_ = r.world_from_model;
      obs.anchored = MaybeAnchor(frame.t_s, left, right, cameras, r);
    }
    // Lost: a recovery that was not confirmed must not be where the next one starts from.
    if (!r.pose_valid && confirmed_pose_) tracker_->HintLastPose(*confirmed_pose_);
  } else if (tracker_) {
    obs.state = FaceTrackState::kTracking;
    obs.pose_valid = true;
  }
  if (obs.acquired) ShowFeatures(TrackAcquisitionFrame(left, right, cameras, &obs), &view);
  obs.model_generation = generation_;
  if (obs.pose_valid) {
    last_face_m_ = obs.world_from_model.translation();
    const GazeMeasurement g =
        MeasureGaze(left, right, cameras, tracker_->Model(), obs.world_from_model, options_.eyes);
    obs.gaze = g;
    if (g.valid) {
      GazeSample s;
      s.t_s = frame.t_s;
      s.origin_m = g.origin_m;
      s.direction = g.direction;
      s.confidence = std::clamp(g.confidence * obs.reliability, 0.0, 1.0);
      const GazeSample smoothed = smoother_.Add(s);
      obs.sample = smoothed;
      pending_.push_back(smoothed);
      // Re-acquire a small model at high resolution while the person looks at the head.
      const double eye_px = OuterEyePx(cameras, tracker_->Model(), obs.world_from_model);
      const Eigen::Vector3d to_head = (cameras.Midpoint() - g.origin_m).normalized();
      const double off_deg =
          std::acos(std::clamp(to_head.dot(g.direction), -1.0, 1.0)) * 180.0 / M_PI;
      // Still looking at the head shortly after an acquisition: one more eyeball calibration.
      if (calibrating_eyes_ && !obs.acquired && !obs.recovered &&
          frame.t_s - calibration_start_s_ <= options_.eye_calibration_window_s &&
          off_deg <= options_.look_at_head_deg) {
        FaceModel m = tracker_->Model();
        if (CalibrateEyeballs(&m, left, right, cameras, obs.world_from_model, cameras.Midpoint(),
                              options_.eyes))
          AddEyeCalibration(m);
      }
      if (model_eye_px_ * width_scale < options_.reacquire_below_eye_px &&
          eye_px >= 1.5 * model_eye_px_ && off_deg <= options_.look_at_head_deg &&
          still_zoom_frames_ >= options_.anchor_still_frames) {
        FaceObservation again = obs;
        if (Acquire(left, right, cameras, &again)) {
          obs.acquired = true;
          obs.model_generation = generation_;
          ShowFeatures(TrackAcquisitionFrame(left, right, cameras, &obs), &view);
        } else {
          obs.acquisition_failure = again.acquisition_failure;
          obs.acquisition_error = again.acquisition_error;
        }
      }
    }
    if (!g.valid) face_only = obs.world_from_model.translation();
  } else {
    smoother_.Reset();
  }
  if (!obs.sample && face_only) {
    // Confidence 0: the steady-gaze detector skips it; the behaviour still learns where the face
    // is, keeps it in view and zooms in, so the tracker can find it again.
    GazeSample s;
    s.t_s = frame.t_s;
    s.origin_m = *face_only;
    s.direction = (cameras.Midpoint() - *face_only).normalized();
    s.confidence = 0.0;
    pending_.push_back(s);
  }
  // The calibration ends with the window, or when the track is lost or recovered meanwhile.
  if (calibrating_eyes_ && !obs.acquired &&
      (frame.t_s - calibration_start_s_ > options_.eye_calibration_window_s || obs.recovered ||
       (!obs.pose_valid && !obs.confirming)))
    FinishEyeCalibration();
  if (!tracker_) {
    view_ = acquisition_view_;
  } else {
    view.has_model = true;
    view.acquisition_attempts = acquisition_view_.acquisition_attempts;
    view.first_attempt_s = acquisition_view_.first_attempt_s;
    view.face_first_seen_s = acquisition_view_.face_first_seen_s;
    view.state = obs.state;
    view.pose_valid = obs.pose_valid;
    if (obs.gaze)
      for (int e = 0; e < 2; ++e)
        for (int i = 0; i < 2; ++i)
          if (obs.gaze->eyes[e].pupils[i].found)
            view.pupils_px[e][i] = obs.gaze->eyes[e].pupils[i].px;
    view_ = view;
  }
  if (observer_) observer_(obs);
}

std::vector<GazeSample> VisionGazeSource::SamplesUntil(double t_s) {
  std::vector<GazeSample> out;
  std::vector<GazeSample> keep;
  for (const GazeSample& s : pending_) (s.t_s <= t_s + 1e-6 ? out : keep).push_back(s);
  pending_.swap(keep);
  return out;
}

}  // namespace ag
