// The calibration procedure, shared by the CLI, the simulator and (later) the wizard: views of a
// board gathered per camera, zoom and station (by a CalibrationCapture that moves the zoom and
// grabs stereo frames, or from folders), then each camera's zoom calibration with its held-out
// check and coverage, and the stereo extrinsics at the widest zoom. Not thread-safe per object;
// the functions have no shared state.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/calibration/hand_eye.h"
#include "core/calibration/stereo_calibration.h"
#include "core/calibration/zoom_calibration.h"

namespace ag::calib {

// One camera's views: usable views per zoom (stations set when the board stood still while the
// zoom stepped), and the detections of a zoom sweep in zoom order (empty without one).
struct CameraViews {
  std::vector<ZoomLevelViews> levels;
  std::vector<BoardDetection> sweep;
  cv::Size image_size;
};

struct Rejection {
  std::string camera, view, reason;
};

// Something that shows the board to the head: moves between board stations, sets the zoom and
// grabs a stereo pair (the simulator; a live head with an operator).
class CalibrationCapture {
 public:
  virtual ~CalibrationCapture() = default;
  virtual int StationCount() const = 0;
  virtual void GoToStation(int station) = 0;
  virtual void SetZoom(double zoom) = 0;
  virtual std::array<cv::Mat, 2> Grab() = 0;  // left, right
  // For the kinematic calibration: moves the head to `target`, waits until it stands still, and
  // returns what the encoders read there; nullopt when this capture cannot move the head.
  virtual std::optional<JointState> MoveJoints(const JointState& target) {
    (void)target;
    return std::nullopt;
  }
  // The joints at which the head sees the board's station squarely (the plan's home).
  virtual std::optional<JointState> HomeJoints(int station) const {
    (void)station;
    return std::nullopt;
  }
};

struct CapturePlan {
  std::vector<double> zooms = PaperZoomFactors(10);  // the calibrated zooms, increasing
  int sweep_station = 0;  // the station at which the zoom sweeps (-1: no sweep)
  int sweep_steps = 16;   // zooms of the sweep, geometric from the first to the last of `zooms`
  bool Check() const;
};

struct Captured {
  CameraViews left, right;
  std::vector<Rejection> rejected;
  int frames = 0;
};

// Every stereo frame a capture function grabs, for whoever keeps them (calibrate --export-views).
struct CapturedFrame {
  // kKinematicCheck: a view of the kinematic check (KinematicCheckJoints at KinematicCheckZooms)
  enum class Kind { kView, kSweep, kKinematic, kKinematicCheck } kind = Kind::kView;
  int station = 0;
  double zoom = 1.0;
  int index = 0;      // the sweep's step, or the kinematic (check) joint state's index
  JointState joints;  // kKinematic, kKinematicCheck: the encoders' reading
};
using FrameSink = std::function<void(const CapturedFrame&, const std::array<cv::Mat, 2>&)>;

// Visits every station, takes a view at every zoom of the plan (and the sweep at its station),
// detects the board in both images. Views without the board are listed in `rejected`.
Captured CaptureViews(CalibrationCapture& capture, const BoardSpec& spec, const CapturePlan& plan,
                      const DetectOptions& detect = {}, const FrameSink& sink = {});

struct CameraCalibrationResult {
  ZoomCalibration zoom;
  std::vector<Rejection> dropped;       // misdetected views and corners left out
  CameraViews views;                    // the views used: the input without them
  std::vector<double> held_out_rms_px;  // per zoom; nan with fewer than 8 views
  Coverage coverage;                    // of the widest zoom's views
};

// The zoom centre from the sweep (when there is one), misdetected views and corners screened out
// per zoom, the zoom calibration, and per zoom the RMS of views left out of the fit in four folds.
CameraCalibrationResult CalibrateCameraViews(const CameraViews& views, const BoardSpec& spec,
                                             const MonoCalibrationOptions& options, double zoom_max,
                                             const std::string& camera = "");

// Joint states for the kinematic calibration around `home` (the head fixating the still board):
// pan at 0, +-1 and +-2 steps with both vergences turned back by as much (the cameras keep their
// directions while their centres travel), at tilt 0 and +-1 step; at each, the cameras as they
// are, turned together by one vergence step, and turned toward or away from each other: 45 states
// in which every joint moves and the board stays in view. The defaults suit a board about 1 m
// away filling a third of a 60 deg view.
std::vector<JointState> KinematicJointPlan(const JointState& home, double pan_step_rad = 0.13,
                                           double tilt_step_rad = 0.14,
                                           double vergence_step_rad = 0.09);

struct KinematicCaptured {
  std::vector<KinematicView> left, right;  // paired: the same joint state at the same index
  std::vector<Rejection> rejected;
};

// At `station` and `zoom`, moves the head through `joints` and takes a stereo view at each, with
// the encoders' reading. A joint state whose board is not found in both images is rejected (the
// pair stays paired). Throws std::runtime_error when the capture cannot move the head.
KinematicCaptured CaptureKinematicViews(CalibrationCapture& capture, const BoardSpec& spec,
                                        int station, double zoom,
                                        const std::vector<JointState>& joints,
                                        const DetectOptions& detect = {},
                                        const FrameSink& sink = {});

// The kinematic check at new joint angles and zooms: after a station's joint plan, with the board
// still where it stood, the head takes stereo views at joint states between the plan's (pan
// +0.5 and -1.5 steps, +1.5 with tilt, with the vergences turned back so that the cameras keep
// their directions; the cameras turned toward each other by half a vergence step) at zooms
// between the calibrated ones (the geometric midpoints after the first, a third and two thirds
// of `zooms`; none with fewer than two zooms). None of these is used in any fit.
std::vector<JointState> KinematicCheckJoints(const JointState& home, double pan_step_rad = 0.13,
                                             double tilt_step_rad = 0.14,
                                             double vergence_step_rad = 0.09);
std::vector<double> KinematicCheckZooms(const std::vector<double>& zooms);

// The views of one check zoom: `left[i]` and `right[i]` taken at the same joint state.
struct ZoomCheckViews {
  double zoom = 1.0;
  std::vector<KinematicView> left, right;
};
// At `station` (where CaptureKinematicViews has just been: the board has not moved, so this does
// not go to the station again) and each of `zooms`, moves the head through `joints` and takes a
// stereo view at each. Rejections as CaptureKinematicViews; throws as it does.
std::vector<ZoomCheckViews> CaptureKinematicChecks(CalibrationCapture& capture,
                                                   const BoardSpec& spec, int station,
                                                   const std::vector<double>& zooms,
                                                   const std::vector<JointState>& joints,
                                                   std::vector<Rejection>* rejected,
                                                   const DetectOptions& detect = {},
                                                   const FrameSink& sink = {});

// Kinematic views split for the fit and its check: at each station every fifth joint state (the
// third, the eighth, ...) is left out of the fit, its stereo pair kept to check it; the views at
// other zooms check it there.
struct KinematicSet {
  std::vector<KinematicView> fit, check_left, check_right;
  std::vector<ZoomCheckViews> zoom_checks;  // by increasing zoom
  std::vector<int> stations;
};
// Adds one station's stereo views, `left[i]` and `right[i]` taken at the same joint state.
void AddKinematicStation(int station, const std::vector<KinematicView>& left,
                         const std::vector<KinematicView>& right, KinematicSet* set);
// Adds one station's views of the check at `zoom` (merged with the other stations' at a zoom
// within 0.1 % of it).
void AddZoomCheck(int station, double zoom, const std::vector<KinematicView>& left,
                  const std::vector<KinematicView>& right, KinematicSet* set);

// The hand-eye fit (CalibrateHandEye from the default head) and its checks on the views left
// out: their RMS through the fitted head (nan without any), the epipolar and triangulation errors
// of their stereo pairs. Throws std::runtime_error as CalibrateHandEye does.
// With the cameras' zoom models, the views at other zooms are checked too, each camera's
// intrinsics taken from its model at the check's zoom: the engine's recomputation of the
// extrinsics from the joints and the zoom (StereoCameras::FromHead) at states no fit has seen.
struct ZoomCheckResult {
  double zoom = 1.0;
  KinematicValidation check;  // epipolar and triangulation errors of the stereo pairs
  int views = 0;
  double rms_px = 0.0;  // the views' reprojection through the fitted head (nan without any)
};
struct KinematicFit {
  HandEyeResult result;
  KinematicValidation check;
  int held_out_views = 0;
  double held_out_rms_px = 0.0;
  std::vector<ZoomCheckResult> zoom_checks;  // one per set.zoom_checks when models were given
};
KinematicFit FitKinematicSet(const KinematicSet& set,
                             const std::array<CameraIntrinsics, 2>& intrinsics,
                             const std::array<const ZoomCameraModel*, 2>& zoom_models = {});
// The largest epipolar RMS a check at `zoom` may have, for a fit at `fit_zoom` whose views may
// reproject at `max_rms_px`: twice that (as the joint states left out of the fit), scaled by the
// magnification (an error in angle grows with it in pixels).
double ZoomCheckBoundPx(double zoom, double fit_zoom, double max_rms_px);
// True when the check has no pair (nothing to judge) or is within ZoomCheckBoundPx.
bool ZoomCheckPasses(const ZoomCheckResult& check, double fit_zoom, double max_rms_px);

// Stereo pairs at the widest zoom: left and right views of the same station (or, without
// stations, the same index).
std::vector<StereoPair> WidestZoomPairs(const CameraViews& left, const CameraViews& right);

}  // namespace ag::calib
