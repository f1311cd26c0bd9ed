#include "core/pipeline/head_config.h"

#include <cmath>
#include <filesystem>
#include <set>

#include <opencv2/core.hpp>

#include "core/util/bounded_text.h"
#include "core/util/check.h"
#include "core/util/yaml_subset.h"

namespace ag {
namespace {

constexpr double kDeg = M_PI / 180.0;

class Reader {
 public:
  explicit Reader(const std::string& origin) : origin_(origin) {}

  double Number(const cv::FileNode& node, const std::string& field, double lo, double hi,
                std::optional<double> fallback = std::nullopt) const {
    if (node.empty()) {
      THROW_CHECK_MSG(fallback.has_value(), origin_ << ": field '" << field << "' is missing");
      return *fallback;
    }
    THROW_CHECK_MSG(node.isReal() || node.isInt(),
                    origin_ << ": field '" << field << "' must be a number");
    const double v = static_cast<double>(node);
    THROW_CHECK_MSG(std::isfinite(v) && v >= lo && v <= hi,
                    origin_ << ": field '" << field << "' = " << v << " is outside [" << lo << ", "
                            << hi << "]");
    return v;
  }
  int Whole(const cv::FileNode& node, const std::string& field, int lo, int hi,
            std::optional<int> fallback = std::nullopt) const {
    const double v = Number(node, field, lo, hi, fallback);
    THROW_CHECK_MSG(v == std::floor(v), origin_ << ": field '" << field << "' must be whole");
    return static_cast<int>(v);
  }
  std::string Text(const cv::FileNode& node, const std::string& field,
                   std::optional<std::string> fallback = std::nullopt) const {
    if (node.empty()) {
      THROW_CHECK_MSG(fallback.has_value(), origin_ << ": field '" << field << "' is missing");
      return *fallback;
    }
    THROW_CHECK_MSG(node.isString(), origin_ << ": field '" << field << "' must be text");
    const std::string s = static_cast<std::string>(node);
    THROW_CHECK_MSG(s.size() <= 4096, origin_ << ": field '" << field << "' is too long");
    return s;
  }
  void Map(const cv::FileNode& node, const std::string& field,
           const std::set<std::string>& known) const {
    THROW_CHECK_MSG(node.isMap(), origin_ << ": field '" << field << "' must be a mapping");
    std::set<std::string> seen;
    for (const cv::FileNode& child : node) {
      const std::string key = child.name();
      THROW_CHECK_MSG(known.count(key),
                      origin_ << ": unknown field '" << field << "." << key << "'");
      THROW_CHECK_MSG(seen.insert(key).second,
                      origin_ << ": field '" << field << "." << key << "' given twice");
    }
  }
  const std::string& Origin() const { return origin_; }

 private:
  std::string origin_;
};

std::optional<HeadCameraConfig> ReadCamera(const Reader& r, const cv::FileNode& node,
                                           const std::string& field) {
  if (node.empty()) return std::nullopt;
  r.Map(node, field, {"device", "width", "height", "fps", "exposure", "latency_s"});
  HeadCameraConfig c;
  c.device = r.Text(node["device"], field + ".device");
  THROW_CHECK_MSG(!c.device.empty(), r.Origin() << ": field '" << field << ".device' is empty");
  c.width = r.Whole(node["width"], field + ".width", 16, 4096, 320);
  c.height = r.Whole(node["height"], field + ".height", 16, 4096, 240);
  c.fps = r.Number(node["fps"], field + ".fps", 1, 240, 30.0);
  c.exposure = r.Number(node["exposure"], field + ".exposure", -1, 1e6, -1.0);
  c.latency_s = r.Number(node["latency_s"], field + ".latency_s", 0, 1, 0.0);
  return c;
}

// zoom.magnifications and zoom.positions: the lens's own table (its manual, or measured), both
// strictly increasing, the first magnification 1 (the wide end, where the camera model is).
std::vector<visca::ZoomTablePoint> ReadZoomTable(const Reader& r, const cv::FileNode& zoom) {
  const cv::FileNode m = zoom["magnifications"], p = zoom["positions"];
  if (m.empty() && p.empty()) return {};
  THROW_CHECK_MSG(!m.empty() && !p.empty(),
                  r.Origin() << ": fields 'zoom.magnifications' and 'zoom.positions' go together");
  THROW_CHECK_MSG(m.isSeq() && p.isSeq(), r.Origin()
                                              << ": fields 'zoom.magnifications' and "
                                                 "'zoom.positions' must be lists of numbers");
  THROW_CHECK_MSG(m.size() == p.size() && m.size() >= 2 && m.size() <= 64,
                  r.Origin() << ": fields 'zoom.magnifications' and 'zoom.positions' need the "
                                "same number of entries, 2 to 64 (got "
                             << m.size() << " and " << p.size() << ")");
  std::vector<visca::ZoomTablePoint> table;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    visca::ZoomTablePoint point;
    point.magnification = r.Number(m[static_cast<int>(i)], "zoom.magnifications" + at, 1, 1000);
    point.position = static_cast<std::uint16_t>(
        r.Whole(p[static_cast<int>(i)], "zoom.positions" + at, 0, 0xFFFF));
    if (i == 0)
      THROW_CHECK_MSG(point.magnification == 1.0,
                      r.Origin() << ": field 'zoom.magnifications[0]' must be 1 (the wide end)");
    else
      THROW_CHECK_MSG(point.magnification > table.back().magnification &&
                          point.position > table.back().position,
                      r.Origin() << ": zoom table entry " << i
                                 << " must be above the one before in both magnification and "
                                    "position");
    table.push_back(point);
  }
  return table;
}

std::string ResolvePath(const std::string& base_dir, const std::string& p) {
  if (p.empty()) return p;
  const std::filesystem::path path(p);
  return path.is_absolute() ? p
                            : (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

HeadConfig ReadHead(const cv::FileNode& root, const Reader& r, const std::string& base_dir) {
  r.Map(root, "(top level)", {"name", "motors", "zoom", "cameras", "calibration"});
  HeadConfig h;
  h.name = r.Text(root["name"], "name", "head");
  const cv::FileNode motors = root["motors"];
  if (!motors.empty()) {
    r.Map(motors, "motors",
          {"driver", "port", "baud", "pan", "tilt", "left_vergence", "right_vergence"});
    const std::string driver = r.Text(motors["driver"], "motors.driver");
    THROW_CHECK_MSG(driver == "simulated" || driver == "dynamixel",
                    r.Origin() << ": field 'motors.driver' must be simulated or dynamixel, got '"
                               << driver << "'");
    h.motors.driver = driver;
    if (driver == "dynamixel") {
      h.motors.port = r.Text(motors["port"], "motors.port");
      THROW_CHECK_MSG(!h.motors.port.empty(), r.Origin() << ": field 'motors.port' is empty");
      h.motors.baud = r.Whole(motors["baud"], "motors.baud", 9600, 4000000, 1000000);
      THROW_CHECK_MSG(
          SerialSpeedConstant(h.motors.baud) != 0,
          r.Origin() << ": field 'motors.baud' = " << h.motors.baud << " is not a standard rate");
      const char* names[kNumJoints] = {"pan", "tilt", "left_vergence", "right_vergence"};
      for (int i = 0; i < kNumJoints; ++i) {
        const std::string f = std::string("motors.") + names[i];
        const cv::FileNode j = motors[names[i]];
        THROW_CHECK_MSG(!j.empty(), r.Origin() << ": field '" << f << "' is missing");
        r.Map(j, f, {"id", "direction", "offset_deg", "min_deg", "max_deg", "max_velocity_deg_s"});
        DynamixelJoint& dj = h.dynamixel.joints[i];
        dj.id = static_cast<std::uint8_t>(r.Whole(j["id"], f + ".id", 0, 252));
        dj.direction = r.Whole(j["direction"], f + ".direction", -1, 1, 1);
        THROW_CHECK_MSG(dj.direction != 0,
                        r.Origin() << ": field '" << f << ".direction' must be 1 or -1");
        dj.offset_rad = r.Number(j["offset_deg"], f + ".offset_deg", -180, 180, 0.0) * kDeg;
        const bool has_min = !j["min_deg"].empty(), has_max = !j["max_deg"].empty();
        THROW_CHECK_MSG(has_min == has_max,
                        r.Origin() << ": field '" << f << "': give both min_deg and max_deg");
        if (has_min) {
          const double lo = r.Number(j["min_deg"], f + ".min_deg", -180, 180);
          const double hi = r.Number(j["max_deg"], f + ".max_deg", -180, 180);
          THROW_CHECK_MSG(lo < hi, r.Origin() << ": field '" << f << "': min_deg " << lo
                                              << " is not below max_deg " << hi);
          h.dynamixel.limits[i] = JointLimit{lo * kDeg, hi * kDeg};
        }
        h.dynamixel.max_velocity_rad_s[i] =
            r.Number(j["max_velocity_deg_s"], f + ".max_velocity_deg_s", 1, 1405,
                     h.dynamixel.max_velocity_rad_s[i] / kDeg) *
            kDeg;
        h.motors.ids[i] = dj.id;
      }
      THROW_CHECK_MSG(h.dynamixel.Check(),
                      r.Origin() << ": field 'motors': the four servo IDs must be different");
    }
  }
  const cv::FileNode zoom = root["zoom"];
  if (!zoom.empty()) {
    r.Map(zoom, "zoom", {"driver", "port", "baud", "magnifications", "positions"});
    const std::string driver = r.Text(zoom["driver"], "zoom.driver");
    THROW_CHECK_MSG(
        driver == "simulated" || driver == "visca",
        r.Origin() << ": field 'zoom.driver' must be simulated or visca, got '" << driver << "'");
    h.zoom.driver = driver;
    if (driver == "visca") {
      h.zoom.port = r.Text(zoom["port"], "zoom.port");
      THROW_CHECK_MSG(!h.zoom.port.empty(), r.Origin() << ": field 'zoom.port' is empty");
      h.zoom.baud = r.Whole(zoom["baud"], "zoom.baud", 9600, 4000000, 9600);
      THROW_CHECK_MSG(
          SerialSpeedConstant(h.zoom.baud) != 0,
          r.Origin() << ": field 'zoom.baud' = " << h.zoom.baud << " is not a standard rate");
      h.zoom.table = ReadZoomTable(r, zoom);
    }
  }
  const cv::FileNode cameras = root["cameras"];
  if (!cameras.empty()) {
    r.Map(cameras, "cameras", {"left", "right"});
    h.left = ReadCamera(r, cameras["left"], "cameras.left");
    h.right = ReadCamera(r, cameras["right"], "cameras.right");
    THROW_CHECK_MSG(h.left.has_value() == h.right.has_value(),
                    r.Origin() << ": field 'cameras': give both left and right");
  }
  const cv::FileNode cal = root["calibration"];
  if (!cal.empty()) {
    r.Map(cal, "calibration", {"camera", "right_camera", "kinematics"});
    h.camera_calibration = ResolvePath(base_dir, r.Text(cal["camera"], "calibration.camera", ""));
    h.right_camera_calibration =
        ResolvePath(base_dir, r.Text(cal["right_camera"], "calibration.right_camera", ""));
    h.kinematics_calibration =
        ResolvePath(base_dir, r.Text(cal["kinematics"], "calibration.kinematics", ""));
  }
  return h;
}

}  // namespace

HeadConfig HeadConfigFromYaml(const std::string& text, const std::string& origin,
                              const std::string& base_dir) {
  CheckStructure(text, origin, "head file");
  CheckYamlSubset(text, origin, "head file");
  const Reader r(origin);
  try {
    cv::FileStorage fs(
        text, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    THROW_CHECK_MSG(fs.isOpened(), origin << ": cannot open head file");
    return ReadHead(fs.root(), r, base_dir);
  } catch (const cv::Exception& e) {
    THROW_CHECK_MSG(false, origin << ": cannot parse head file: " << e.err);
  } catch (const std::length_error& e) {
    THROW_CHECK_MSG(false, origin << ": cannot parse head file: " << e.what());
  }
  return {};  // not reached
}

HeadConfig LoadHeadConfig(const std::string& path) {
  return HeadConfigFromYaml(ReadBoundedText(path, "head file"), path,
                            std::filesystem::path(path).parent_path().string());
}

}  // namespace ag
