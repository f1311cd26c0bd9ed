// The virtual world of a scenario: the person (pose, gaze, hands over time), the objects, the
// table, the wall and the floor. StateAt(t) gives every pose at a time; Scene() turns a state into
// render instances; CastRay() intersects the analytic shapes (for the looked-at object's surface
// point). Immutable after construction; StateAt and the rest are const and thread-safe.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/sim/mesh.h"
#include "core/sim/person_model.h"
#include "core/sim/renderer.h"
#include "core/sim/scenario.h"

namespace ag::sim {

// Instance ids in the renderer's id buffer.
enum : std::uint16_t {
  kIdWall = 1,
  kIdFloor = 2,
  kIdTable = 3,
  kIdPerson = 10,
  kIdEyes = 11,
  kIdHands = 12,
  kIdBoard = 20,
  kIdObjectBase = 100
};

struct PersonState {
  bool present = false;
  Eigen::Isometry3d world_from_body =
      Eigen::Isometry3d::Identity();  // on the floor, facing +z_body
  Eigen::Isometry3d world_from_head = Eigen::Isometry3d::Identity();  // head frame (person_model.h)
  Eigen::Vector3d gaze_target_m = Eigen::Vector3d::Zero();            // the fixated point
  std::string gaze_target_id;                                         // object id, "head", or ""
  Eigen::Vector3d right_eye_gaze = -Eigen::Vector3d::UnitZ();         // unit, world
  Eigen::Vector3d left_eye_gaze = -Eigen::Vector3d::UnitZ();
  Eigen::Vector3d right_hand_m = Eigen::Vector3d::Zero(), left_hand_m = Eigen::Vector3d::Zero();
  bool face_covered = false;  // a hand is (more than half way) in front of the face
  Eigen::Vector3d right_elbow_m = Eigen::Vector3d::Zero(), left_elbow_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d right_shoulder_m = Eigen::Vector3d::Zero(),
                  left_shoulder_m = Eigen::Vector3d::Zero();
  bool waving = false;

  Eigen::Vector3d HeadOrigin() const { return world_from_head.translation(); }
  // Combined gaze: from the head origin, the mean of both eyes' directions.
  Eigen::Vector3d GazeDirection() const { return (right_eye_gaze + left_eye_gaze).normalized(); }
};

struct ObjectState {
  std::string id;
  Eigen::Isometry3d world_from_object = Eigen::Isometry3d::Identity();  // bottom centre, yaw
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();                   // the point people look at
};

struct WorldState {
  double t_s = 0.0;
  PersonState person;
  std::vector<ObjectState> objects;
  std::optional<Eigen::Isometry3d> world_from_board;  // the calibration board, when there is one
  std::size_t board_station = 0;                      // the station it stands at
};

struct RayHit {
  double distance_m = 0.0;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  std::string id;  // object id, "table", "wall", "floor", "person"
};

class CalibrationBoard;

class World {
 public:
  // `face_photo_path`: resources/faces/astronaut.png.
  World(Scenario scenario, const std::string& face_photo_path);
  ~World();

  const Scenario& GetScenario() const { return scenario_; }
  const PersonModel& Person() const { return *person_; }
  const CalibrationBoard* Board() const { return board_.get(); }  // nullptr without one
  // Where people look when they look at the robot head (between the cameras).
  Eigen::Vector3d RobotHeadPoint() const;

  WorldState StateAt(double t_s) const;
  void Scene(const WorldState& state, std::vector<Instance>* instances) const;
  // First surface hit by the ray among objects, table, wall and floor (not the person).
  std::optional<RayHit> CastRay(const WorldState& state, const Eigen::Vector3d& origin,
                                const Eigen::Vector3d& direction) const;
  // Where the line origin + t * unit(direction) enters and leaves an object (t_in <= t_out, both
  // may be negative); nullopt when it misses or the id is unknown.
  std::optional<std::pair<double, double>> IntersectObject(const WorldState& state,
                                                           const std::string& id,
                                                           const Eigen::Vector3d& origin,
                                                           const Eigen::Vector3d& direction) const;
  // Distance from a point to an object's surface (0 inside); +inf for an unknown id.
  double DistanceToObject(const WorldState& state, const std::string& id,
                          const Eigen::Vector3d& p) const;

 private:
  struct ObjectAsset;
  PersonState PersonAt(double t, const std::vector<ObjectState>& objects) const;

  Scenario scenario_;
  std::shared_ptr<const PersonModel> person_;
  std::vector<std::unique_ptr<ObjectAsset>> objects_;
  std::unique_ptr<CalibrationBoard> board_;
  Mesh wall_, floor_, table_;
  Texture wall_texture_, floor_texture_, table_texture_;
  double wall_z_m_ = 3.5;
};

}  // namespace ag::sim
