// The zero-disparity filter, the active-gaze paper's eq 7: the normalised cross-correlation of the
// left and right circular foveas, C = (I_l - mean) . (I_r - mean) / (|I_l - mean| |I_r - mean|).
// At the image centres it says whether something is at the fixation point; centred on the
// projections of a candidate 3-D point it scores that candidate without moving the head (the
// multi-candidate form of DESIGN.md). Pure functions; thread-safe.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/geometry/camera_model.h"
#include "core/geometry/gaze_line.h"
#include "core/geometry/head_kinematics.h"

namespace ag {

struct ZdfOptions {
  double fovea_radius_px = 100.0;  // at 320 px image width (the paper's); scaled with the width
  double min_coverage = 0.25;      // fraction of the fovea that must lie inside both images
  // Correlate horizontal intensity gradients instead of intensities: structure without vertical
  // edges (brick rows, table edges) matches at any horizontal disparity and only raises the floor.
  bool gradient = false;
  // Gaussian weights exp(-r^2 / (2 (s R)^2)) over the fovea of radius R; 0 = uniform (the paper).
  double weight_sigma = 0.0;
  // Disparity contrast: when > 0, the score is NCC(0) minus the larger of NCC at +-shift px of
  // horizontal disparity (at 320 px width; scaled). Zero disparity must be a peak, not a plateau:
  // smooth textures correlate at any small disparity and would otherwise pass for the object.
  double contrast_shift_px = 0.0;
  bool Check() const { return fovea_radius_px >= 2.0 && min_coverage > 0.0 && min_coverage <= 1.0; }
  double RadiusFor(int image_width) const { return fovea_radius_px * image_width / 320.0; }
};

// NCC of the circular regions of radius r (px) centred at `left_centre` in the left image and at
// `right_centre` in the right (CV_32F images from PrepareZdfImage). Pixels where either circle
// leaves its image are left out; nullopt when less than min_coverage of the circle remains or a
// region is flat.
std::optional<double> FoveaNcc(const cv::Mat& left, const cv::Mat& right,
                               const Eigen::Vector2d& left_centre,
                               const Eigen::Vector2d& right_centre, double radius_px,
                               const ZdfOptions& options);

// The image the ZDF correlates: grey (or its horizontal gradient), CV_32F, from a BGR or grey
// image.
cv::Mat PrepareZdfImage(const cv::Mat& image, const ZdfOptions& options);

// The ZDF score of one correspondence: FoveaNcc, or its disparity contrast (contrast_shift_px).
std::optional<double> ZdfScore(const cv::Mat& left, const cv::Mat& right,
                               const Eigen::Vector2d& left_centre,
                               const Eigen::Vector2d& right_centre, const ZdfOptions& options);

// The disparity of the surface seen at a candidate, relative to the candidate's own: the fovea
// NCC with the right centre moved horizontally by every whole pixel in [-range, range] (px at the
// image's own width). A candidate on a surface peaks at shift 0; one in mid-air sees the surface
// behind it at another shift, a smooth surface (a shirt) gives no interior peak, and a repeating
// texture several peaks (the CV-head paper's rejection test E_C3: a distant second peak nearly as
// good means the match is ambiguous).
struct DisparityPeak {
  double shift_px = 0.0;     // sub-pixel (parabola through the best and its neighbours)
  double ncc = -2.0;         // at the best whole-pixel shift
  double second_ncc = -2.0;  // the best other local maximum at least 3 px away (-2: none)
  bool interior = false;     // the best is inside the range, not at either end
};
// nullopt when the fovea at shift 0 is not measurable (FoveaNcc) or range_px < 2.
std::optional<DisparityPeak> FoveaDisparityPeak(const cv::Mat& left, const cv::Mat& right,
                                                const Eigen::Vector2d& left_centre,
                                                const Eigen::Vector2d& right_centre,
                                                const ZdfOptions& options, int range_px);

// Eq 7 at the image centres: the ZDF response of the current fixation (prepared images).
std::optional<double> CentreZdf(const cv::Mat& left, const cv::Mat& right,
                                const ZdfOptions& options);

struct CandidateScore {
  double d_m = 0.0;           // distance along the gaze line
  Eigen::Vector3d point_m;    // P(d), world
  std::optional<double> ncc;  // nullopt when not visible in both images
  Eigen::Vector2d left_px = Eigen::Vector2d::Zero(), right_px = Eigen::Vector2d::Zero();
};

// Scores the points P(d) for the given distances from one stereo pair taken at joint state q.
std::vector<CandidateScore> ScoreGazeLine(const cv::Mat& left_grey, const cv::Mat& right_grey,
                                          const HeadKinematics& kinematics, const JointState& q,
                                          const CameraIntrinsics& left,
                                          const CameraIntrinsics& right, const GazeLine& line,
                                          const std::vector<double>& distances_m,
                                          const ZdfOptions& options);

}  // namespace ag
