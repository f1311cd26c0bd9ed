// Gaze from the camera images (issue 7): the stereo face tracker and eye gaze behind the engine's
// GazeSource interface, so the behaviour runs from the images alone.
//  - No model yet: automatic acquisition (dlib) every acquire_interval_s; the person is taken to
//    look at the head meanwhile (the usual "look at the camera" start), which calibrates the
//    eyeball centres on the cameras' midpoint. An attempt that found the face but could not match
//    all six features (a small face at zoom 1) passes the face's position on, so the head zooms
//    in before the next attempt.
//  - Tracking: one FaceTracker step and one gaze measurement per frame, turned into a GazeSample
//    at the frame's time (origin: midway between the eyeball centres).
//  - Re-acquisition at high resolution: a model cut from a small face (zoom 1) is acquired again
//    once the behaviour has zoomed in and the person looks at the head.
// Every frame's result is passed to an observer (the report, the GUI). Not thread-safe: the vision
// thread calls OnFrame then SamplesUntil.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/estimation/gaze_smoother.h"
#include "core/geometry/head_kinematics.h"
#include "core/geometry/stereo_zoom_camera.h"
#include "core/pipeline/gaze_source.h"
#include "core/vision/eye_gaze.h"
#include "core/vision/face_tracker.h"

namespace ag {

struct VisionGazeOptions {
  FaceAcquisitionOptions acquisition;
  FaceTrackerOptions tracker;
  EyeGazeOptions eyes;
  GazeSmootherOptions smoothing;
  double acquire_interval_s = 0.5;  // between acquisition attempts while there is no model
  // A model whose outer eye corners were closer than this in the image (px at 320 px width) is
  // acquired again once they are 1.5 times as far apart (the zoom came in) ...
  double reacquire_below_eye_px = 40.0;
  // ... and the measured gaze points within this of the head (the person looks at it).
  double look_at_head_deg = 16.0;
  // While the track is lost, the whole-face template's face position keeps the head on the face
  // only within this of where the face was last tracked.
  double face_guess_radius_m = 0.15;
  // A track recovered after a loss counts (gaze samples, the face's position) only once it has
  // held this many consecutive frames: a false recovery seldom survives the next frames.
  int confirm_frames = 3;
  // Lost this long: dlib finds the face again and a new model is acquired from this frame, keeping
  // the old model's eyeball calibration (the person need not look at the head; both models share
  // the frame the eye corners define). Tried every acquire_interval_s. 0: never.
  double redetect_after_s = 1.5;
  // The eyeballs are calibrated on the acquisition frame and on the frames tracked within
  // eye_calibration_window_s after it on which the person still looks at the head (the measured
  // gaze within look_at_head_deg), eye_calibration_frames in all at most; the model keeps the
  // median of those calibrations (per coordinate in the model frame, and the iris's half-angle).
  // A loss or a recovery ends the calibration early. One frame's calibration on look_at_cup, at 12
  // acquisition times with the true pose, left the later gaze 0.5-1.1 deg off on 10 and 2.0-2.5
  // deg on 2 (an eyeball 0.6-0.7 mm off; bench/acquisition_probe with AG_PROBE_GAZE=1). 1: the
  // acquisition frame only.
  int eye_calibration_frames = 7;
  double eye_calibration_window_s = 0.5;
  // A new model's points are re-measured on its acquisition frame by the tracker's own search
  // (FaceTracker::AnchorModel), and again (a new generation) once the face is tracked at another
  // size: when the outer eye corners are more than anchor_size_change apart (relative) from where
  // the points were last measured, the zoom has been still for anchor_still_frames frames (changing
  // by less than anchor_still_zoom a frame), and every feature is seen within anchor_view_deg of
  // the direction its patch was cut from. The sub-pixel biases of the stereo match change with the
  // image size (the model cut at 47 px between the eyes and tracked at 60 px: a still face 0.6-1.2
  // deg from its acquisition pose).
  bool anchor_model = true;
  double anchor_size_change = 0.1;
  int anchor_still_frames = 5;
  double anchor_still_zoom = 0.003;
  double anchor_view_deg = 10.0;
  bool Check() const;
};

struct FaceObservation {
  double t_s = 0.0;
  FaceTrackState state = FaceTrackState::kInitialising;
  bool pose_valid = false;
  Eigen::Isometry3d world_from_model = Eigen::Isometry3d::Identity();
  double reliability = 0.0;
  bool recovered = false;
  bool confirming = false;              // tracked, but not yet confirmed since a recovery
  bool acquired = false;                // a (new) model was acquired on this frame
  // An acquisition attempt on this frame failed: why (kNone otherwise), and the message.
  AcquisitionFailure acquisition_failure = AcquisitionFailure::kNone;
  std::string acquisition_error;
  bool anchored = false;                // the model's points were re-measured (a new generation)
  int model_generation = 0;             // 0: no model yet; +1 per acquisition
  std::optional<GazeMeasurement> gaze;  // raw, this frame
  std::optional<GazeSample> sample;     // smoothed, as the engine gets it
  std::array<Eigen::Vector2d, kNumFaceFeatures> left_px;  // tracked features (pose_valid)
};

class VisionGazeSource : public GazeSource {
 public:
  VisionGazeSource(const HeadKinematics& kinematics, const StereoZoomCamera& cameras,
                   const VisionGazeOptions& options = {});
  ~VisionGazeSource() override;

  void OnFrame(const StereoFrame& frame) override;
  std::vector<GazeSample> SamplesUntil(double t_s) override;
  std::string Name() const override { return "vision"; }
  std::optional<FaceView> Face() const override { return view_; }

  void SetObserver(std::function<void(const FaceObservation&)> observer) {
    observer_ = std::move(observer);
  }
  // Starts from a saved or clicked model instead of acquiring one.
  void SetModel(const FaceModel& model);
  const FaceModel* Model() const { return tracker_ ? &tracker_->Model() : nullptr; }

 private:
  // Grey images.
  // A new model tracked from its acquisition pose (a new generation).
  void StartModel(const FaceModel& model, const Eigen::Isometry3d& world_from_model,
                  const cv::Mat& left, const cv::Mat& right, const StereoCameras& cameras,
                  FaceObservation* obs);
  // Re-measures the model's points on this tracked frame when the face's size has changed
  // (anchor_* options).
  bool MaybeAnchor(double t_s, const cv::Mat& left, const cv::Mat& right,
                   const StereoCameras& cameras, const FaceTrackResult& r);
  // Tracks the frame a model was just acquired on from the acquisition's pose: the observation
  // gets the new model's own pose (its frame differs from the last model's).
  FaceTrackResult TrackAcquisitionFrame(const cv::Mat& left, const cv::Mat& right,
                                        const StereoCameras& cameras, FaceObservation* obs);
  bool Redetect(const cv::Mat& left, const cv::Mat& right, const StereoCameras& cameras,
                FaceObservation* obs);
  bool Acquire(const cv::Mat& left, const cv::Mat& right, const StereoCameras& cameras,
               FaceObservation* obs);
  // One frame's eyeball calibration (a copy of the model with its eyeballs calibrated); the
  // calibration is finished once eye_calibration_frames are in.
  void AddEyeCalibration(const FaceModel& calibrated);
  // Applies the median of the calibrations so far to the tracked model and stops calibrating.
  void FinishEyeCalibration();

  HeadKinematics kinematics_;
  StereoZoomCamera cameras_;
  VisionGazeOptions options_;
  std::unique_ptr<FaceLandmarkDetector> detector_;  // loaded on first use (about a second)
  std::optional<FaceTracker> tracker_;
  std::optional<FaceView> view_;  // of the last frame (before a model: the acquisition's status)
  double model_eye_px_ = 0.0;     // outer-eye distance in the image the model was cut from
  double anchored_eye_px_ = 0.0;  // ... and where its points were last measured
  double last_zoom_ = -1.0;
  int still_zoom_frames_ = 0;
  double last_attempt_s_ = -1e9;
  // The last failed acquisition's face (its matched eye corners): passed on without a gaze, so
  // the behaviour keeps the face in view and zooms in for the next attempt.
  std::optional<Eigen::Vector3d> acquisition_face_m_;
  std::optional<Eigen::Vector3d> last_face_m_;
  FaceView acquisition_view_;  // the attempts and the last failure, shown until a model comes
  // The current model's eyeball calibrations so far (model frame: right, left centre; the iris
  // half-angles), until eye_calibration_frames are in.
  struct EyeCalibrationSample {
    std::array<Eigen::Vector3d, 2> centres;
    std::array<double, 2> angles;
  };
  std::vector<EyeCalibrationSample> eye_calibrations_;
  bool calibrating_eyes_ = false;
  double calibration_start_s_ = 0.0;
  int streak_ = 0;  // consecutive tracked frames since the last loss
  std::optional<double> lost_since_s_;
  std::optional<Eigen::Isometry3d> confirmed_pose_;  // the last confirmed tracked pose
  int generation_ = 0;
  GazeSmoother smoother_;
  std::vector<GazeSample> pending_;
  std::function<void(const FaceObservation&)> observer_;
};

}  // namespace ag
