#include "core/sim/scenario.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/calibration/board.h"
#include "core/geometry/rotation.h"
#include "core/util/bounded_text.h"
#include "core/util/check.h"

namespace ag::sim {
namespace {

using nlohmann::json;

// nlohmann's parser does not recurse, but copying or walking a deep document would: the depth is
// bounded before parsing. A scenario lists objects and waypoints, a few brackets each.
TextLimits ScenarioLimits() {
  TextLimits limits;
  limits.max_bytes = 1 << 24;
  limits.max_openings = 1 << 16;
  return limits;
}

// Walks a JSON object, reading typed fields with range checks; every error names the field's path.
// Keys that are never read are reported as unknown (they are usually typos).
class Reader {
 public:
  Reader(const json& j, std::string path, std::string origin)
      : j_(j), path_(std::move(path)), origin_(std::move(origin)) {
    Fail(!j_.is_object(), "", "must be an object");
  }
  ~Reader() noexcept(false) {
    if (std::uncaught_exceptions() > 0) return;
    for (auto it = j_.begin(); it != j_.end(); ++it)
      Fail(!read_.count(it.key()), it.key(), "unknown field");
  }

  bool Has(const std::string& key) const { return j_.contains(key); }

  double Number(const std::string& key, double fallback, double lo, double hi) {
    if (!Has(key)) return fallback;
    read_.insert(key);
    const json& v = j_.at(key);
    Fail(!v.is_number(), key, "must be a number");
    const double x = v.get<double>();
    Fail(!std::isfinite(x) || x < lo || x > hi, key, Range(lo, hi, x));
    return x;
  }
  double RequiredNumber(const std::string& key, double lo, double hi) {
    Fail(!Has(key), key, "is required");
    return Number(key, 0, lo, hi);
  }
  bool Bool(const std::string& key, bool fallback) {
    if (!Has(key)) return fallback;
    read_.insert(key);
    Fail(!j_.at(key).is_boolean(), key, "must be true or false");
    return j_.at(key).get<bool>();
  }
  std::string String(const std::string& key, const std::string& fallback,
                     const std::set<std::string>& allowed = {}) {
    if (!Has(key)) return fallback;
    read_.insert(key);
    Fail(!j_.at(key).is_string(), key, "must be a string");
    const std::string s = j_.at(key).get<std::string>();
    Fail(s.size() > 256, key, "is too long");
    if (!allowed.empty() && !allowed.count(s)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      Fail(true, key, "must be one of: " + list + " (got '" + s + "')");
    }
    return s;
  }
  std::vector<double> Numbers(const std::string& key, std::size_t min_n, std::size_t max_n,
                              double lo, double hi) {
    read_.insert(key);
    const json& v = j_.at(key);
    Fail(!v.is_array() || v.size() < min_n || v.size() > max_n, key,
         "must be a list of " + Count(min_n, max_n) + " numbers");
    std::vector<double> out;
    for (const auto& e : v) {
      Fail(!e.is_number(), key, "must hold numbers only");
      const double x = e.get<double>();
      Fail(!std::isfinite(x) || x < lo || x > hi, key, Range(lo, hi, x));
      out.push_back(x);
    }
    return out;
  }
  Eigen::Vector3d Vec3(const std::string& key, const Eigen::Vector3d& fallback, double lo,
                       double hi) {
    if (!Has(key)) return fallback;
    const auto v = Numbers(key, 3, 3, lo, hi);
    return {v[0], v[1], v[2]};
  }
  // Calls fn(reader, index) for each object in a list.
  template <typename Fn>
  void List(const std::string& key, std::size_t max_n, Fn fn) {
    if (!Has(key)) return;
    read_.insert(key);
    const json& v = j_.at(key);
    Fail(!v.is_array(), key, "must be a list");
    Fail(v.size() > max_n, key, "has more than " + std::to_string(max_n) + " entries");
    for (std::size_t i = 0; i < v.size(); ++i) {
      Reader r(v[i], Path(key) + "[" + std::to_string(i) + "]", origin_);
      fn(r, i);
    }
  }
  template <typename Fn>
  void Object(const std::string& key, Fn fn) {
    if (!Has(key)) return;
    read_.insert(key);
    Reader r(j_.at(key), Path(key), origin_);
    fn(r);
  }
  const json& Raw(const std::string& key) {
    read_.insert(key);
    return j_.at(key);
  }
  void Fail(bool bad, const std::string& key, const std::string& what) const {
    THROW_CHECK_MSG(!bad, origin_ << ": " << (key.empty() ? path_ : Path(key)) << ": " << what);
  }
  std::string Path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  static std::string Range(double lo, double hi, double x) {
    std::ostringstream s;
    s << "must be in [" << lo << ", " << hi << "], got " << x;
    return s.str();
  }
  static std::string Count(std::size_t a, std::size_t b) {
    return a == b ? std::to_string(a) : std::to_string(a) + " to " + std::to_string(b);
  }
  const json& j_;
  std::string path_, origin_;
  std::set<std::string> read_;
};

constexpr double kRoom = 20.0;  // positions must lie within +-20 m of the origin

void ParsePerson(Reader& r, PersonSpec* p) {
  p->present = r.Bool("present", true);
  p->enter_s = r.Number("enter_s", 0.0, 0.0, 1e6);
  p->leave_s = r.Number("leave_s", 1e9, 0.0, 1e9);
  r.Fail(p->leave_s <= p->enter_s, "leave_s", "must be after enter_s");
  p->seated = r.Bool("seated", true);
  p->head_follow = r.Number("head_follow", 0.4, 0.0, 1.0);
  p->fixation_jitter_deg = r.Number("fixation_jitter_deg", 0.3, 0.0, 10.0);
  double last_t = -1;
  r.List("path", 1000, [&](Reader& k, std::size_t) {
    PathPoint pt;
    pt.t_s = k.RequiredNumber("t_s", 0.0, 1e6);
    k.Fail(pt.t_s <= last_t, "t_s", "must increase along the path");
    last_t = pt.t_s;
    pt.position_m = k.Vec3("position_m", pt.position_m, -kRoom, kRoom);
    pt.yaw_deg = k.Number("yaw_deg", 0.0, -360.0, 360.0);
    p->path.push_back(pt);
  });
  if (p->path.empty()) p->path.push_back(PathPoint{});
  last_t = -1;
  r.List("gaze", 1000, [&](Reader& k, std::size_t) {
    GazeKeyframe g;
    g.t_s = k.RequiredNumber("t_s", 0.0, 1e6);
    k.Fail(g.t_s <= last_t, "t_s", "must increase along the gaze list");
    last_t = g.t_s;
    k.Fail(!k.Has("target"), "target", "is required (an object id, \"head\", or [x, y, z])");
    if (k.Raw("target").is_string()) {
      g.target_id = k.String("target", "");
    } else {
      g.target_point_m = k.Vec3("target", Eigen::Vector3d::Zero(), -kRoom, kRoom);
    }
    p->gaze.push_back(g);
  });
  r.List("waves", 100, [&](Reader& k, std::size_t) {
    Wave w;
    w.hand = k.String("hand", "right", {"left", "right"});
    w.start_s = k.RequiredNumber("start_s", 0.0, 1e6);
    w.end_s = k.RequiredNumber("end_s", 0.0, 1e6);
    k.Fail(w.end_s <= w.start_s, "end_s", "must be after start_s");
    w.frequency_hz = k.Number("frequency_hz", 1.5, 0.1, 5.0);
    p->waves.push_back(w);
  });
  r.List("occlusions", 100, [&](Reader& k, std::size_t) {
    Occlusion o;
    o.hand = k.String("hand", "right", {"left", "right"});
    o.start_s = k.RequiredNumber("start_s", 0.0, 1e6);
    o.end_s = k.RequiredNumber("end_s", 0.0, 1e6);
    k.Fail(o.end_s <= o.start_s, "end_s", "must be after start_s");
    p->occlusions.push_back(o);
  });
}

void ParseObject(Reader& r, ObjectSpec* o) {
  o->id = r.String("id", "");
  r.Fail(o->id.empty(), "id", "is required");
  r.Fail(o->id == "head" || o->id == "face", "id", "'head' and 'face' are reserved");
  const std::string type = r.String("type", "", {"cup", "box", "ball", "poster"});
  r.Fail(type.empty(), "type", "is required");
  o->type = type == "cup"    ? ObjectType::kCup
            : type == "box"  ? ObjectType::kBox
            : type == "ball" ? ObjectType::kBall
                             : ObjectType::kPoster;
  o->position_m = r.Vec3("position_m", Eigen::Vector3d::Zero(), -kRoom, kRoom);
  r.Fail(!r.Has("position_m"), "position_m", "is required");
  o->yaw_deg = r.Number("yaw_deg", 0.0, -360.0, 360.0);
  const std::size_t n = o->type == ObjectType::kCup    ? 2
                        : o->type == ObjectType::kBox  ? 3
                        : o->type == ObjectType::kBall ? 1
                                                       : 2;
  r.Fail(!r.Has("size_m"), "size_m", "is required");
  o->size_m = r.Numbers("size_m", n, n, 0.005, 5.0);
  o->texture = r.String("texture", "stripes", {"stripes", "checker", "noise", "solid", "skin"});
  o->colour_bgr = r.Vec3("colour_bgr", o->colour_bgr, 0.0, 255.0);
  o->colour2_bgr = r.Vec3("colour2_bgr", o->colour2_bgr, 0.0, 255.0);
  o->motion_amplitude_m = r.Vec3("motion_amplitude_m", Eigen::Vector3d::Zero(), -5.0, 5.0);
  o->motion_period_s = r.Number("motion_period_s", 0.0, 0.0, 1000.0);
  // 0: no motion. Otherwise a physical period: 0.1 s (a 10 Hz shake) or longer; a shorter one
  // aliases at any frame rate and, near 0, turns the positions into NaN.
  r.Fail(o->motion_period_s != 0.0 && o->motion_period_s < 0.1, "motion_period_s",
         "must be 0 (no motion) or at least 0.1 s");
  r.Fail(!o->motion_amplitude_m.isZero() && o->motion_period_s <= 0.0, "motion_period_s",
         "must be > 0 when motion_amplitude_m is set");
}

void ParseK1Table(const json& v, Reader& r, CameraSpec* c);

void ParseHeadGeometry(Reader& r, HeadGeometry* g) {
  g->baseline_m = r.Number("baseline_m", g->baseline_m, 0.01, 2.0);
  g->tilt_above_pan_m = r.Number("tilt_above_pan_m", g->tilt_above_pan_m, -0.5, 0.5);
  g->vergence_forward_m = r.Number("vergence_forward_m", g->vergence_forward_m, -0.5, 0.5);
  for (const Eye eye : {Eye::kLeft, Eye::kRight}) {
    const bool left = eye == Eye::kLeft;
    r.Object(left ? "left_camera" : "right_camera", [&](Reader& c) {
      Eigen::Vector3d& offset = left ? g->left_camera_offset_m : g->right_camera_offset_m;
      Eigen::Vector3d& rotation = left ? g->left_camera_rotation : g->right_camera_rotation;
      offset = c.Vec3("offset_m", offset, -0.5, 0.5);
      rotation = c.Vec3("rotation_deg", rotation * 180.0 / kPi, -30.0, 30.0) * kPi / 180.0;
      c.Fail(rotation.norm() > kPi / 6.0, "rotation_deg", "turns by more than 30 deg");
    });
  }
  r.Fail(!g->Check(), "", "is not a valid head geometry");
}

void ParseCamera(Reader& r, const Scenario& s, CameraSpec* c) {
  if (r.Has("zoom_centre_px")) {
    const auto v = r.Numbers("zoom_centre_px", 2, 2, 0.0, 4096.0);
    c->zoom_centre_px = {v[0], v[1]};
  } else {
    c->zoom_centre_px = {s.width / 2.0, s.height / 2.0};
  }
  r.Fail(c->zoom_centre_px.x() >= s.width || c->zoom_centre_px.y() >= s.height, "zoom_centre_px",
         "must lie in the image");
  const double scale = s.width / 320.0;
  c->fx_px = c->fy_px = Eigen::Vector2d(0, 277.128 * scale);
  for (auto [key, field] : {std::pair{"fx_px", &c->fx_px}, std::pair{"fy_px", &c->fy_px}})
    if (r.Has(key)) {
      const auto v = r.Numbers(key, 2, 2, -1e5, 1e5);
      *field = {v[0], v[1]};
    }
  c->zoom_max = r.Number("zoom_max", 9.5, 1.0, 100.0);
  if (r.Has("k1_by_zoom")) {
    const json& v = r.Raw("k1_by_zoom");
    r.Fail(!v.is_array() || v.empty() || v.size() > 64, "k1_by_zoom",
           "must be a list of 1 to 64 [zoom, k1] pairs");
    ParseK1Table(v, r, c);
  }
  r.Fail(!CameraModelOf(*c, s.width, s.height).Check(), "",
         "is not a physical camera (focal lengths 0.04-250 image widths over the zoom range, "
         "fx/fy 0.5-2)");
}

void ParseK1Table(const json& v, Reader& r, CameraSpec* c) {
  double last = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const json& e = v[i];
    r.Fail(!e.is_array() || e.size() != 2 || !e[0].is_number() || !e[1].is_number(), "k1_by_zoom",
           "must be a list of [zoom, k1] pairs");
    const double z = e[0].get<double>(), k1 = e[1].get<double>();
    r.Fail(!std::isfinite(z) || z < 1.0 || z > 100.0 || z <= last, "k1_by_zoom",
           "zooms must be 1-100 and increase");
    r.Fail(!std::isfinite(k1) || std::abs(k1) > 2.0, "k1_by_zoom", "k1 must be within [-2, 2]");
    c->k1_by_zoom.emplace_back(z, k1);
    last = z;
  }
}

void ParseBoard(Reader& r, CalibrationBoardSpec* b) {
  b->board = r.String("board", "");
  r.Fail(b->board.empty(), "board", "is required (a board spec, docs/calibration.md)");
  try {
    calib::ParseBoardSpec(b->board);
  } catch (const std::invalid_argument& e) {
    r.Fail(true, "board", e.what());
  }
  double last_t = -1;
  r.List("stations", 1000, [&](Reader& k, std::size_t) {
    BoardStation st;
    st.t_s = k.RequiredNumber("t_s", 0.0, 1e6);
    k.Fail(st.t_s <= last_t, "t_s", "must increase along the stations");
    last_t = st.t_s;
    k.Fail(!k.Has("position_m"), "position_m", "is required");
    st.position_m = k.Vec3("position_m", st.position_m, -kRoom, kRoom);
    st.rotation_deg = k.Vec3("rotation_deg", st.rotation_deg, -180.0, 180.0);
    b->stations.push_back(st);
  });
  r.Fail(b->stations.empty(), "stations", "must hold at least one station");
  if (r.Has("kinematic_stations")) {
    const auto v = r.Numbers("kinematic_stations", 1, 16, 0, b->stations.size() - 1.0);
    for (double x : v) {
      r.Fail(x != std::floor(x), "kinematic_stations", "must hold station indices");
      b->kinematic_stations.push_back(static_cast<int>(x));
    }
  }
}

}  // namespace

ZoomCameraModel CameraModelOf(const CameraSpec& c, int width, int height) {
  ZoomCameraModel m;
  m.width = width;
  m.height = height;
  m.zoom_centre_x = c.zoom_centre_px.x();
  m.zoom_centre_y = c.zoom_centre_px.y();
  m.zoom_min = 1.0;
  m.zoom_max = c.zoom_max;
  m.fx_intercept_px = c.fx_px.x();
  m.fx_slope_px = c.fx_px.y();
  m.fy_intercept_px = c.fy_px.x();
  m.fy_slope_px = c.fy_px.y();
  m.k1_by_zoom = c.k1_by_zoom;
  return m;
}

const char* ObjectTypeName(ObjectType type) {
  switch (type) {
    case ObjectType::kCup:
      return "cup";
    case ObjectType::kBox:
      return "box";
    case ObjectType::kBall:
      return "ball";
    case ObjectType::kPoster:
      return "poster";
  }
  return "?";
}

const ObjectSpec* Scenario::FindObject(const std::string& id) const {
  for (const auto& o : objects)
    if (o.id == id) return &o;
  return nullptr;
}

Scenario ParseScenario(const std::string& text, const std::string& origin) {
  CheckStructure(text, origin, "scenario file", ScenarioLimits());
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse errors and number overflow
    THROW_CHECK_MSG(false, origin << ": not valid JSON: " << e.what());
  }
  Scenario s;
  {
    Reader r(j, "", origin);
    s.name = r.String("name", "");
    r.Fail(s.name.empty(), "name", "is required");
    s.description = r.String("description", "");
    s.duration_s = r.Number("duration_s", 10.0, 0.01, 3600.0);
    s.frame_rate_hz = r.Number("frame_rate_hz", 30.0, 1.0, 240.0);
    const double seed = r.Number("seed", 1, 0, 4294967295.0);
    r.Fail(seed != std::floor(seed), "seed", "must be a whole number");
    s.seed = static_cast<unsigned>(seed);
    const std::string res = r.String("resolution", "320x240", {"320x240", "640x480"});
    s.width = res == "640x480" ? 640 : 320;
    s.height = res == "640x480" ? 480 : 240;
    r.Object("head", [&](Reader& h) {
      s.head.position_m = h.Vec3("position_m", s.head.position_m, -kRoom, kRoom);
      s.head.initial_fixate = h.String("initial_fixate", "");
      if (h.Has("initial_joints_deg")) {
        const auto v = h.Numbers("initial_joints_deg", 4, 4, -180.0, 180.0);
        s.head.initial_joints_deg = Eigen::Vector4d(v[0], v[1], v[2], v[3]);
      }
      s.head.initial_zoom = h.Number("initial_zoom", 1.0, 1.0, 9.5);
      h.Object("geometry", [&](Reader& g) { ParseHeadGeometry(g, &s.head.geometry); });
    });
    r.Object("person", [&](Reader& p) { ParsePerson(p, &s.person); });
    if (!r.Has("person")) s.person.path.push_back(PathPoint{});
    r.List("objects", 64, [&](Reader& o, std::size_t) {
      ObjectSpec obj;
      ParseObject(o, &obj);
      o.Fail(s.FindObject(obj.id) != nullptr, "id",
             "duplicates another object's id '" + obj.id + "'");
      s.objects.push_back(obj);
    });
    r.Object("table", [&](Reader& t) {
      s.table.present = t.Bool("present", true);
      s.table.position_m = t.Vec3("position_m", s.table.position_m, -kRoom, kRoom);
      s.table.size_m = t.Vec3("size_m", s.table.size_m, 0.05, 5.0);
    });
    r.Object("wall", [&](Reader& w) {
      s.wall.brick_bgr = w.Vec3("brick_bgr", s.wall.brick_bgr, 0.0, 255.0);
      s.wall.texture = w.String("texture", "brick", {"brick", "wood", "plain"});
    });
    r.Object("floor", [&](Reader& f) {
      s.floor.colour_bgr = f.Vec3("colour_bgr", s.floor.colour_bgr, 0.0, 255.0);
      s.floor.texture = f.String("texture", "noise", {"noise", "wood"});
    });
    r.Object("lighting", [&](Reader& l) {
      s.lighting.direction = l.Vec3("direction", s.lighting.direction, -1.0, 1.0);
      l.Fail(s.lighting.direction.norm() < 0.1, "direction", "must not be (near) zero");
      s.lighting.intensity = l.Number("intensity", 1.0, 0.2, 2.0);
    });
    r.Object("camera", [&](Reader& c) {
      s.camera.emplace();
      ParseCamera(c, s, &*s.camera);
    });
    r.Object("right_camera", [&](Reader& c) {
      s.right_camera.emplace();
      ParseCamera(c, s, &*s.right_camera);
      c.Fail(std::abs(s.right_camera->zoom_max - (s.camera ? s.camera->zoom_max : 9.5)) > 1e-9,
             "zoom_max", "must be the left camera's (both lenses take the same zoom command)");
    });
    r.Object("calibration_board", [&](Reader& b) {
      s.calibration_board.emplace();
      ParseBoard(b, &*s.calibration_board);
    });
    r.Object("noise", [&](Reader& n) {
      s.noise.image_sigma = n.Number("image_sigma", 2.0, 0.0, 50.0);
      s.noise.motion_blur = n.Bool("motion_blur", false);
      s.noise.exposure_s = n.Number("exposure_s", 0.02, 0.0, 0.2);
      s.noise.gaze_sensor_sigma_deg = n.Number("gaze_sensor_sigma_deg", 1.0, 0.0, 45.0);
      s.noise.gaze_sensor_head_sigma_m = n.Number("gaze_sensor_head_sigma_m", 0.005, 0.0, 1.0);
      s.noise.gaze_sensor_dropout = n.Number("gaze_sensor_dropout", 0.02, 0.0, 1.0);
      s.noise.gaze_sensor_range_m = n.Number("gaze_sensor_range_m", 1.6, 0.1, 10.0);
    });
  }
  // Cross-references.
  const std::string& fix = s.head.initial_fixate;
  THROW_CHECK_MSG(
      fix.empty() || fix == "face" || s.FindObject(fix),
      origin << ": head.initial_fixate: '" << fix << "' is neither 'face' nor an object id");
  THROW_CHECK_MSG(!(fix == "face" && !s.person.present),
                  origin << ": head.initial_fixate: 'face' needs a person");
  for (std::size_t i = 0; i < s.person.gaze.size(); ++i) {
    const auto& g = s.person.gaze[i];
    THROW_CHECK_MSG(g.target_point_m || g.target_id == "head" || s.FindObject(g.target_id),
                    origin << ": person.gaze[" << i << "].target: '" << g.target_id
                           << "' is neither 'head' nor an object id");
  }
  return s;
}

Scenario LoadScenario(const std::string& path) {
  return ParseScenario(ReadBoundedText(path, "scenario file", ScenarioLimits()), path);
}

}  // namespace ag::sim
