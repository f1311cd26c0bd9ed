#include "core/sim/evaluation_scenes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/util/check.h"

namespace ag::sim {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kTableTopM = 0.72;
constexpr double kTableWidthM = 1.2, kTableDepthM = 0.5;
constexpr double kEyeHeightM = 1.22;    // a seated person's (person_model.h)
constexpr double kLookS = 7.0;          // each look at an object
constexpr double kFirstLookS = 2.0;     // after looking at the head
constexpr double kMinApartM = 0.15;     // object centres at least this far apart
constexpr double kMinGapM = 0.05;       // and their footprints at least this far apart
constexpr double kSightMarginM = 0.02;  // a line of sight passes other objects this far off
constexpr double kReachM = 0.45;        // objects within this of the person's midline

struct Placed {
  std::string type;
  Eigen::Vector3d bottom;  // bottom centre
  double radius;           // of the footprint's bounding circle
  double height;
  std::vector<double> size;
  double yaw_deg = 0.0;
  Eigen::Vector3d Centre() const { return bottom + Eigen::Vector3d(0, height / 2, 0); }
};

class Draw {
 public:
  explicit Draw(unsigned seed) : rng_(seed * 2246822519u + 3266489917u) {}
  double Uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng_); }
  int Int(int lo, int hi) { return std::uniform_int_distribution<>(lo, hi)(rng_); }
  bool Chance(double p) { return Uniform(0, 1) < p; }
  Eigen::Vector3d Colour(double lo = 20, double hi = 240) {
    return {std::round(Uniform(lo, hi)), std::round(Uniform(lo, hi)), std::round(Uniform(lo, hi))};
  }
  std::mt19937& Engine() { return rng_; }

 private:
  std::mt19937 rng_;
};

double Luma(const Eigen::Vector3d& bgr) {
  return 0.114 * bgr.x() + 0.587 * bgr.y() + 0.299 * bgr.z();
}

// A second colour at least 60 grey levels from the first, so the pattern has contrast.
Eigen::Vector3d ContrastingColour(Draw* d, const Eigen::Vector3d& first) {
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d c = d->Colour();
    if (std::abs(Luma(c) - Luma(first)) >= 60) return c;
  }
  return Luma(first) > 128 ? Eigen::Vector3d(30, 30, 30) : Eigen::Vector3d(235, 235, 235);
}

// Skin tones (BGR) from dark to light, as the skin chart sees them.
Eigen::Vector3d SkinColour(Draw* d) {
  const double k = d->Uniform(0.0, 1.0);
  const Eigen::Vector3d dark(45, 70, 110), light(160, 185, 230);
  Eigen::Vector3d c = dark + k * (light - dark);
  for (int i = 0; i < 3; ++i) c[i] = std::round(std::clamp(c[i] + d->Uniform(-8, 8), 0.0, 255.0));
  return c;
}

Placed DrawObject(Draw* d) {
  Placed p;
  const int type = d->Int(0, 2);
  const double s = d->Uniform(0.03, 0.18);  // the largest dimension
  if (type == 0) {
    p.type = "cup";
    const double r = std::clamp(d->Uniform(0.25, 0.5) * s, 0.015, 0.06);
    p.size = {r, s};
    p.radius = r;
    p.height = s;
  } else if (type == 1) {
    p.type = "box";
    const double h = d->Uniform(0.5, 1.0) * s, depth = d->Uniform(0.5, 1.0) * s;
    p.size = {s, h, depth};
    p.radius = 0.5 * std::hypot(s, depth);
    p.height = h;
    p.yaw_deg = std::round(d->Uniform(-40, 40));
  } else {
    p.type = "ball";
    p.size = {s / 2};
    p.radius = s / 2;
    p.height = s;
  }
  return p;
}

// Whether the segment a-b passes through (or within the margin of) the object's upright bounding
// cylinder.
bool Blocks(const Placed& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  for (int i = 1; i < 100; ++i) {
    const Eigen::Vector3d p = a + (b - a) * (i / 100.0);
    if (p.y() < o.bottom.y() - kSightMarginM || p.y() > o.bottom.y() + o.height + kSightMarginM)
      continue;
    if (std::hypot(p.x() - o.bottom.x(), p.z() - o.bottom.z()) < o.radius + kSightMarginM)
      return true;
  }
  return false;
}

Json Vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

// Rounded to 1/per_unit (the nearest double to the decimal, so the JSON reads 1.015,
// not 1.0150...1).
double Round(double x, double per_unit = 1000) { return std::round(x * per_unit) / per_unit; }

}  // namespace

unsigned EvaluationFirstSeed(EvaluationSet set) {
  return set == EvaluationSet::kTuning ? 1u : 100001u;
}

const char* EvaluationSetName(EvaluationSet set) {
  return set == EvaluationSet::kTuning ? "tuning" : "test";
}

EvaluationSet ParseEvaluationSet(const std::string& text) {
  if (text == "tuning") return EvaluationSet::kTuning;
  if (text == "test") return EvaluationSet::kTest;
  THROW_CHECK_MSG(false, "evaluation set '" << text << "': expected 'tuning' or 'test'");
  return EvaluationSet::kTuning;
}

std::string EvaluationSceneJson(unsigned seed) {
  Draw d(seed);
  // Each draw its own statement: the order of a call's arguments is unspecified in C++, and a scene
  // must be the same whichever compiler built it. (The order is the one GCC's builds used when the
  // sets were first measured.)
  const double person_z = Round(d.Uniform(1.0, 1.35));
  const double person_x = Round(d.Uniform(-0.25, 0.25));
  const Eigen::Vector3d person(person_x, 0.0, person_z);
  // The table between the person and the head, its near edge 17 cm in front of the person.
  const double table_z = person.z() - 0.17 - kTableDepthM / 2;
  const Eigen::Vector3d eye(person.x(), kEyeHeightM, person.z() - 0.08);
  // The default head's two cameras (baseline 0.30 m, 0.10 m above the pan axis, 3 cm forward).
  const std::array<Eigen::Vector3d, 2> cameras = {Eigen::Vector3d(0.15, 1.3, 0.03),
                                                  Eigen::Vector3d(-0.15, 1.3, 0.03)};

  // Objects: drawn and placed until 2-4 fit (each on the table, apart from the others, none
  // hiding a looked-at one from the person's eyes or the head's cameras).
  const int wanted = d.Int(2, 4);
  const int looks = std::min(wanted, d.Int(2, 3));
  std::vector<Placed> objects;
  for (int attempt = 0; attempt < 2000 && static_cast<int>(objects.size()) < wanted; ++attempt) {
    Placed o = DrawObject(&d);
    const double half_w = kTableWidthM / 2 - o.radius - 0.02;
    const double half_d = kTableDepthM / 2 - o.radius - 0.02;
    const double x_lo = std::max(-half_w, person.x() - kReachM);
    const double x_hi = std::min(half_w, person.x() + kReachM);
    const double z = Round(table_z + d.Uniform(-half_d, half_d));
    const double x = Round(d.Uniform(x_lo, x_hi));
    o.bottom = Eigen::Vector3d(x, kTableTopM, z);
    bool ok = true;
    for (const Placed& p : objects) {
      const double apart = std::hypot(o.bottom.x() - p.bottom.x(), o.bottom.z() - p.bottom.z());
      ok = ok && apart >= std::max(kMinApartM, o.radius + p.radius + kMinGapM);
    }
    if (!ok) continue;
    // The first `looks` objects are looked at: nothing may stand in their lines of sight.
    std::vector<Placed> all = objects;
    all.push_back(o);
    for (std::size_t t = 0; t < all.size() && ok; ++t) {
      if (static_cast<int>(t) >= looks) break;
      for (std::size_t k = 0; k < all.size() && ok; ++k)
        if (k != t)
          ok = !Blocks(all[k], eye, all[t].Centre()) &&
               !Blocks(all[k], cameras[0], all[t].Centre()) &&
               !Blocks(all[k], cameras[1], all[t].Centre());
    }
    if (ok) objects.push_back(o);
  }
  THROW_CHECK_MSG(static_cast<int>(objects.size()) >= std::max(2, looks),
                  "evaluation scene " << seed << ": could not place the objects");

  Json s;
  s["name"] = "eval_" + std::to_string(seed);
  s["description"] =
      "A randomised evaluation scene (core/sim/evaluation_scenes.h, docs/evaluation.md): a seated "
      "person looks at the head, then in turn at objects on the table.";
  const int n_looks = std::min<int>(looks, static_cast<int>(objects.size()));
  s["duration_s"] = kFirstLookS + kLookS * n_looks;
  s["frame_rate_hz"] = 30;
  s["seed"] = seed;
  s["head"] = {{"position_m", Vec(Eigen::Vector3d(0, 1.2, 0))}, {"initial_fixate", "face"}};
  Json gaze = Json::array({{{"t_s", 0.0}, {"target", "head"}}});
  const std::array<const char*, 4> names = {"a", "b", "c", "d"};
  for (int k = 0; k < n_looks; ++k)
    gaze.push_back({{"t_s", kFirstLookS + kLookS * k},
                    {"target", std::string("object_") + names[static_cast<std::size_t>(k)]}});
  s["person"] = {
      {"seated", true},
      {"path", Json::array({{{"t_s", 0.0}, {"position_m", Vec(person)}, {"yaw_deg", 0.0}}})},
      {"gaze", gaze},
      {"head_follow", Round(d.Uniform(0.2, 0.7), 100)}};
  s["table"] = {{"position_m", Vec(Eigen::Vector3d(0, 0, Round(table_z)))},
                {"size_m", Vec(Eigen::Vector3d(kTableWidthM, kTableTopM, kTableDepthM))}};
  Json objs = Json::array();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Placed& p = objects[i];
    const bool looked_at = static_cast<int>(i) < n_looks;
    static const std::array<const char*, 3> patterns = {"stripes", "checker", "noise"};
    std::string texture = patterns[static_cast<std::size_t>(d.Int(0, 2))];
    if (!looked_at && d.Chance(0.5)) texture = "solid";
    const Eigen::Vector3d c1 = d.Colour();
    Json o = {{"id", std::string("object_") + names[i]},
              {"type", p.type},
              {"position_m", Vec(p.bottom)},
              {"size_m", Json::array()},
              {"texture", texture},
              {"colour_bgr", Vec(c1)},
              {"colour2_bgr", Vec(ContrastingColour(&d, c1))}};
    for (double v : p.size) o["size_m"].push_back(Round(v));
    if (p.yaw_deg != 0.0) o["yaw_deg"] = p.yaw_deg;
    objs.push_back(o);
  }
  s["objects"] = objs;
  // The room: a third of the walls skin-coloured (the paper's lab had wooden walls).
  static const std::array<const char*, 3> walls = {"brick", "plain", "wood"};
  const std::string wall = walls[static_cast<std::size_t>(d.Int(0, 2))];
  const Eigen::Vector3d wall_colour = d.Chance(1.0 / 3) ? SkinColour(&d) : d.Colour(40, 220);
  s["wall"] = {{"texture", wall}, {"brick_bgr", Vec(wall_colour)}};
  const bool wooden_floor = d.Chance(0.4);
  s["floor"] = {{"texture", wooden_floor ? "wood" : "noise"},
                {"colour_bgr", Vec(wooden_floor ? SkinColour(&d) : d.Colour(50, 170))}};
  const double lamp_z = Round(d.Uniform(-0.8, 0.2), 100);
  const double lamp_y = Round(d.Uniform(0.5, 1.0), 100);
  const double lamp_x = Round(d.Uniform(-0.6, 0.6), 100);
  s["lighting"] = {{"direction", Vec(Eigen::Vector3d(lamp_x, lamp_y, lamp_z))},
                   {"intensity", Round(d.Uniform(0.75, 1.25), 100)}};
  s["noise"] = {{"image_sigma", Round(d.Uniform(1.0, 3.0), 10)},
                {"gaze_sensor_sigma_deg", Round(d.Uniform(0.5, 2.0), 100)}};
  return s.dump(2) + "\n";
}

Scenario EvaluationScene(unsigned seed) {
  return ParseScenario(EvaluationSceneJson(seed), "evaluation scene " + std::to_string(seed));
}

std::vector<Look> LooksOf(const Scenario& s) {
  std::vector<Look> looks;
  for (std::size_t k = 0; k < s.person.gaze.size(); ++k) {
    const GazeKeyframe& g = s.person.gaze[k];
    if (g.target_id.empty() || g.target_id == "head") continue;
    const double end = k + 1 < s.person.gaze.size() ? s.person.gaze[k + 1].t_s : s.duration_s;
    looks.push_back({g.target_id, g.t_s, end});
  }
  return looks;
}

}  // namespace ag::sim
