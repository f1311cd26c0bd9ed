#include "core/geometry/kinematics_io.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>

#include "core/util/bounded_text.h"
#include "core/util/check.h"
#include "core/util/file_io.h"
#include "core/util/yaml_subset.h"

namespace ag {
namespace {

constexpr char kModelName[] = "activegaze_head_kinematics";
constexpr char kWhat[] = "head kinematics file";
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;
constexpr double kMaxOffsetM = 0.5;       // any offset of a real head's chain
constexpr double kMaxRotationDeg = 30.0;  // HeadGeometry::Check's bound on a mounting rotation
constexpr const char* kJointKeys[kNumJoints] = {"pan", "tilt", "left_vergence", "right_vergence"};
// A head kinematics file is about 500 bytes: anything far larger is not one.
const TextLimits kLimits{64 << 10, 32, 64};

std::vector<double> Degrees(const Eigen::Vector3d& v_rad) {
  return {v_rad(0) * kDegPerRad, v_rad(1) * kDegPerRad, v_rad(2) * kDegPerRad};
}
std::vector<double> Values(const Eigen::Vector3d& v) { return {v(0), v(1), v(2)}; }

void WriteGeometry(cv::FileStorage& fs, const HeadGeometry& g) {
  fs << "model" << kModelName;
  fs << "baseline_m" << g.baseline_m;
  fs << "tilt_above_pan_m" << g.tilt_above_pan_m;
  fs << "vergence_forward_m" << g.vergence_forward_m;
  for (const Eye eye : {Eye::kLeft, Eye::kRight}) {
    fs << (eye == Eye::kLeft ? "left_camera" : "right_camera") << "{";
    fs << "offset_m" << Values(g.CameraOffset(eye));
    fs << "rotation_deg" << Degrees(g.CameraRotation(eye));
    fs << "}";
  }
  fs << "joint_limits_deg"
     << "{";
  for (int i = 0; i < kNumJoints; ++i)
    fs << kJointKeys[i]
       << std::vector<double>{g.limits[i].min_rad * kDegPerRad, g.limits[i].max_rad * kDegPerRad};
  fs << "}";
}

// Field access with the file's name and the field's path in every error.
class Reader {
 public:
  explicit Reader(const std::string& origin) : origin_(origin) {}

  double Number(const cv::FileNode& node, const std::string& field, double lo, double hi) const {
    THROW_CHECK_MSG(!node.empty(), origin_ << ": field '" << field << "' is missing");
    THROW_CHECK_MSG(node.isReal() || node.isInt(),
                    origin_ << ": field '" << field << "' must be a number");
    const double v = static_cast<double>(node);
    THROW_CHECK_MSG(std::isfinite(v) && v >= lo && v <= hi,
                    origin_ << ": field '" << field << "' = " << v << " is outside [" << lo << ", "
                            << hi << "]");
    return v;
  }
  // A list of exactly `n` numbers, each in [lo, hi].
  std::vector<double> List(const cv::FileNode& node, const std::string& field, std::size_t n,
                           double lo, double hi) const {
    THROW_CHECK_MSG(!node.empty(), origin_ << ": field '" << field << "' is missing");
    THROW_CHECK_MSG(node.isSeq() && node.size() == n,
                    origin_ << ": field '" << field << "' must be a list of " << n << " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i)
      out.push_back(
          Number(node[static_cast<int>(i)], field + "[" + std::to_string(i) + "]", lo, hi));
    return out;
  }
  void Map(const cv::FileNode& node, const std::string& field,
           const std::set<std::string>& known) const {
    THROW_CHECK_MSG(!node.empty(), origin_ << ": field '" << field << "' is missing");
    THROW_CHECK_MSG(node.isMap(), origin_ << ": field '" << field << "' must be a mapping");
    std::set<std::string> seen;
    const std::string prefix = field.empty() ? "" : field + ".";
    for (const cv::FileNode& child : node) {
      const std::string key = child.name();
      THROW_CHECK_MSG(known.count(key), origin_ << ": unknown field '" << prefix << key << "'");
      THROW_CHECK_MSG(seen.insert(key).second,
                      origin_ << ": field '" << prefix << key << "' given twice");
    }
  }
  const std::string& Origin() const { return origin_; }

 private:
  std::string origin_;
};

// The file's `model` first, so that a camera file given by mistake is named as one rather than
// refused for its unknown fields.
void CheckModel(const cv::FileNode& root, const Reader& r) {
  THROW_CHECK_MSG(root.isMap(), r.Origin() << ": not a " << kWhat << " (no fields)");
  const cv::FileNode model = root["model"];
  if (model.empty()) {
    THROW_CHECK_MSG(root["camera_matrix"].empty(),
                    r.Origin() << ": this is an OpenCV camera calibration, not a " << kWhat
                               << " (model: " << kModelName << ")");
    THROW_CHECK_MSG(false, r.Origin() << ": field 'model' is missing (a " << kWhat
                                      << " has model: " << kModelName << ")");
  }
  const std::string name = model.isString() ? static_cast<std::string>(model) : std::string();
  THROW_CHECK_MSG(name != "activegaze_zoom_camera",
                  r.Origin() << ": this is a camera model file (model: activegaze_zoom_camera), "
                                "not a "
                             << kWhat << " (model: " << kModelName << ")");
  THROW_CHECK_MSG(name == kModelName, r.Origin()
                                          << ": field 'model' must be '" << kModelName << "'");
}

Eigen::Vector3d Vector(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

// Degrees to radians, kept inside +-pi when the degrees are inside +-180 (rounding could step
// one ulp past the bound HeadGeometry::Check holds).
double LimitRad(double deg) { return std::clamp(deg / kDegPerRad, -kPi, kPi); }

HeadGeometry ReadGeometry(const cv::FileNode& root, const Reader& r) {
  CheckModel(root, r);
  r.Map(root, "",
        {"model", "baseline_m", "tilt_above_pan_m", "vergence_forward_m", "left_camera",
         "right_camera", "joint_limits_deg"});
  HeadGeometry g;
  g.baseline_m = r.Number(root["baseline_m"], "baseline_m", 0.01, 2.0);
  g.tilt_above_pan_m =
      r.Number(root["tilt_above_pan_m"], "tilt_above_pan_m", -kMaxOffsetM, kMaxOffsetM);
  g.vergence_forward_m =
      r.Number(root["vergence_forward_m"], "vergence_forward_m", -kMaxOffsetM, kMaxOffsetM);
  for (const Eye eye : {Eye::kLeft, Eye::kRight}) {
    const std::string f = eye == Eye::kLeft ? "left_camera" : "right_camera";
    const cv::FileNode cam = root[f];
    r.Map(cam, f, {"offset_m", "rotation_deg"});
    const Eigen::Vector3d offset =
        Vector(r.List(cam["offset_m"], f + ".offset_m", 3, -kMaxOffsetM, kMaxOffsetM));
    const Eigen::Vector3d rotation_deg = Vector(
        r.List(cam["rotation_deg"], f + ".rotation_deg", 3, -kMaxRotationDeg, kMaxRotationDeg));
    THROW_CHECK_MSG(rotation_deg.norm() <= kMaxRotationDeg,
                    r.Origin() << ": field '" << f << ".rotation_deg' turns the camera by "
                               << rotation_deg.norm() << " deg, more than " << kMaxRotationDeg
                               << " deg");
    (eye == Eye::kLeft ? g.left_camera_offset_m : g.right_camera_offset_m) = offset;
    // The bound in radians, so that a rotation of exactly 30 deg passes Check() after rounding.
    Eigen::Vector3d rotation = rotation_deg / kDegPerRad;
    if (rotation.norm() > kPi / 6.0) rotation *= (kPi / 6.0) / rotation.norm();
    (eye == Eye::kLeft ? g.left_camera_rotation : g.right_camera_rotation) = rotation;
  }
  const cv::FileNode limits = root["joint_limits_deg"];
  if (!limits.empty()) {
    r.Map(limits, "joint_limits_deg", {kJointKeys[0], kJointKeys[1], kJointKeys[2], kJointKeys[3]});
    for (int i = 0; i < kNumJoints; ++i) {
      const std::string f = std::string("joint_limits_deg.") + kJointKeys[i];
      const std::vector<double> lim = r.List(limits[kJointKeys[i]], f, 2, -180.0, 180.0);
      THROW_CHECK_MSG(lim[0] < lim[1], r.Origin() << ": field '" << f << "': the minimum " << lim[0]
                                                  << " is not below the maximum " << lim[1]);
      g.limits[i] = JointLimit{LimitRad(lim[0]), LimitRad(lim[1])};
    }
  }
  THROW_CHECK_MSG(g.Check(), r.Origin() << ": the head geometry is out of range");
  return g;
}

}  // namespace

std::string HeadGeometryToYamlString(const HeadGeometry& geometry) {
  THROW_CHECK_MSG(geometry.Check(), "refusing to write an invalid head geometry");
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  WriteGeometry(fs, geometry);
  std::string text = fs.releaseAndGetString();
  // Check() allows what no real head has (a 3 m baseline): a saved file must read back, so the
  // reader's ranges hold for writing too.
  try {
    HeadGeometryFromYamlString(text, "the head geometry to write");
  } catch (const CheckError& e) {
    THROW_CHECK_MSG(false,
                    "refusing to write a head geometry that would not read back: " << e.what());
  }
  return text;
}

void WriteHeadGeometryYaml(const std::string& path, const HeadGeometry& geometry) {
  ReplaceTextFile(path, HeadGeometryToYamlString(geometry), kWhat);
}

HeadGeometry ReadHeadGeometryYaml(const std::string& path) {
  return HeadGeometryFromYamlString(ReadBoundedText(path, kWhat, kLimits), path);
}

HeadGeometry HeadGeometryFromYamlString(const std::string& yaml, const std::string& origin) {
  THROW_CHECK_MSG(!yaml.empty(), origin << ": empty " << kWhat);
  CheckStructure(yaml, origin, kWhat, kLimits);
  CheckYamlSubset(yaml, origin, kWhat);
  const Reader r(origin);
  try {
    cv::FileStorage fs(
        yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    THROW_CHECK_MSG(fs.isOpened(), origin << ": cannot open " << kWhat);
    return ReadGeometry(fs.root(), r);
  } catch (const cv::Exception& e) {
    THROW_CHECK_MSG(false, origin << ": cannot parse " << kWhat << ": " << e.err);
  } catch (const std::length_error& e) {  // OpenCV's parser on some malformed input
    THROW_CHECK_MSG(false, origin << ": cannot parse " << kWhat << ": " << e.what());
  }
  return {};  // not reached
}

}  // namespace ag
