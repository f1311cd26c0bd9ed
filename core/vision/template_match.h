// Template matching for the face tracker: normalised cross-correlation (OpenCV's
// TM_CCOEFF_NORMED, the correlation the paper's IP5000 board computed) of a template in a small
// window around a predicted position, with a sub-pixel peak; and the affine resampling that warps a
// feature patch into the view it is searched in. Pure functions; thread-safe.
#pragma once

#include <optional>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace ag {

struct TemplateMatch {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  // where the template's centre lands
  double ncc = 0.0;                                     // -1..1
};

// Best match of `templ` (odd-sided, CV_8U or CV_32F like `image`) whose centre lies within
// `radius_px` (Chebyshev) of `predicted_px` (rounded to a pixel), refined to sub-pixel by the
// quadratic through the peak's 3 x 3 neighbourhood (with its cross term; a peak on the window's
// edge is refined too, so the result may lie up to half a pixel beyond the window). Windows wider
// than 4 px are searched coarse to fine (half resolution, then +-2 px, moved along if the peak is
// on its edge). `mask` (CV_8U, like templ, non-zero = used; empty = all) leaves pixels out of the
// correlation, e.g. the eyeball inside an eye-corner patch. nullopt when the window leaves too
// little of the image or the template or image is flat. tests/core/vision/template_match_test.
std::optional<TemplateMatch> MatchNear(const cv::Mat& image, const cv::Mat& templ,
                                       const Eigen::Vector2d& predicted_px, int radius_px,
                                       const cv::Mat& mask = cv::Mat());

// Refines where `templ` (odd-sided, CV_8U or CV_32F) lies in `image` (CV_8U) near `start_px` by
// Gauss-Newton on the sum of squared differences between the image, sampled bilinearly at
// centre + (u, v), and the template under a gain and an offset (Lucas-Kanade for a translation with
// a linear brightness change), over the mask's pixels. Start it at a correlation peak: it follows
// the nearest minimum. Between two samplings of one scene it is closer to the truth than the
// peak's quadratic (0.12 against 0.16 px worst on a sharp texture; template_match_test). nullopt
// when the patch is flat, the template leaves the image, or the result lies farther than
// max_shift_px from the start.
std::optional<Eigen::Vector2d> RefineTranslation(const cv::Mat& image, const cv::Mat& templ,
                                                 const cv::Mat& mask,
                                                 const Eigen::Vector2d& start_px,
                                                 double max_shift_px = 1.0, int iterations = 8);

// Sub-pixel peak: the vertex offset (-0.5..0.5) of the parabola through (-1, left), (0, centre),
// (1, right) when centre is a maximum, else 0. For a minimum pass the values negated.
double ParabolaPeak(double left, double centre, double right);

// matchTemplate's TM_CCOEFF_NORMED with an optional mask, NaN-free (flat regions score -2).
cv::Mat CorrelationMap(const cv::Mat& image, const cv::Mat& templ, const cv::Mat& mask);

// A `side` x `side` patch (CV_8U, like `image`) whose pixel offsets (u, v) from its centre sample
// `image` at centre_px + a * (u, v): `a` maps patch pixels to image pixels. Bilinear, borders
// replicated.
cv::Mat SamplePatch(const cv::Mat& image, const Eigen::Vector2d& centre_px,
                    const Eigen::Matrix2d& a, int side);
// The same sampled to float (CV_32F) from a CV_8U image, without rounding the interpolated values.
cv::Mat SamplePatchFloat(const cv::Mat& image, const Eigen::Vector2d& centre_px,
                         const Eigen::Matrix2d& a, int side);
// The same for a mask: nearest neighbour, and 0 (unused) outside the source.
cv::Mat SampleMask(const cv::Mat& mask, const Eigen::Vector2d& centre_px, const Eigen::Matrix2d& a,
                   int side);

// The odd side of a square patch that covers about the area `side` x `side` of a patch after the
// map `a` (image px per patch px), at least 5.
int WarpedSide(int side, const Eigen::Matrix2d& a);

}  // namespace ag
