// The simulator's calibration board is where the scenario puts it: the corners the detector finds
// in rendered views lie where the true camera projects the board's true corners, without bias, at
// wide and narrow zooms (this pins the texture's half-pixel convention and the board's pose).
#include "core/sim/calibration_board.h"

#include <gtest/gtest.h>

#include "core/sim/sim_calibration_capture.h"

namespace ag::sim {
namespace {

struct Errors {
  double rms = 0, worst = 0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  int points = 0;
};

Errors Measure(double zoom, Eye eye) {
  const Scenario s = LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/calibration.json");
  const World world(s, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
  const HeadKinematics kin = ScenarioKinematics(s);
  const JointState q = InitialJoints(world, kin);
  SimCalibrationCapture capture(world, q);
  const calib::BoardSpec& spec = world.Board()->Board();
  const auto corners = spec.CornerPoints();
  const CameraIntrinsics k = capture.TrueCamera().AtZoom(zoom);
  const Eigen::Isometry3d camera_from_world = kin.WorldFromCamera(q, eye).inverse();
  Errors e;
  double sum = 0;
  for (int station = 0; station < capture.StationCount(); station += 3) {
    capture.GoToStation(station);
    capture.SetZoom(zoom);
    const auto frames = capture.Grab();
    const calib::BoardDetection d = calib::DetectBoard(frames[eye == Eye::kLeft ? 0 : 1], spec);
    if (!d.Found()) continue;
    const Eigen::Isometry3d world_from_board =
        world.Board()->WorldFromBoard(s.calibration_board->stations[station].t_s);
    for (std::size_t i = 0; i < d.ids.size(); ++i) {
      const cv::Point3f& c = corners[d.ids[i]];
      const auto px =
          k.Project(camera_from_world * world_from_board * Eigen::Vector3d(c.x, c.y, c.z));
      if (!px) continue;
      const Eigen::Vector2d err(d.image_points[i].x - px->x(), d.image_points[i].y - px->y());
      sum += err.squaredNorm();
      e.mean += err;
      e.worst = std::max(e.worst, err.norm());
      ++e.points;
    }
  }
  if (e.points > 0) {
    e.rms = std::sqrt(sum / e.points);
    e.mean /= e.points;
  }
  return e;
}

// Measured: RMS 0.45-0.50 px at 1x and 0.28-0.30 px at 4x, means within 0.04 px, worst corner
// 2.6 px at 1x, 0.7 px at 4x (the texture's aliasing and 2 grey levels of sensor noise on 320x240;
// at 1x most corners come from one marker each, whose 10 px markers are barely decodable). The bounds: RMS 0.6 px,
// a mean of 0.1 px (a half-pixel convention slip would show as 0.5), no corner beyond 3 px.
TEST(CalibrationBoardTest, DetectedCornersAreWhereTheTrueCameraSeesThem) {
  for (double zoom : {1.0, 3.98}) {
    for (Eye eye : {Eye::kLeft, Eye::kRight}) {
      const Errors e = Measure(zoom, eye);
      ASSERT_GT(e.points, 100) << "zoom " << zoom;
      EXPECT_LT(e.rms, 0.6) << "zoom " << zoom;
      EXPECT_LT(e.mean.norm(), 0.1) << "zoom " << zoom;
      EXPECT_LT(e.worst, 3.0) << "zoom " << zoom;
    }
  }
}

TEST(CalibrationBoardTest, TheBoardStaysAtItsStationUntilTheNext) {
  const Scenario s = LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/calibration.json");
  const World world(s, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
  const CalibrationBoard& b = *world.Board();
  const double t1 = s.calibration_board->stations[1].t_s;
  EXPECT_EQ(b.StationAt(t1 - 0.01), 0u);
  EXPECT_EQ(b.StationAt(t1), 1u);
  EXPECT_TRUE(b.WorldFromBoard(t1).isApprox(b.WorldFromBoard(t1 + 1.0)));
  EXPECT_FALSE(b.WorldFromBoard(t1).isApprox(b.WorldFromBoard(t1 - 0.01)));
  // The station's position is the board's centre.
  const auto outline = b.Board().OutlinePoints();
  const Eigen::Vector3d centre(outline[2].x / 2.0, outline[2].y / 2.0, 0);
  EXPECT_LT((b.WorldFromBoard(t1) * centre - s.calibration_board->stations[1].position_m).norm(),
            1e-9);
  EXPECT_EQ(world.StateAt(t1).board_station, 1u);
}

}  // namespace
}  // namespace ag::sim
