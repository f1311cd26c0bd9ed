// Skin colour (active-gaze paper section 3.2, after Cai and Goshtasby): a chrominance chart over
// the (a, b) plane of CIE Lab, so brightness does not matter. Built from labelled skin and
// non-skin pixels, the chart holds P(skin | a, b) with equal priors (the two histograms, each
// normalised and smoothed); p_s of a pixel is read from it. The shipped chart
// (resources/skin/skin_chart.yml) was built from the UCI Skin Segmentation set (Bhatt and Dhall,
// 245,057 pixels of FERET and PAL faces; `activegaze-cli skin-chart`). The chart can be retrained
// from an image region the operator marks as skin. Thread-safe for reading.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace ag {

class SkinChart {
 public:
  static constexpr int kBins = 32;  // per axis over 8-bit a and b (8 levels per bin)

  SkinChart();  // an empty chart: p_s = 0 everywhere

  // From BGR samples (each a 1xN or Nx1 CV_8UC3 Mat, or any image). Throws CheckError when either
  // set is empty.
  static SkinChart FromSamples(const cv::Mat& skin_bgr, const cv::Mat& non_skin_bgr);
  // Reads the UCI text format ("B G R label" per line, 1 = skin, 2 = non-skin). Throws CheckError
  // naming the file and line on a malformed line.
  static SkinChart FromUciFile(const std::string& path);

  // Adds the pixels of `roi` in `image` as skin and rebuilds the chart (operator retraining).
  void AddSkin(const cv::Mat& image_bgr, const cv::Rect& roi);

  double Probability(const cv::Vec3b& bgr) const;
  // p_s per pixel (CV_32F, same size), from a lightly smoothed image.
  cv::Mat ProbabilityMap(const cv::Mat& image_bgr) const;
  // The mean p_s over each cell of a grid of cells `spacing_px` apart (rows x cols, CV_32F).
  cv::Mat ProbabilityGrid(const cv::Mat& image_bgr, double spacing_px, int cols, int rows) const;

  void Save(const std::string& path) const;  // OpenCV YAML
  // Throws CheckError naming the file when it is missing, corrupt or the wrong size.
  static SkinChart Load(const std::string& path);
  // The same from the file's text; `origin` names it in errors.
  static SkinChart FromYaml(const std::string& text, const std::string& origin);

  const cv::Mat& Chart() const { return chart_; }
  double SkinSamples() const { return cv::sum(skin_)[0]; }

 private:
  void Rebuild();
  static void Accumulate(const cv::Mat& bgr, cv::Mat* histogram);

  cv::Mat skin_, non_skin_;  // kBins x kBins CV_64F counts
  cv::Mat chart_;            // kBins x kBins CV_32F, P(skin | a, b)
};

}  // namespace ag
