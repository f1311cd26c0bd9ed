// The calibration wizard's plan and the views it has gathered, without Qt: the steps of the
// capture (a view at every zoom of every board station, and the zoom sweep at its station), the
// text fields of the board page parsed strictly, and per camera and zoom the views taken, their
// board poses and coverage (core/calibration/mono_calibration.h), and whether a new view would
// add to them. Plain values; not thread-safe.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/calibration/procedure.h"

namespace ag {

struct WizardPlan {
  calib::BoardSpec spec;
  std::vector<double> zooms = calib::PaperZoomFactors(10);  // increasing
  std::vector<int> stations;                                // the board stations to visit, in order
  int sweep_station = 0;  // the station of the zoom sweep (-1: no sweep)
  int sweep_steps = 16;   // zooms of the sweep, geometric from the first to the last zoom
  // The kinematic calibration: at each of these stations (after the views) the head moves
  // through the kinematic joint plan around its home (calib::KinematicJointPlan) at the widest
  // zoom and takes a stereo view at each joint state. Empty: no kinematic calibration.
  std::vector<int> move_stations;
  int moves_per_station = 45;  // the joint plan's size
  // The kinematic check: after each move station's joint plan, a stereo view at each of
  // calib::KinematicCheckJoints at each of these zooms (new joint angles and zooms, none used in
  // a fit; calib::KinematicCheckZooms of `zooms`, those above the first).
  std::vector<double> check_zooms;
  int checks_per_zoom = 4;  // calib::KinematicCheckJoints' size
};

struct CaptureStep {
  enum class Kind { kView, kSweep, kMove, kCheck };
  Kind kind = Kind::kView;
  int station = 0;
  // kView: index into WizardPlan::zooms; kSweep: the sweep step; kMove: the joint state's index
  // in the station's joint plan; kCheck: the joint state's index in calib::KinematicCheckJoints
  int zoom_index = 0;
  double zoom = 1.0;
};

// At each station in order: a view at every zoom, then (at the sweep station) the sweep; then at
// each move station the joint plan's states, at the widest zoom, and the check's states at each
// check zoom.
std::vector<CaptureStep> PlanSteps(const WizardPlan& plan);

// "all", or station numbers and ranges ("0-9,12"), each below `station_count`, none twice.
// Throws std::invalid_argument saying what is wrong.
std::vector<int> ParseStationList(const std::string& text, int station_count);
// Increasing zoom factors 1-100 separated by commas ("1,2,4"). Throws std::invalid_argument.
std::vector<double> ParseZoomList(const std::string& text);
// The zoom list as the board page shows it: "1, 1.26, 1.58".
std::string FormatZoomList(const std::vector<double>& zooms);

// How far apart two board poses are (ROS camera_calibration's test for a new sample: the sum of
// the differences of x, y, size and skew); a view is new when it is farther than this from every
// view taken at its zoom.
constexpr double kNewPoseDistance = 0.1;
double PoseDistance(const calib::ViewPose& a, const calib::ViewPose& b);

class ViewCollection {
 public:
  ViewCollection() = default;
  ViewCollection(const calib::BoardSpec& spec, const std::vector<double>& zooms);

  // The board's pose in a detection (nullopt when its corners give no homography).
  std::optional<calib::ViewPose> PoseOf(const calib::BoardDetection& detection,
                                        cv::Size image_size) const;
  // True when `pose` is farther than kNewPoseDistance from every view of camera `side` (0 left,
  // 1 right) at zoom `zoom_index`.
  bool IsNew(int side, int zoom_index, const calib::ViewPose& pose) const;
  // Keeps a view of the board at `station`; one taken before at the same station and zoom is
  // replaced (the board stood still there).
  void AddView(int side, int zoom_index, int station, const calib::BoardDetection& detection,
               cv::Size image_size);
  void AddSweep(int side, const calib::BoardDetection& detection, cv::Size image_size);
  // Keeps the stereo view at a move station's joint state `index`, read as `reading`, when the
  // board was found in both images (false otherwise: the joint state is lost).
  bool AddMove(int station, int index, const JointState& reading,
               const std::array<calib::BoardDetection, 2>& detections);
  int MoveCount() const;  // joint states kept
  // The same for a joint state of the kinematic check at `zoom` (calib::AddZoomCheck).
  bool AddCheck(int station, double zoom, int index, const JointState& reading,
                const std::array<calib::BoardDetection, 2>& detections);
  int CheckCount() const;
  // The kept views, split for the fit and its check (calib::AddKinematicStation).
  calib::KinematicSet KinematicViews() const;
  bool HasView(int side, int zoom_index, int station) const;
  int ViewCount(int side, int zoom_index) const;
  calib::Coverage CoverageAt(int side, int zoom_index) const;
  // Every view so far, as CaptureViews would have gathered them.
  const calib::Captured& Views() const { return captured_; }
  int TotalViews() const;

 private:
  calib::CameraViews& Camera(int side) { return side == 0 ? captured_.left : captured_.right; }
  const calib::CameraViews& Camera(int side) const {
    return side == 0 ? captured_.left : captured_.right;
  }

  calib::BoardSpec spec_;
  calib::Captured captured_;
  std::map<int, std::array<std::vector<calib::KinematicView>, 2>> moves_;  // by station
  // by zoom and station
  std::map<std::pair<double, int>, std::array<std::vector<calib::KinematicView>, 2>> checks_;
  std::vector<std::vector<calib::ViewPose>> poses_[2];  // per side, per zoom, as the views
};

}  // namespace ag
