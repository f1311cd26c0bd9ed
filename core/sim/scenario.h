// Scenario files: what the simulated world holds and does over time (JSON, docs/scenarios.md).
// World frame: x to the robot head's left, y up, z forward from the head (the head base frame's
// axes); the floor is y = 0. Parsing validates every field and throws CheckError with the field's
// path (e.g. "objects[2].size_m") on anything malformed or out of range.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/camera_model.h"
#include "core/geometry/head_kinematics.h"

namespace ag::sim {

// A keyframe of the person's path; positions between keyframes are linear in time.
struct PathPoint {
  double t_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d(0, 0, 1.1);  // point on the floor under the person
  double yaw_deg = 0.0;  // 0 faces the robot head (-z); positive turns toward +x
};

// From t_s on, the person looks at `target` (an object id, "head" for the robot head, or a point).
struct GazeKeyframe {
  double t_s = 0.0;
  std::string target_id;  // empty when target_point_m is set
  std::optional<Eigen::Vector3d> target_point_m;
};

struct Wave {
  std::string hand = "right";  // "left" or "right" (the person's)
  double start_s = 0.0;
  double end_s = 2.0;
  double frequency_hz = 1.5;  // side-to-side cycles per second
};

// The person covers their face with a hand from start_s to end_s (moving it in and out over
// 0.3 s each way): an occlusion for the face tracker.
struct Occlusion {
  std::string hand = "right";  // "left" or "right" (the person's)
  double start_s = 0.0;
  double end_s = 1.0;
};

struct PersonSpec {
  bool present = true;
  double enter_s = 0.0;            // not in the world before this
  double leave_s = 1e9;            // nor after this
  bool seated = true;              // eye height ~1.22 m seated, ~1.62 m standing
  std::vector<PathPoint> path;     // at least one
  std::vector<GazeKeyframe> gaze;  // empty: looks at the robot head
  std::vector<Wave> waves;
  std::vector<Occlusion> occlusions;
  double head_follow = 0.4;          // fraction of a gaze shift made by the head (rest: eyes)
  double fixation_jitter_deg = 0.3;  // eye micro-movements during fixations (std dev)
};

enum class ObjectType { kCup, kBox, kBall, kPoster };

struct ObjectSpec {
  std::string id;
  ObjectType type = ObjectType::kCup;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // bottom centre (poster: centre)
  double yaw_deg = 0.0;
  // cup: radius, height; box: width, height, depth; ball: radius; poster: width, height.
  std::vector<double> size_m;
  std::string texture = "stripes";  // stripes, checker, noise, solid, skin
  Eigen::Vector3d colour_bgr = Eigen::Vector3d(60, 60, 200);
  Eigen::Vector3d colour2_bgr = Eigen::Vector3d(240, 240, 240);
  // Optional oscillating motion: position += amplitude * sin(2 pi t / period).
  Eigen::Vector3d motion_amplitude_m = Eigen::Vector3d::Zero();
  double motion_period_s = 0.0;
};

struct TableSpec {
  bool present = true;
  Eigen::Vector3d position_m = Eigen::Vector3d(0, 0, 0.75);  // centre of the top's footprint, floor
  Eigen::Vector3d size_m = Eigen::Vector3d(1.2, 0.72, 0.6);  // width, height, depth
};

// The back wall 3.5 m ahead: bricks of this colour (BGR) with grey mortar. The default is a
// grey-blue stone; {70, 90, 150} is red brick, whose chroma lies inside the skin chart.
// `texture` "wood" panels it in wood of that colour, "plain" paints it that colour (with a
// faint plaster noise).
struct WallSpec {
  Eigen::Vector3d brick_bgr = Eigen::Vector3d(125, 108, 92);
  std::string texture = "brick";  // brick, wood, plain
};

// The floor: a mottled stone ("noise") or wooden boards ("wood") of this colour.
struct FloorSpec {
  Eigen::Vector3d colour_bgr = Eigen::Vector3d(90, 110, 120);
  std::string texture = "noise";  // noise, wood
};

// The room's lamp: its direction (world, toward the lamp) and a brightness factor on every
// surface (1: the default room; a dim room 0.6, a bright one 1.4).
struct LightingSpec {
  Eigen::Vector3d direction = Eigen::Vector3d(0.3, 0.8, -0.5);
  double intensity = 1.0;
};

struct HeadSpec {
  Eigen::Vector3d position_m = Eigen::Vector3d(0, 1.2, 0);  // head base origin in the world
  std::string initial_fixate;  // "face", an object id, or empty for joints_deg
  Eigen::Vector4d initial_joints_deg = Eigen::Vector4d::Zero();  // pan, tilt, left, right vergence
  double initial_zoom = 1.0;
  // The head's true geometry: the simulator renders with it, and the engine uses it too unless it
  // is given a kinematics file (run --kinematics). Default: HeadGeometry::Default().
  HeadGeometry geometry = HeadGeometry::Default();
};

struct NoiseSpec {
  double image_sigma = 2.0;            // sensor noise, grey levels
  bool motion_blur = false;            // average sub-frame renders over the exposure
  double exposure_s = 0.02;            // exposure time for motion blur
  double gaze_sensor_sigma_deg = 1.0;  // gaze-sensor direction noise
  double gaze_sensor_head_sigma_m = 0.005;
  double gaze_sensor_dropout = 0.02;  // probability a 60 Hz sample is missing
  // The gaze sensor's working range: no samples when the person's head is farther from the robot
  // head than this (commercial trackers such as faceLAB work within about 0.5-1.5 m).
  double gaze_sensor_range_m = 1.6;
};

// A calibration board that an operator holds still at each station in turn (from its t_s until
// the next station's): `board` is a board spec (core/calibration/board.h), position_m the board's
// centre in the world, rotation_deg turns it from facing the head square-on and upright: about its
// own x axis (tilting its top away), then its new y, then its new z (degrees).
struct BoardStation {
  double t_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d(0, 1.2, 0.8);
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();
};
struct CalibrationBoardSpec {
  std::string board;                   // e.g. "charuco:12x9:0.03:0.022:4X4_100"
  std::vector<BoardStation> stations;  // at least one, t_s increasing
  // The stations at which the operator holds the board still while the head moves through the
  // kinematic calibration's joint states (indices into `stations`; empty: none).
  std::vector<int> kinematic_stations;
};

// The simulated head's true camera, when it is not the default one. The engine uses it too (a
// perfectly calibrated head) unless it is given a camera file (run --camera: a calibration's
// result, or the default camera to see what an uncalibrated head does). At the scenario's
// resolution.
struct CameraSpec {
  Eigen::Vector2d zoom_centre_px = Eigen::Vector2d(160, 120);
  Eigen::Vector2d fx_px = Eigen::Vector2d(0, 277.128);  // intercept, slope: fx(z) = a + b z
  Eigen::Vector2d fy_px = Eigen::Vector2d(0, 277.128);
  std::vector<std::pair<double, double>> k1_by_zoom;  // (zoom, k1), zoom increasing
  double zoom_max = 9.5;
};

struct Scenario {
  std::string name;
  std::string description;
  double duration_s = 10.0;
  double frame_rate_hz = 30.0;
  unsigned seed = 1;
  int width = 320, height = 240;
  HeadSpec head;
  PersonSpec person;
  std::vector<ObjectSpec> objects;
  TableSpec table;
  WallSpec wall;
  FloorSpec floor;
  LightingSpec lighting;
  NoiseSpec noise;
  std::optional<CameraSpec> camera;  // absent: the default camera
  // The right camera, when it is not the same as `camera` (the left one's): a real pair's
  // cameras differ by a few pixels of zoom centre and tenths of a percent of focal length.
  std::optional<CameraSpec> right_camera;
  std::optional<CalibrationBoardSpec> calibration_board;

  const ObjectSpec* FindObject(const std::string& id) const;
};

// The camera model a CameraSpec describes, at the given resolution.
ZoomCameraModel CameraModelOf(const CameraSpec& spec, int width, int height);

// Parse and validate; `origin` (the file name) prefixes error messages.
Scenario ParseScenario(const std::string& json_text, const std::string& origin = "<scenario>");
Scenario LoadScenario(const std::string& path);
const char* ObjectTypeName(ObjectType type);

}  // namespace ag::sim
