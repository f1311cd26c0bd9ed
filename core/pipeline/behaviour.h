// The behaviour of the active-gaze paper's Fig. 9, processes B and C: track the person's head,
// wait for a steady gaze (eq 6), trace the gaze line with the zero-disparity filter (eq 7) to find
// the looked-at object, show it, return to the face. Two searches: the paper's stepping search
// (fixate every 7.5 mm from 15 to 65 cm, settle, measure the ZDF) and the fast search (score every
// candidate from one stereo pair taken with the line in view, then fixate the best few and confirm
// with the true ZDF). Driven one frame at a time; deterministic; not thread-safe (the vision
// thread owns it).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/control/head_controller.h"
#include "core/estimation/steady_gaze.h"
#include "core/geometry/head_ik.h"
#include "core/geometry/stereo_zoom_camera.h"
#include "core/pipeline/person_tracker.h"
#include "core/pipeline/search_hypotheses.h"
#include "core/sensors/camera_source.h"
#include "core/vision/zdf.h"

namespace ag {

enum class BehaviourState {
  kIdle,
  kTrackHead,
  kWaitSteadyGaze,
  kToLineStart,
  kSearchLine,
  kShowObject,
  kReturnToFace,
  kAttention,   // motion and skin in both cameras: starting to track (Fig. 9 process A)
  kTrackPerson  // tracking the person in 3-D with motion, skin and the Kalman filter
};
const char* BehaviourStateName(BehaviourState state);

enum class SearchMethod { kStepping, kFast };

// The fast search's confirmation ZDF (zoomed in): a 30 px fovea, scored as the disparity contrast
// at +-6 px, so that smooth surfaces that correlate at any disparity (the person's shirt) do not.
inline ZdfOptions ConfirmZdf() {
  ZdfOptions o;
  o.fovea_radius_px = 30.0;
  o.contrast_shift_px = 6.0;
  return o;
}
const char* SearchMethodName(SearchMethod method);

struct BehaviourOptions {
  SearchMethod search = SearchMethod::kFast;
  SteadyGazeOptions steady;  // eq 6: 3 s window, 5 deg thresholds
  // Eq 7 with the paper's 100 px fovea at 320x240, uniform. (Gaussian weights raise the randomised
  // variants' rate but lose shipped scenes; bench/search_sweep, docs/report.md.)
  ZdfOptions zdf;
  double line_start_m = 0.15;  // the search segment along the gaze line (paper: 15-65 cm)
  double line_end_m = 0.65;
  double line_step_m = 0.0075;      // paper: 7.5 mm
  double settle_tol_rad = 0.0017;   // a frame counts as settled when every joint is within 0.1 deg
  double show_s = 2.0;              // ShowObject fixates the found point this long
  double fast_line_start_m = 0.25;  // fast search: from 25 cm, past the person's own chest, whose
                                    // smooth texture peaks the ZDF at 15-22 cm (docs/report.md)
  double fast_line_end_m = 0.90;    // fast search: the segment runs on to 90 cm (arm's reach), at
                                    // no cost, since every candidate comes from the same pair
  double fast_view_d_m = 0.50;      // fast search: fixate P(0.50 m) to see the whole segment
  // Fast search, confirmation: the separated peaks of the line scoring (the hypotheses) are each
  // fixated zoomed in, and the candidates within confirm_window_m of each are scored from that
  // pair with the small confirm_zdf fovea; the best wins, and its true ZDF is measured fixating
  // it (docs/report.md).
  HypothesisOptions hypotheses;
  double confirm_zoom = 3.0;  // zoom while confirming and showing (0: leave the zoom alone)
  // The candidates around each hypothesis: from confirm_window_m nearer the person to
  // confirm_window_far_m beyond. The head sees the side of an object that faces it, where the
  // gaze line leaves the object: up to an object's size beyond the line scoring's peak.
  double confirm_window_m = 0.10;
  double confirm_window_far_m = 0.12;
  // A hypothesis counts when at its best candidate the disparity contrast is at least
  // confirm_min_contrast and the score (NCC + contrast, three-neighbour mean) confirm_min_score.
  double confirm_min_contrast = 0.06;
  double confirm_min_score = 0.45;
  // The surface test (docs/report.md): a candidate counts when the surface seen there lies at the
  // candidate's own disparity -- the zoomed fovea's disparity profile over +-surface_range_px (at
  // 320 px width) peaks inside the range, within half the disparity change between neighbouring
  // candidates (+ surface_shift_tol_px) of zero, at an NCC of at least surface_min_ncc, and no
  // other peak 3 px or more away comes within surface_min_uniqueness of it (a repeating texture,
  // a smooth surface). When no candidate counts by the contrast rule above (after the spares and
  // the uncovered stretches below), the first along the line that passed wins: the person sees
  // the first surface the gaze meets. false: no surface test.
  bool confirm_surface = true;
  bool surface_first = true;  // of those that passed, the first along the line; false: the best
  double surface_range_px = 16.0;
  double surface_shift_tol_px = 1.0;
  double surface_min_ncc = 0.3;
  double surface_min_uniqueness = 0.1;
  // When no hypothesis or spare counts by its contrast, the parts of the segment that no window
  // covered yet are fixated in turn (nearest first), at most confirm_max_cover times: the line
  // scoring's peaks can all miss the object, and every part of the line is then looked at zoomed
  // in before the line scoring alone decides.
  int confirm_max_cover = 3;
  // Of the candidates that count by their contrast, the first along the line wins (in a window,
  // the first local maximum of the score); false: the best score.
  bool confirm_first = false;
  bool fallback_best_zoomed = true;  // none counts: the best zoomed score before the line scoring
  double first_peak_margin = 0.01;  // none counts: the nearest line peak within this of the best
  int spare_hypotheses = 2;         // when none counts, this many more peaks are visited
  ZdfOptions confirm_zdf = ConfirmZdf();
  double joint_margin_rad = 0.0087;  // targets stay this far inside the joint limits (the safety
                                     // layer's margin), so the head can always settle on them
  // A steady gaze whose mean line is within this angle of the last searched line (origins within
  // 5 cm) is the same fixation, already searched: it is not searched again (0: always search).
  // Gaze from the images drops out while the head looks away for a search, which ends the steady
  // window without the person having looked elsewhere.
  double repeat_search_deg = 5.0;
  double settle_timeout_s = 1.0;  // a move that has not settled by then counts as done
  // Attention (Fig. 9 process A): on when a skin chart is given (empty path: no attention).
  std::string skin_chart_path;
  PersonTrackerOptions person;
  double attention_hold_s = 0.2;  // p_o above threshold (either camera) this long -> Attention
  double lost_hold_s = 1.0;       // person (or gaze) gone this long -> back to the default pose
  // Face zoom (issue 7: the gaze tracker keeps the face at high resolution): while tracking the
  // head, zoom so that a face's outer eye corners (taken as 9 cm apart) are this many px apart
  // at 320 px width; everywhere else (searching, attention) zoom out to the widest. 0: the
  // behaviour leaves the zoom alone (the simulated gaze sensor needs no zoom).
  double face_zoom_eye_px = 0.0;
  double zoom_settle_tol = 0.05;  // a search waits for the zoom to come within this of its target
  bool Check() const;
};

struct EngineEvent {
  double t_s = 0.0;
  std::string name;  // state:NAME, steady_gaze_on, steady_gaze_off, motion_onset, motion_done,
                     // hypotheses_confirmed (fast search),
                     // search_started, search_skipped, object_found, ik_limit,
                     // watchdog_hold, error
  std::string detail;
};

struct SearchRecord {
  SearchMethod method = SearchMethod::kFast;
  double t_steady_s = 0.0;  // steady gaze detected
  double t_found_s = -1.0;  // object found (-1: not finished)
  bool completed = false;
  GazeLine line;  // the mean gaze line of the steady window
  double found_d_m = 0.0;
  Eigen::Vector3d found_point_m = Eigen::Vector3d::Zero();
  double ncc_max = 0.0;  // stepping: the best ZDF; fast: the true ZDF fixating the found point
                         // (zoomed, the confirmation fovea; -2: not measurable)
  std::vector<std::pair<double, double>> ncc_curve;  // (d, score) of the line scoring
  std::vector<std::pair<double, double>>
      confirm_curve;  // fast search: (d, zoomed-in NCC + disparity contrast) around each hypothesis
  struct Hypothesis {
    LinePeak peak;           // on the line scoring
    LinePeak confirmed;      // the best candidate around it, scored zoomed in (score -2: not seen)
    double contrast = -2.0;  // the disparity contrast there (-2: not measured)
    bool surface = false;    // a candidate around it passed the surface test (confirm_surface)
    LinePeak surface_point{0.0, -2.0};  // that candidate (score: its NCC)
  };
  std::vector<Hypothesis> hypotheses;  // fast search
  double confirm_zoom = 0.0;           // fast search: the zoom of the confirmation
  // Fast search: what chose the found point: "contrast", "surface", "zoomed score" or
  // "line scoring".
  std::string confirmed_by;
};

class Behaviour {
 public:
  Behaviour(const HeadKinematics& kinematics, const StereoZoomCamera& cameras,
            const BehaviourOptions& options);

  Behaviour(const Behaviour&) = delete;
  Behaviour& operator=(const Behaviour&) = delete;
  ~Behaviour();

  // One frame, with the gaze samples that arrived since the previous one; returns the joint target
  // to pursue (nullopt: hold).
  std::optional<JointTarget> OnFrame(const StereoFrame& frame, const std::vector<GazeSample>& gaze);
  // What attention measured on the last frame (nullptr without a skin chart).
  const PersonTrack* Person() const { return person_ ? &person_->Track() : nullptr; }

  BehaviourState State() const { return state_; }
  const std::vector<EngineEvent>& Events() const { return events_; }
  const std::vector<SearchRecord>& Searches() const { return searches_; }
  const SteadyGazeStatus& Sigma() const { return detector_.Status(); }
  std::optional<double> LastZdf() const { return last_zdf_; }
  std::optional<GazeLine> SearchLine() const;
  std::optional<Eigen::Vector3d> FixationTarget() const { return fixation_; }
  std::optional<Eigen::Vector3d> Face() const { return face_m_; }
  void AddEvent(double t, const std::string& name, const std::string& detail = "");

 private:
  void Enter(BehaviourState state, double t);
  std::optional<JointState> GazeStep(const StereoFrame& frame, const std::vector<GazeSample>& gaze);
  std::optional<JointTarget> AttentionStep(const StereoFrame& frame);
  std::optional<JointTarget> JointStep(const StereoFrame& frame,
                                       const std::vector<GazeSample>& gaze);
  std::optional<double> ZoomTarget(const StereoFrame& frame) const;
  std::optional<JointState> Fixate(const Eigen::Vector3d& point, double t);
  bool Settled(const StereoFrame& frame);
  bool Reachable(const Eigen::Vector3d& point) const;
  void StartSearch(double t);
  bool RepeatsLastSearch() const;
  bool InAttentionState() const {
    return state_ == BehaviourState::kIdle || state_ == BehaviourState::kAttention ||
           state_ == BehaviourState::kTrackPerson;
  }
  void FinishSearch(double t, double found_d, double score);
  void StartConfirmation(const StereoFrame& frame, const cv::Mat& left, const cv::Mat& right);
  std::optional<JointState> ConfirmStep(const StereoFrame& frame, const cv::Mat& left,
                                        const cv::Mat& right);
  bool ZoomedConfirmation() const;
  std::vector<double> LineDistances(double start_m, double end_m) const;

  HeadKinematics kinematics_;
  StereoZoomCamera cameras_;
  BehaviourOptions options_;
  SteadyGazeDetector detector_;
  BehaviourState state_ = BehaviourState::kIdle;
  std::vector<EngineEvent> events_;
  std::vector<SearchRecord> searches_;
  std::optional<Eigen::Vector3d> face_m_, fixation_;
  std::optional<JointState> target_joints_;
  std::optional<double> zoom_target_;  // the last zoom asked for
  std::optional<double> last_zdf_;
  bool armed_ = true, steady_ = false, ik_limited_ = false, seen_tracked_face_ = false;
  double show_until_s_ = 0.0;
  double move_started_s_ = 0.0, now_s_ = 0.0;
  std::vector<double> step_distances_;  // the distances still to visit (stepping or confirming)
  bool confirming_ = false;             // fast search: visiting the hypotheses
  std::optional<double> final_d_;       // fast search: the winner, being fixated for the true ZDF
  std::vector<LinePeak> spare_hypotheses_;  // fast search: visited when none of the first is
  std::vector<std::pair<double, double>> covered_;  // fast search: the windows fixated so far
  int covers_left_ = 0;                             // fast search: gap fixations still allowed
  std::optional<double> zoom_restore_;      // the zoom before a zoomed confirmation (face zoom off)
  std::unique_ptr<PersonTracker> person_;   // attention; null without a skin chart
  std::optional<JointState> default_pose_;  // the head's pose on the first frame
  std::optional<double> last_gaze_s_, present_since_s_, last_present_s_, absent_since_s_;
};

}  // namespace ag
