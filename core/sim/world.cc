#include "core/sim/world.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "core/geometry/rotation.h"
#include "core/sim/calibration_board.h"
#include "core/util/check.h"

namespace ag::sim {
namespace {

constexpr double kSaccadeS = 0.08;   // eyes reach a new target in about 80 ms
constexpr double kHeadShiftS = 0.5;  // the head follows more slowly
constexpr double kUpperArmM = 0.30, kForearmM = 0.28;

double SmoothStep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

std::uint64_t HashString(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

Eigen::Isometry3d Pose(const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = r;
  p.translation() = t;
  return p;
}

// Rotation taking +y to the unit vector d (for limbs built along y).
Eigen::Matrix3d AlignY(const Eigen::Vector3d& d) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(), d.normalized())
      .toRotationMatrix();
}

Instance Make(const Mesh* mesh, const Texture* tex, const Eigen::Isometry3d& pose, std::uint16_t id,
              float ambient = 0.55f, float diffuse = 0.55f) {
  Instance i;
  i.mesh = mesh;
  i.material.texture = tex;
  i.material.ambient = ambient;
  i.material.diffuse = diffuse;
  i.world_from_object = pose.cast<float>();
  i.id = id;
  return i;
}

// Entry and exit of a line through an axis-aligned box.
std::optional<std::pair<double, double>> SlabInterval(const Eigen::Vector3d& o,
                                                      const Eigen::Vector3d& d,
                                                      const Eigen::Vector3d& lo,
                                                      const Eigen::Vector3d& hi) {
  double t0 = -std::numeric_limits<double>::infinity(),
         t1 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d(i)) < 1e-15) {
      if (o(i) < lo(i) || o(i) > hi(i)) return std::nullopt;
      continue;
    }
    double a = (lo(i) - o(i)) / d(i), b = (hi(i) - o(i)) / d(i);
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (t0 > t1) return std::nullopt;
  return std::make_pair(t0, t1);
}

// Ray against an axis-aligned box [lo, hi] (in the box's frame); returns the entry distance.
std::optional<double> RayBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                             const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const auto span = SlabInterval(o, d, lo, hi);
  if (!span || span->first <= 1e-9) return std::nullopt;  // missed, or starting inside
  return span->first;
}

std::optional<double> RaySphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                const Eigen::Vector3d& c, double r) {
  const Eigen::Vector3d oc = o - c;
  const double b = oc.dot(d), q = oc.squaredNorm() - r * r, disc = b * b - q;
  if (disc < 0) return std::nullopt;
  const double t = -b - std::sqrt(disc);
  return t > 1e-9 ? std::optional<double>(t) : std::nullopt;
}

// Closed cylinder, axis y from 0 to h, radius r, in its own frame.
std::optional<double> RayCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r,
                                  double h) {
  std::optional<double> best;
  const double a = d.x() * d.x() + d.z() * d.z();
  if (a > 1e-15) {
    const double b = o.x() * d.x() + o.z() * d.z(), c = o.x() * o.x() + o.z() * o.z() - r * r;
    const double disc = b * b - a * c;
    if (disc >= 0) {
      const double t = (-b - std::sqrt(disc)) / a;
      const double y = o.y() + t * d.y();
      if (t > 1e-9 && y >= 0 && y <= h) best = t;
    }
  }
  for (double y_cap : {0.0, h}) {
    if (std::abs(d.y()) < 1e-15) continue;
    const double t = (y_cap - o.y()) / d.y();
    const Eigen::Vector3d p = o + t * d;
    if (t > 1e-9 && p.x() * p.x() + p.z() * p.z() <= r * r && (!best || t < *best)) best = t;
  }
  return best;
}

}  // namespace

struct World::ObjectAsset {
  ObjectSpec spec;
  Mesh mesh;
  Texture texture;
  Eigen::Vector3d centre_in_object;  // the looked-at point
};

World::World(Scenario scenario, const std::string& face_photo_path)
    : scenario_(std::move(scenario)), person_(PersonModel::Build(face_photo_path)) {
  const cv::Scalar skin = cv::mean(person_->skin.Image());
  for (const ObjectSpec& spec : scenario_.objects) {
    auto a = std::make_unique<ObjectAsset>();
    a->spec = spec;
    const cv::Scalar c1(spec.colour_bgr.x(), spec.colour_bgr.y(), spec.colour_bgr.z());
    const cv::Scalar c2(spec.colour2_bgr.x(), spec.colour2_bgr.y(), spec.colour2_bgr.z());
    if (spec.texture == "stripes") {
      a->texture = StripeTexture(256, 128, 6, c1, c2);
    } else if (spec.texture == "checker") {
      a->texture = CheckerTexture(256, 8, c1, c2);
    } else if (spec.texture == "noise") {
      a->texture = NoiseTexture(256, c1, 0.5, 24.0, HashString(spec.id) ^ scenario_.seed);
    } else if (spec.texture == "skin") {
      a->texture = NoiseTexture(64, skin, 0.05, 16.0, HashString(spec.id));
    } else {
      a->texture = SolidTexture(c1);
    }
    const auto& s = spec.size_m;
    switch (spec.type) {
      case ObjectType::kCup:
        a->mesh = MakeCylinder(static_cast<float>(s[0]), static_cast<float>(s[1]), 32, 256, 128);
        a->centre_in_object = Eigen::Vector3d(0, s[1] / 2, 0);
        break;
      case ObjectType::kBox:
        a->mesh = MakeBox(Eigen::Vector3d(s[0], s[1], s[2]).cast<float>(), 1000.0f);
        for (auto& v : a->mesh.vertices) v.position.y() += static_cast<float>(s[1] / 2);
        a->centre_in_object = Eigen::Vector3d(0, s[1] / 2, 0);
        break;
      case ObjectType::kBall: {
        const float r = static_cast<float>(s[0]);
        a->mesh = MakeEllipsoid({r, r, r}, 16, 24);
        for (auto& v : a->mesh.vertices) v.position.y() += r;
        a->centre_in_object = Eigen::Vector3d(0, s[0], 0);
        break;
      }
      case ObjectType::kPoster:
        a->mesh = MakeQuad(static_cast<float>(s[0]), static_cast<float>(s[1]), 256, 256);
        a->centre_in_object = Eigen::Vector3d::Zero();
        break;
    }
    objects_.push_back(std::move(a));
  }
  wall_ = MakeQuad(10.0f, 4.0f, 10.0f * 256.0f, 4.0f * 256.0f);  // 256 texels per m
  const Eigen::Vector3d& wc = scenario_.wall.brick_bgr;
  const cv::Scalar wall_colour(wc.x(), wc.y(), wc.z());
  if (scenario_.wall.texture == "wood")
    wall_texture_ = WoodTexture(256, scenario_.seed + 5, wall_colour);
  else if (scenario_.wall.texture == "plain")
    wall_texture_ = NoiseTexture(256, wall_colour, 0.04, 12.0, scenario_.seed + 5);
  else
    wall_texture_ = BrickTexture(256, wall_colour, cv::Scalar(190, 195, 200), scenario_.seed);
  floor_ = MakeQuad(10.0f, 10.0f, 10.0f * 128.0f, 10.0f * 128.0f);
  const Eigen::Vector3d& fc = scenario_.floor.colour_bgr;
  const cv::Scalar floor_colour(fc.x(), fc.y(), fc.z());
  floor_texture_ = scenario_.floor.texture == "wood"
                       ? WoodTexture(256, scenario_.seed + 7, floor_colour)
                       : NoiseTexture(256, floor_colour, 0.45, 20.0, scenario_.seed + 7);
  table_ = MakeBox(scenario_.table.size_m.cast<float>(), 400.0f);
  for (auto& v : table_.vertices)
    v.position.y() -= static_cast<float>(scenario_.table.size_m.y() / 2);
  table_texture_ = WoodTexture(256, scenario_.seed + 11);
  if (scenario_.calibration_board)
    board_ = std::make_unique<CalibrationBoard>(*scenario_.calibration_board);
}

World::~World() = default;

Eigen::Vector3d World::RobotHeadPoint() const {
  return scenario_.head.position_m + Eigen::Vector3d(0, 0.10, 0.03);
}

WorldState World::StateAt(double t) const {
  WorldState s;
  s.t_s = t;
  for (const auto& a : objects_) {
    ObjectState o;
    o.id = a->spec.id;
    Eigen::Vector3d p = a->spec.position_m;
    if (a->spec.motion_period_s > 0)
      p += a->spec.motion_amplitude_m * std::sin(2 * kPi * t / a->spec.motion_period_s);
    // Posters face the robot head (-z) at yaw 0.
    const double yaw =
        DegToRad(a->spec.yaw_deg) + (a->spec.type == ObjectType::kPoster ? kPi : 0.0);
    o.world_from_object = Pose(RotY(yaw), p);
    o.centre_m = o.world_from_object * a->centre_in_object;
    s.objects.push_back(o);
  }
  s.person = PersonAt(t, s.objects);
  if (board_) {
    s.world_from_board = board_->WorldFromBoard(t);
    s.board_station = board_->StationAt(t);
  }
  return s;
}

PersonState World::PersonAt(double t, const std::vector<ObjectState>& objects) const {
  const PersonSpec& spec = scenario_.person;
  PersonState p;
  p.present = spec.present && t >= spec.enter_s && t <= spec.leave_s;

  // Body: piecewise-linear path.
  const auto& path = spec.path;
  Eigen::Vector3d pos = path.front().position_m;
  double yaw = path.front().yaw_deg;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (t <= path[i - 1].t_s) break;
    const double f = std::min(1.0, (t - path[i - 1].t_s) / (path[i].t_s - path[i - 1].t_s));
    pos = path[i - 1].position_m + f * (path[i].position_m - path[i - 1].position_m);
    yaw = path[i - 1].yaw_deg + f * (path[i].yaw_deg - path[i - 1].yaw_deg);
  }
  p.world_from_body = Pose(RotY(kPi - DegToRad(yaw)), pos);
  const double eye_h = spec.seated ? 1.22 : 1.62;

  // Gaze targets: the current keyframe's and the previous one's, blended over a saccade.
  auto target_of = [&](int k) -> std::pair<Eigen::Vector3d, std::string> {
    if (k < 0) return {RobotHeadPoint(), "head"};
    const GazeKeyframe& g = spec.gaze[k];
    if (g.target_point_m) return {*g.target_point_m, ""};
    if (g.target_id == "head") return {RobotHeadPoint(), "head"};
    for (const auto& o : objects)
      if (o.id == g.target_id) return {o.centre_m, o.id};
    return {RobotHeadPoint(), "head"};
  };
  int k = -1;
  for (std::size_t i = 0; i < spec.gaze.size(); ++i)
    if (spec.gaze[i].t_s <= t) k = static_cast<int>(i);
  const auto [to, to_id] = target_of(k);
  const Eigen::Vector3d from = target_of(k - 1).first;
  const double since = k >= 0 ? t - spec.gaze[k].t_s : 1e9;
  const Eigen::Vector3d eye_target = from + SmoothStep(since / kSaccadeS) * (to - from);
  const Eigen::Vector3d head_target = from + SmoothStep(since / kHeadShiftS) * (to - from);
  p.gaze_target_m = to;
  p.gaze_target_id = to_id;

  // Head: turns part of the way toward the target about a neck pivot.
  const Eigen::Vector3d pivot_in_body(0, eye_h - 0.10, -0.03), head_from_pivot(0, 0.10, 0.03);
  const Eigen::Vector3d d_body =
      (p.world_from_body.inverse() * head_target - (pivot_in_body + head_from_pivot)).normalized();
  const double target_yaw = std::atan2(d_body.x(), d_body.z());
  const double target_pitch = std::asin(std::clamp(d_body.y(), -1.0, 1.0));
  // The eyes turn at most ~40 deg yaw and ~29 deg pitch in the head (kEyeYawReach, kEyePitchReach,
  // inside the eyeballs' own limits below): the head makes up the rest of a larger shift, as a
  // person's does, so the eyes reach what the person looks at whatever head_follow is.
  constexpr double kEyeYawReach = 0.7, kEyePitchReach = 0.5;
  const double head_yaw =
      std::clamp(std::clamp(spec.head_follow * target_yaw, target_yaw - kEyeYawReach,
                            target_yaw + kEyeYawReach),
                 -1.2, 1.2);
  const double head_pitch =
      std::clamp(std::clamp(spec.head_follow * target_pitch, target_pitch - kEyePitchReach,
                            target_pitch + kEyePitchReach),
                 -0.7, 0.7);
  p.world_from_head = p.world_from_body * Pose(RotY(head_yaw) * RotX(-head_pitch), pivot_in_body) *
                      Pose(Eigen::Matrix3d::Identity(), head_from_pivot);

  // Eyes: straight at the target, plus small smooth fixation jitter (deterministic per seed).
  const double jitter = DegToRad(spec.fixation_jitter_deg);
  const double ph = 0.37 * scenario_.seed;
  const double jy = jitter * (std::sin(2.3 * t + ph) + std::sin(5.9 * t + 2 * ph) * 0.6) / 1.17;
  const double jp = jitter * (std::sin(3.1 * t + 3 * ph) + std::sin(7.3 * t + ph) * 0.6) / 1.17;
  const Eigen::Matrix3d head_rot = p.world_from_head.linear();
  auto eye_dir = [&](const Eigen::Vector3d& centre_in_head) {
    const Eigen::Vector3d c = p.world_from_head * centre_in_head;
    Eigen::Vector3d d = head_rot.transpose() * (eye_target - c).normalized();
    double yaw_e = std::atan2(d.x(), d.z()) + jy,
           pitch_e = std::asin(std::clamp(d.y(), -1.0, 1.0)) + jp;
    yaw_e = std::clamp(yaw_e, -0.8, 0.8);  // eyes rotate at most ~45 deg in the head
    pitch_e = std::clamp(pitch_e, -0.6, 0.6);
    d = Eigen::Vector3d(std::sin(yaw_e) * std::cos(pitch_e), std::sin(pitch_e),
                        std::cos(yaw_e) * std::cos(pitch_e));
    return Eigen::Vector3d(head_rot * d);
  };
  p.right_eye_gaze = eye_dir(person_->RightEyeCentre());
  p.left_eye_gaze = eye_dir(person_->LeftEyeCentre());

  // Arms: hands at rest or waving, elbows by two-link inverse kinematics.
  for (int side_i = 0; side_i < 2; ++side_i) {
    const bool left = side_i == 1;
    const double side = left ? 1.0 : -1.0;  // body x points to the person's left
    const Eigen::Vector3d shoulder(side * 0.20, eye_h - 0.24, -0.02);
    const Eigen::Vector3d rest = spec.seated ? Eigen::Vector3d(side * 0.30, 0.76, 0.18)
                                             : Eigen::Vector3d(side * 0.24, eye_h - 0.80, 0.05);
    Eigen::Vector3d hand = rest;
    for (const Wave& w : spec.waves) {
      if ((w.hand == "left") != left || t < w.start_s || t > w.end_s + 0.3) continue;
      const double weight =
          SmoothStep((t - w.start_s) / 0.3) * (1.0 - SmoothStep((t - w.end_s) / 0.3));
      const Eigen::Vector3d raised(
          side * (0.30 + 0.10 * std::sin(2 * kPi * w.frequency_hz * (t - w.start_s))), eye_h + 0.02,
          0.12);
      hand = rest + weight * (raised - rest);
      if (weight > 0.5) p.waving = true;
    }
    for (const Occlusion& o : spec.occlusions) {
      if ((o.hand == "left") != left || t < o.start_s || t > o.end_s + 0.3) continue;
      const double weight =
          SmoothStep((t - o.start_s) / 0.3) * (1.0 - SmoothStep((t - o.end_s) / 0.3));
      // The palm ~10 cm in front of the eyes, across the middle of the face.
      const Eigen::Vector3d cover(0.0, eye_h - 0.01, 0.20);
      hand = rest + weight * (cover - rest);
      if (weight > 0.5) p.face_covered = true;
    }
    Eigen::Vector3d to_hand = hand - shoulder;
    double d = std::min(to_hand.norm(), kUpperArmM + kForearmM - 0.01);
    const Eigen::Vector3d u = to_hand.normalized();
    hand = shoulder + d * u;
    const double a = (d * d + kUpperArmM * kUpperArmM - kForearmM * kForearmM) / (2 * d);
    const double hgt = std::sqrt(std::max(0.0, kUpperArmM * kUpperArmM - a * a));
    Eigen::Vector3d bend(side * 0.3, -1.0, -0.3);
    bend = (bend - bend.dot(u) * u).normalized();
    const Eigen::Vector3d elbow = shoulder + a * u + hgt * bend;
    (left ? p.left_shoulder_m : p.right_shoulder_m) = p.world_from_body * shoulder;
    (left ? p.left_elbow_m : p.right_elbow_m) = p.world_from_body * elbow;
    (left ? p.left_hand_m : p.right_hand_m) = p.world_from_body * hand;
  }
  return p;
}

void World::Scene(const WorldState& s, std::vector<Instance>* out) const {
  out->clear();
  out->push_back(
      Make(&wall_, &wall_texture_, Pose(RotY(kPi), Eigen::Vector3d(0, 2.0, wall_z_m_)), kIdWall));
  out->push_back(
      Make(&floor_, &floor_texture_, Pose(RotX(-kPi / 2), Eigen::Vector3d(0, 0, 1.5)), kIdFloor));
  if (scenario_.table.present) {
    const Eigen::Vector3d top =
        scenario_.table.position_m + Eigen::Vector3d(0, scenario_.table.size_m.y(), 0);
    out->push_back(
        Make(&table_, &table_texture_, Pose(Eigen::Matrix3d::Identity(), top), kIdTable));
  }
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    out->push_back(Make(&objects_[i]->mesh, &objects_[i]->texture, s.objects[i].world_from_object,
                        static_cast<std::uint16_t>(kIdObjectBase + i)));
  }
  if (board_ && s.world_from_board)
    out->push_back(Make(&board_->Panel(), &board_->Face(), *s.world_from_board, kIdBoard));
  const PersonState& p = s.person;
  if (!p.present) return;
  const PersonModel& m = *person_;
  // The photo already carries its lighting: mostly ambient so it keeps its tones.
  out->push_back(Make(&m.head_front, &m.face, p.world_from_head, kIdPerson, 0.78f, 0.3f));
  out->push_back(Make(&m.head_back, &m.hair, p.world_from_head, kIdPerson, 0.7f, 0.4f));
  for (const Eigen::Vector3d* centre : {&m.RightEyeCentre(), &m.LeftEyeCentre()}) {
    const bool right = centre == &m.RightEyeCentre();
    const Eigen::Vector3d c = p.world_from_head * *centre;
    const Eigen::Matrix3d r =
        Eigen::Quaterniond::FromTwoVectors(p.world_from_head.linear().col(2),
                                           right ? p.right_eye_gaze : p.left_eye_gaze)
            .toRotationMatrix() *
        p.world_from_head.linear();
    out->push_back(Make(&m.eyeball, &m.eye, Pose(r, c), kIdEyes, 0.8f, 0.25f));
    out->push_back(Make(&m.socket, &m.socket_skin, Pose(p.world_from_head.linear(), c), kIdPerson));
  }
  const Eigen::Isometry3d& body = p.world_from_body;
  const double eye_h = scenario_.person.seated ? 1.22 : 1.62;
  out->push_back(Make(&m.torso, &m.shirt,
                      body * Pose(Eigen::Matrix3d::Identity(), {0, eye_h - 0.50, -0.08}),
                      kIdPerson));
  out->push_back(Make(&m.neck, &m.skin,
                      body * Pose(Eigen::Matrix3d::Identity(), {0, eye_h - 0.30, -0.06}), kIdPerson,
                      0.7f, 0.4f));
  // Legs: standing straight, or seated with the thighs forward (0.46 m seat height).
  for (double side : {-0.1, 0.1}) {
    if (scenario_.person.seated) {
      const Eigen::Vector3d hip(side, 0.46, -0.05), knee(side, 0.46, 0.38);
      out->push_back(Make(&m.thigh, &m.trousers, body * Pose(AlignY(knee - hip), hip), kIdPerson));
      out->push_back(Make(&m.shin, &m.trousers,
                          body * Pose(AlignY(Eigen::Vector3d(0, 1, 0)), {side, 0.0, 0.38}),
                          kIdPerson));
    } else {
      const Eigen::Vector3d hip(side, eye_h - 0.77, -0.08);
      out->push_back(Make(
          &m.thigh, &m.trousers,
          body * Pose(Eigen::Matrix3d::Identity(), hip - Eigen::Vector3d(0, 0.43, 0)), kIdPerson));
      out->push_back(Make(&m.shin, &m.trousers,
                          body * Pose(Eigen::Matrix3d::Identity(), {side, 0.0, -0.08}), kIdPerson));
    }
  }
  const Eigen::Vector3d* joints[2][3] = {{&p.right_shoulder_m, &p.right_elbow_m, &p.right_hand_m},
                                         {&p.left_shoulder_m, &p.left_elbow_m, &p.left_hand_m}};
  for (const auto& arm : joints) {
    out->push_back(
        Make(&m.upper_arm, &m.shirt, Pose(AlignY(*arm[1] - *arm[0]), *arm[0]), kIdPerson));
    out->push_back(Make(&m.forearm, &m.shirt, Pose(AlignY(*arm[2] - *arm[1]), *arm[1]), kIdPerson));
    out->push_back(
        Make(&m.hand, &m.skin, Pose(AlignY(*arm[2] - *arm[1]), *arm[2]), kIdHands, 0.7f, 0.4f));
  }
}

std::optional<std::pair<double, double>> World::IntersectObject(
    const WorldState& s, const std::string& id, const Eigen::Vector3d& origin,
    const Eigen::Vector3d& direction) const {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i]->spec.id != id) continue;
    const ObjectSpec& spec = objects_[i]->spec;
    const Eigen::Isometry3d inv = s.objects[i].world_from_object.inverse();
    const Eigen::Vector3d o = inv * origin, d = inv.linear() * direction.normalized();
    const auto& sz = spec.size_m;
    switch (spec.type) {
      case ObjectType::kBox:
        return SlabInterval(o, d, {-sz[0] / 2, 0, -sz[2] / 2}, {sz[0] / 2, sz[1], sz[2] / 2});
      case ObjectType::kPoster:
        return SlabInterval(o, d, {-sz[0] / 2, -sz[1] / 2, -1e-4}, {sz[0] / 2, sz[1] / 2, 1e-4});
      case ObjectType::kBall: {
        const Eigen::Vector3d oc = o - Eigen::Vector3d(0, sz[0], 0);
        const double b = oc.dot(d), disc = b * b - (oc.squaredNorm() - sz[0] * sz[0]);
        if (disc < 0) return std::nullopt;
        return std::make_pair(-b - std::sqrt(disc), -b + std::sqrt(disc));
      }
      case ObjectType::kCup: {
        // Infinite cylinder interval, clipped to the slab 0 <= y <= h.
        const double a = d.x() * d.x() + d.z() * d.z();
        double t0 = -std::numeric_limits<double>::infinity(),
               t1 = std::numeric_limits<double>::infinity();
        if (a > 1e-15) {
          const double b = o.x() * d.x() + o.z() * d.z(),
                       c = o.x() * o.x() + o.z() * o.z() - sz[0] * sz[0];
          const double disc = b * b - a * c;
          if (disc < 0) return std::nullopt;
          t0 = (-b - std::sqrt(disc)) / a;
          t1 = (-b + std::sqrt(disc)) / a;
        } else if (o.x() * o.x() + o.z() * o.z() > sz[0] * sz[0]) {
          return std::nullopt;
        }
        const auto slab = SlabInterval(o, d, {-1e9, 0, -1e9}, {1e9, sz[1], 1e9});
        if (!slab) return std::nullopt;
        t0 = std::max(t0, slab->first);
        t1 = std::min(t1, slab->second);
        if (t0 > t1) return std::nullopt;
        return std::make_pair(t0, t1);
      }
    }
  }
  return std::nullopt;
}

double World::DistanceToObject(const WorldState& s, const std::string& id,
                               const Eigen::Vector3d& p) const {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i]->spec.id != id) continue;
    const ObjectSpec& spec = objects_[i]->spec;
    const Eigen::Vector3d q = s.objects[i].world_from_object.inverse() * p;
    const auto& sz = spec.size_m;
    auto box = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
      return (q.cwiseMax(lo).cwiseMin(hi) - q).norm();  // 0 inside
    };
    switch (spec.type) {
      case ObjectType::kBox:
        return box({-sz[0] / 2, 0, -sz[2] / 2}, {sz[0] / 2, sz[1], sz[2] / 2});
      case ObjectType::kPoster:
        return box({-sz[0] / 2, -sz[1] / 2, 0}, {sz[0] / 2, sz[1] / 2, 0});
      case ObjectType::kBall:
        return std::max(0.0, (q - Eigen::Vector3d(0, sz[0], 0)).norm() - sz[0]);
      case ObjectType::kCup: {
        const double radial = std::max(0.0, std::hypot(q.x(), q.z()) - sz[0]);
        const double vertical = std::max({0.0, -q.y(), q.y() - sz[1]});
        return std::hypot(radial, vertical);
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

std::optional<RayHit> World::CastRay(const WorldState& s, const Eigen::Vector3d& origin,
                                     const Eigen::Vector3d& direction) const {
  const Eigen::Vector3d d = direction.normalized();
  std::optional<RayHit> best;
  auto consider = [&](std::optional<double> t, const std::string& id) {
    if (t && (!best || *t < best->distance_m)) best = RayHit{*t, origin + *t * d, id};
  };
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const ObjectSpec& spec = objects_[i]->spec;
    const Eigen::Isometry3d inv = s.objects[i].world_from_object.inverse();
    const Eigen::Vector3d o = inv * origin, dd = inv.linear() * d;
    const auto& sz = spec.size_m;
    switch (spec.type) {
      case ObjectType::kCup:
        consider(RayCylinder(o, dd, sz[0], sz[1]), spec.id);
        break;
      case ObjectType::kBox:
        consider(RayBox(o, dd, Eigen::Vector3d(-sz[0] / 2, 0, -sz[2] / 2),
                        Eigen::Vector3d(sz[0] / 2, sz[1], sz[2] / 2)),
                 spec.id);
        break;
      case ObjectType::kBall:
        consider(RaySphere(o, dd, Eigen::Vector3d(0, sz[0], 0), sz[0]), spec.id);
        break;
      case ObjectType::kPoster:
        consider(RayBox(o, dd, Eigen::Vector3d(-sz[0] / 2, -sz[1] / 2, -1e-4),
                        Eigen::Vector3d(sz[0] / 2, sz[1] / 2, 1e-4)),
                 spec.id);
        break;
    }
  }
  if (scenario_.table.present) {
    const Eigen::Vector3d c = scenario_.table.position_m, sz = scenario_.table.size_m;
    consider(RayBox(origin, d, c - Eigen::Vector3d(sz.x() / 2, 0, sz.z() / 2),
                    c + Eigen::Vector3d(sz.x() / 2, sz.y(), sz.z() / 2)),
             "table");
  }
  if (d.z() > 1e-12) consider((wall_z_m_ - origin.z()) / d.z(), "wall");
  if (d.y() < -1e-12) consider(-origin.y() / d.y(), "floor");
  return best;
}

}  // namespace ag::sim
