#include "core/geometry/camera_io.h"

#include <cmath>
#include <stdexcept>
#include <fstream>

#include <opencv2/core.hpp>

#include "core/util/bounded_text.h"
#include "core/util/check.h"
#include "core/util/file_io.h"
#include "core/util/logging.h"
#include "core/util/yaml_subset.h"

namespace ag {
namespace {

constexpr char kModelName[] = "activegaze_zoom_camera";
constexpr int kFormatVersion = 1;

void WriteModel(cv::FileStorage& fs, const ZoomCameraModel& m) {
  fs << "model" << kModelName;
  fs << "version" << kFormatVersion;
  fs << "image_width" << m.width;
  fs << "image_height" << m.height;
  fs << "zoom_centre_x" << m.zoom_centre_x;
  fs << "zoom_centre_y" << m.zoom_centre_y;
  fs << "zoom_min" << m.zoom_min;
  fs << "zoom_max" << m.zoom_max;
  fs << "fx_intercept_px" << m.fx_intercept_px;
  fs << "fx_slope_px" << m.fx_slope_px;
  fs << "fy_intercept_px" << m.fy_intercept_px;
  fs << "fy_slope_px" << m.fy_slope_px;
  std::vector<double> zooms, k1s;
  for (const auto& [z, k1] : m.k1_by_zoom) {
    zooms.push_back(z);
    k1s.push_back(k1);
  }
  fs << "k1_zoom" << zooms;
  fs << "k1" << k1s;
}

double ReadNumber(const cv::FileNode& root, const char* key, const std::string& origin) {
  const cv::FileNode node = root[key];
  THROW_CHECK_MSG(!node.empty(), origin << ": missing field '" << key << "'");
  THROW_CHECK_MSG(node.isReal() || node.isInt(),
                  origin << ": field '" << key << "' is not a number");
  const double value = static_cast<double>(node);
  THROW_CHECK_MSG(std::isfinite(value), origin << ": field '" << key << "' is not finite");
  return value;
}

int ReadInt(const cv::FileNode& root, const char* key, const std::string& origin, int lo, int hi) {
  const double value = ReadNumber(root, key, origin);
  THROW_CHECK_MSG(value == std::floor(value) && value >= lo && value <= hi,
                  origin << ": field '" << key << "' must be an integer in [" << lo << ", " << hi
                         << "], got " << value);
  return static_cast<int>(value);
}

std::vector<double> ReadList(const cv::FileNode& root, const char* key, const std::string& origin) {
  const cv::FileNode node = root[key];
  THROW_CHECK_MSG(!node.empty(), origin << ": missing field '" << key << "'");
  THROW_CHECK_MSG(node.isSeq(), origin << ": field '" << key << "' is not a list");
  THROW_CHECK_MSG(node.size() <= 1000, origin << ": field '" << key << "' has too many entries");
  std::vector<double> out;
  for (const auto& item : node) {
    THROW_CHECK_MSG(item.isReal() || item.isInt(),
                    origin << ": field '" << key << "' holds a non-number");
    out.push_back(static_cast<double>(item));
  }
  return out;
}

ZoomCameraModel ReadActiveGazeModel(const cv::FileNode& root, const std::string& origin) {
  const int version = ReadInt(root, "version", origin, 1, 1000);
  THROW_CHECK_MSG(version == kFormatVersion,
                  origin << ": unsupported camera format version " << version);
  ZoomCameraModel m;
  m.width = ReadInt(root, "image_width", origin, 1, 100000);
  m.height = ReadInt(root, "image_height", origin, 1, 100000);
  m.zoom_centre_x = ReadNumber(root, "zoom_centre_x", origin);
  m.zoom_centre_y = ReadNumber(root, "zoom_centre_y", origin);
  m.zoom_min = ReadNumber(root, "zoom_min", origin);
  m.zoom_max = ReadNumber(root, "zoom_max", origin);
  m.fx_intercept_px = ReadNumber(root, "fx_intercept_px", origin);
  m.fx_slope_px = ReadNumber(root, "fx_slope_px", origin);
  m.fy_intercept_px = ReadNumber(root, "fy_intercept_px", origin);
  m.fy_slope_px = ReadNumber(root, "fy_slope_px", origin);
  const auto zooms = ReadList(root, "k1_zoom", origin);
  const auto k1s = ReadList(root, "k1", origin);
  THROW_CHECK_MSG(zooms.size() == k1s.size(),
                  origin << ": fields 'k1_zoom' and 'k1' must have the same length");
  for (std::size_t i = 0; i < zooms.size(); ++i) m.k1_by_zoom.emplace_back(zooms[i], k1s[i]);
  return m;
}

ZoomCameraModel ReadOpenCvCalibration(const cv::FileNode& root, const std::string& origin) {
  cv::Mat camera_matrix, distortion;
  root["camera_matrix"] >> camera_matrix;
  THROW_CHECK_MSG(camera_matrix.rows == 3 && camera_matrix.cols == 3,
                  origin << ": field 'camera_matrix' must be a 3x3 matrix");
  camera_matrix.convertTo(camera_matrix, CV_64F);
  CameraIntrinsics k;
  k.width = ReadInt(root, "image_width", origin, 1, 100000);
  k.height = ReadInt(root, "image_height", origin, 1, 100000);
  k.fx = camera_matrix.at<double>(0, 0);
  k.fy = camera_matrix.at<double>(1, 1);
  k.cx = camera_matrix.at<double>(0, 2);
  k.cy = camera_matrix.at<double>(1, 2);
  if (!root["distortion_coefficients"].empty()) {
    root["distortion_coefficients"] >> distortion;
    distortion.convertTo(distortion, CV_64F);
    THROW_CHECK_MSG(distortion.total() >= 1 && distortion.total() <= 14,
                    origin << ": field 'distortion_coefficients' must have 1 to 14 entries");
    const double* d = distortion.ptr<double>();
    k.k1 = d[0];
    double dropped = 0.0;
    for (std::size_t i = 1; i < distortion.total(); ++i)
      dropped = std::max(dropped, std::abs(d[i]));
    if (dropped > 0.0) {
      AG_LOG(WARNING) << origin << ": the camera model keeps k1 only; distortion terms beyond k1 "
                      << "(largest magnitude " << dropped << ") are dropped";
    }
  }
  THROW_CHECK_MSG(k.Check(), origin << ": field 'camera_matrix' holds invalid intrinsics");
  return ZoomCameraModel::Fixed(k);
}

ZoomCameraModel ReadFromStorage(cv::FileStorage& fs, const std::string& origin) {
  const cv::FileNode root = fs.root();
  ZoomCameraModel m;
  const cv::FileNode model = root["model"];
  if (!model.empty()) {
    THROW_CHECK_MSG(model.isString() && static_cast<std::string>(model) == kModelName,
                    origin << ": field 'model' must be '" << kModelName << "'");
    m = ReadActiveGazeModel(root, origin);
  } else if (!root["camera_matrix"].empty()) {
    m = ReadOpenCvCalibration(root, origin);
  } else {
    THROW_CHECK_MSG(false, origin << ": not a camera file (no field 'model' or 'camera_matrix')");
  }
  THROW_CHECK_MSG(m.Check(), origin
                                 << ": camera model out of range (image size 1-4096 px, zoom "
                                    "centre inside the image, 0.1 <= zoom_min <= zoom_max <= "
                                    "100, focal lengths 0.04-250 image widths and fx/fy 0.5-2 "
                                    "over the zoom range, increasing k1_zoom)");
  return m;
}

ZoomCameraModel ReadGuarded(const std::string& source, int flags, const std::string& origin) {
  try {
    cv::FileStorage fs(source, flags);
    THROW_CHECK_MSG(fs.isOpened(), origin << ": cannot open camera file");
    return ReadFromStorage(fs, origin);
  } catch (const cv::Exception& e) {
    THROW_CHECK_MSG(false, origin << ": cannot parse camera file: " << e.err);
  } catch (const std::length_error& e) {  // OpenCV's parser on some malformed input
    THROW_CHECK_MSG(false, origin << ": cannot parse camera file: " << e.what());
  }
}

}  // namespace

std::string ZoomCameraToYamlString(const ZoomCameraModel& model) {
  THROW_CHECK_MSG(model.Check(), "refusing to write an invalid camera model");
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  WriteModel(fs, model);
  return fs.releaseAndGetString();
}

void WriteZoomCameraYaml(const std::string& path, const ZoomCameraModel& model) {
  const std::string text = ZoomCameraToYamlString(model);
  // A failed write never destroys a saved calibration.
  ReplaceTextFile(path, text, "camera file");
}

ZoomCameraModel ReadZoomCameraYaml(const std::string& path) {
  return ZoomCameraFromYamlString(ReadBoundedText(path, "camera file"), path);
}

ZoomCameraModel ZoomCameraFromYamlString(const std::string& yaml, const std::string& origin) {
  THROW_CHECK_MSG(!yaml.empty(), origin << ": empty camera file");
  CheckStructure(yaml, origin, "camera file");
  CheckYamlSubset(yaml, origin, "camera file");
  return ReadGuarded(yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY, origin);
}

}  // namespace ag
