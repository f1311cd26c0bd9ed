#include "core/vision/skin_colour.h"

#include <fstream>
#include <stdexcept>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "core/util/bounded_text.h"
#include "core/util/check.h"
#include "core/util/file_io.h"
#include "core/util/yaml_subset.h"

namespace ag {

SkinChart::SkinChart()
    : skin_(cv::Mat::zeros(kBins, kBins, CV_64F)),
      non_skin_(cv::Mat::zeros(kBins, kBins, CV_64F)),
      chart_(cv::Mat::zeros(kBins, kBins, CV_32F)) {}

void SkinChart::Accumulate(const cv::Mat& bgr, cv::Mat* histogram) {
  if (bgr.empty()) return;
  THROW_CHECK_MSG(bgr.type() == CV_8UC3, "skin samples must be 8-bit BGR");
  cv::Mat lab;
  cv::cvtColor(bgr, lab, cv::COLOR_BGR2Lab);
  constexpr int kShift = 3;  // 256 / 32 = 8 levels per bin
  for (int y = 0; y < lab.rows; ++y) {
    const cv::Vec3b* row = lab.ptr<cv::Vec3b>(y);
    for (int x = 0; x < lab.cols; ++x)
      histogram->at<double>(row[x][1] >> kShift, row[x][2] >> kShift) += 1.0;
  }
}

SkinChart SkinChart::FromSamples(const cv::Mat& skin_bgr, const cv::Mat& non_skin_bgr) {
  THROW_CHECK_MSG(!skin_bgr.empty() && !non_skin_bgr.empty(),
                  "a skin chart needs skin and non-skin samples");
  SkinChart chart;
  Accumulate(skin_bgr, &chart.skin_);
  Accumulate(non_skin_bgr, &chart.non_skin_);
  chart.Rebuild();
  return chart;
}

SkinChart SkinChart::FromUciFile(const std::string& path) {
  std::ifstream in(path);
  THROW_CHECK_MSG(in.good(), path << ": cannot read the skin samples");
  std::vector<cv::Vec3b> skin, non_skin;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::istringstream fields(line);
    int b, g, r, label;
    THROW_CHECK_MSG(static_cast<bool>(fields >> b >> g >> r >> label) && b >= 0 && b <= 255 &&
                        g >= 0 && g <= 255 && r >= 0 && r <= 255 && (label == 1 || label == 2),
                    path << ": line " << number << ": expected 'B G R label' (0-255, label 1/2)");
    (label == 1 ? skin : non_skin).emplace_back(b, g, r);
  }
  THROW_CHECK_MSG(!skin.empty() && !non_skin.empty(), path << ": needs skin and non-skin rows");
  return FromSamples(cv::Mat(skin, true), cv::Mat(non_skin, true));
}

void SkinChart::Rebuild() {
  // Equal priors: P(skin | c) = h_s(c) / (h_s(c) + h_n(c)) with each histogram normalised and
  // smoothed (a bin's neighbours share its evidence), and a pseudo-count so unseen colours get 0.
  const double ns = std::max(1.0, cv::sum(skin_)[0]), nn = std::max(1.0, cv::sum(non_skin_)[0]);
  cv::Mat s = skin_ / ns, n = non_skin_ / nn;
  cv::GaussianBlur(s, s, cv::Size(3, 3), 0.7);
  cv::GaussianBlur(n, n, cv::Size(3, 3), 0.7);
  const double pseudo = 1e-4;
  cv::Mat p = s / (s + n + pseudo);
  p.convertTo(chart_, CV_32F);
}

void SkinChart::AddSkin(const cv::Mat& image_bgr, const cv::Rect& roi) {
  const cv::Rect inside = roi & cv::Rect(0, 0, image_bgr.cols, image_bgr.rows);
  THROW_CHECK_MSG(inside.area() > 0, "the skin region lies outside the image");
  cv::Mat added = cv::Mat::zeros(kBins, kBins, CV_64F);
  Accumulate(image_bgr(inside), &added);
  // The operator's region counts as much as the whole training set, so it can correct a chart
  // built for other cameras and lighting.
  const double scale = std::max(1.0, cv::sum(skin_)[0]) / std::max(1.0, cv::sum(added)[0]);
  skin_ += added * scale;
  Rebuild();
}

double SkinChart::Probability(const cv::Vec3b& bgr) const {
  cv::Mat one(1, 1, CV_8UC3, cv::Scalar(bgr[0], bgr[1], bgr[2])), lab;
  cv::cvtColor(one, lab, cv::COLOR_BGR2Lab);
  const cv::Vec3b l = lab.at<cv::Vec3b>(0, 0);
  return chart_.at<float>(l[1] >> 3, l[2] >> 3);
}

cv::Mat SkinChart::ProbabilityMap(const cv::Mat& image_bgr) const {
  THROW_CHECK_MSG(image_bgr.type() == CV_8UC3, "skin probability needs an 8-bit BGR image");
  cv::Mat smooth, lab;
  cv::GaussianBlur(image_bgr, smooth, cv::Size(3, 3), 0.8);
  cv::cvtColor(smooth, lab, cv::COLOR_BGR2Lab);
  cv::Mat out(image_bgr.size(), CV_32F);
  for (int y = 0; y < lab.rows; ++y) {
    const cv::Vec3b* row = lab.ptr<cv::Vec3b>(y);
    float* o = out.ptr<float>(y);
    for (int x = 0; x < lab.cols; ++x) o[x] = chart_.at<float>(row[x][1] >> 3, row[x][2] >> 3);
  }
  return out;
}

cv::Mat SkinChart::ProbabilityGrid(const cv::Mat& image_bgr, double spacing_px, int cols,
                                   int rows) const {
  THROW_CHECK_MSG(image_bgr.type() == CV_8UC3 && spacing_px > 0 && cols > 0 && rows > 0,
                  "invalid skin grid");
  // The mean p_s over each cell (the paper reads the patch centre pixel; the mean is the same
  // measurement with less noise). Averaging probabilities, not colours: a hand that covers part
  // of a cell gives that fraction of evidence, where its colour mixed with the background's
  // would read as a colour that is neither. (The price: a cell on the outline of a moving object
  // in front of a skin-coloured surface gets the object's motion and the surface's skin.)
  cv::Mat cells;
  cv::resize(ProbabilityMap(image_bgr), cells, cv::Size(cols, rows), 0, 0, cv::INTER_AREA);
  return cells;
}

void SkinChart::Save(const std::string& path) const {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << "bins" << kBins << "colour_space"
     << "CIE Lab (a, b), 8-bit OpenCV scaling";
  fs << "skin_counts" << skin_ << "non_skin_counts" << non_skin_ << "chart" << chart_;
  // A failed write never destroys a saved chart.
  ReplaceTextFile(path, fs.releaseAndGetString(), "skin chart");
}

SkinChart SkinChart::Load(const std::string& path) {
  return FromYaml(ReadBoundedText(path, "skin chart"), path);
}

SkinChart SkinChart::FromYaml(const std::string& text, const std::string& origin) {
  CheckStructure(text, origin, "skin chart");
  CheckYamlSubset(text, origin, "skin chart");
  THROW_CHECK_MSG(!text.empty(), origin << ": empty skin chart");
  SkinChart chart;
  int bins = 0;
  try {
    cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    THROW_CHECK_MSG(fs.isOpened(), origin << ": cannot read the skin chart");
    const cv::FileNode bins_node = fs["bins"];
    THROW_CHECK_MSG(bins_node.isInt(), origin << ": field 'bins' must be " << kBins);
    bins = static_cast<int>(bins_node);
    fs["skin_counts"] >> chart.skin_;
    fs["non_skin_counts"] >> chart.non_skin_;
  } catch (const cv::Exception& e) {
    THROW_CHECK_MSG(false, origin << ": not a skin chart (" << e.err << ")");
  } catch (const std::length_error& e) {  // OpenCV's parser on some malformed input
    THROW_CHECK_MSG(false, origin << ": not a skin chart (" << e.what() << ")");
  }
  THROW_CHECK_MSG(bins == kBins && chart.skin_.size() == cv::Size(kBins, kBins) &&
                      chart.non_skin_.size() == cv::Size(kBins, kBins) &&
                      chart.skin_.type() == CV_64F && chart.non_skin_.type() == CV_64F,
                  origin << ": not a " << kBins << "x" << kBins << " skin chart");
  THROW_CHECK_MSG(cv::checkRange(chart.skin_, true, nullptr, 0.0, 1e12) &&
                      cv::checkRange(chart.non_skin_, true, nullptr, 0.0, 1e12),
                  origin << ": negative or non-finite counts");
  chart.Rebuild();
  return chart;
}

}  // namespace ag
