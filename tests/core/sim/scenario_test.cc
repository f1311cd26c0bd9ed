#include "core/sim/scenario.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/util/check.h"

namespace ag::sim {
namespace {

const std::string kScenarioDir = std::string(AG_RESOURCE_DIR) + "/scenarios";

void ExpectRejected(const std::string& json, const std::string& needle) {
  try {
    ParseScenario(json, "test.json");
    ADD_FAILURE() << "accepted: " << json;
  } catch (const CheckError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.json"), std::string::npos) << e.what();
  }
}

TEST(ScenarioTest, EveryShippedScenarioLoads) {
  const char* names[] = {"look_at_cup", "three_objects",    "cluttered_table", "wave_and_walk",
                         "walk_3kmh",   "distractors_only", "walk_brick_wall", "calibration"};
  for (const char* name : names) {
    const std::string path = kScenarioDir + "/" + name + ".json";
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    const Scenario s = LoadScenario(path);
    EXPECT_EQ(s.name, name);
    EXPECT_GT(s.duration_s, 1.0);
  }
}

TEST(ScenarioTest, LookAtCupHasTheCupAndTheGaze) {
  const Scenario s = LoadScenario(kScenarioDir + "/look_at_cup.json");
  ASSERT_NE(s.FindObject("cup"), nullptr);
  EXPECT_EQ(s.FindObject("cup")->type, ObjectType::kCup);
  EXPECT_EQ(s.head.initial_fixate, "face");
  ASSERT_FALSE(s.person.gaze.empty());
  EXPECT_EQ(s.person.gaze.back().target_id, "cup");
  // The person is about 1 m from the head.
  EXPECT_NEAR((s.person.path[0].position_m - Eigen::Vector3d(0, 0, 0)).z(), 1.1, 0.2);
}

// The wall's colour is a scenario field: grey-blue stone by default, red brick on request.
TEST(ScenarioTest, TheWallColourIsAField) {
  EXPECT_EQ(LoadScenario(kScenarioDir + "/walk_3kmh.json").wall.brick_bgr,
            Eigen::Vector3d(125, 108, 92));
  EXPECT_EQ(LoadScenario(kScenarioDir + "/walk_brick_wall.json").wall.brick_bgr,
            Eigen::Vector3d(70, 90, 150));
}

// The calibration scenario's sections: a true camera unlike the default, and a board's stations.
TEST(ScenarioTest, TheCalibrationScenarioHasItsCameraAndBoard) {
  const Scenario s = LoadScenario(kScenarioDir + "/calibration.json");
  ASSERT_TRUE(s.camera.has_value());
  ASSERT_TRUE(s.calibration_board.has_value());
  EXPECT_EQ(s.calibration_board->stations.size(), 38u);
  const ZoomCameraModel m = CameraModelOf(*s.camera, s.width, s.height);
  EXPECT_TRUE(m.Check());
  EXPECT_NE(m.zoom_centre_x, 160.0);
  EXPECT_NE(m.K1AtZoom(1.0), m.K1AtZoom(9.5));
}

TEST(ScenarioTest, MalformedCameraAndBoardSectionsAreRejectedNamingTheField) {
  const std::string head = "{\"name\": \"x\", ";
  ExpectRejected(head + "\"camera\": {\"zoom_centre_px\": [400, 100]}}",
                 "camera.zoom_centre_px: must lie in the image");
  ExpectRejected(head + "\"camera\": {\"fx_px\": [0, -5]}}", "camera: is not a physical camera");
  ExpectRejected(head + "\"camera\": {\"k1_by_zoom\": [[2, 0.1], [1, 0.1]]}}",
                 "camera.k1_by_zoom: zooms must be 1-100 and increase");
  ExpectRejected(head + "\"camera\": {\"k1_by_zoom\": [[1, 5]]}}", "k1 must be within");
  ExpectRejected(head + "\"camera\": {\"k1_by_zoom\": [1, 2]}}", "[zoom, k1] pairs");
  ExpectRejected(head + "\"calibration_board\": {\"stations\": []}}",
                 "calibration_board.board: is required");
  ExpectRejected(head +
                     "\"calibration_board\": {\"board\": \"chessboard:2x2:0.1\", "
                     "\"stations\": [{\"t_s\": 0, \"position_m\": [0, 1, 1]}]}}",
                 "calibration_board.board: --board chessboard:2x2:0.1: at least 3x3");
  ExpectRejected(head + "\"calibration_board\": {\"board\": \"chessboard:9x6:0.025\"}}",
                 "calibration_board.stations: must hold at least one station");
  ExpectRejected(head +
                     "\"calibration_board\": {\"board\": \"chessboard:9x6:0.025\", "
                     "\"stations\": [{\"t_s\": 1, \"position_m\": [0, 1, 1]}, "
                     "{\"t_s\": 1, \"position_m\": [0, 1, 1]}]}}",
                 "calibration_board.stations[1].t_s: must increase");
  ExpectRejected(head +
                     "\"calibration_board\": {\"board\": \"chessboard:9x6:0.025\", "
                     "\"stations\": [{\"t_s\": 0, \"position_m\": [0, 1, 1], "
                     "\"rotation_deg\": [0, 200, 0]}]}}",
                 "rotation_deg: must be in");
}

TEST(ScenarioTest, MalformedFilesAreRejectedNamingTheField) {
  ExpectRejected("{\"name\": \"x\", ", "not valid JSON");
  ExpectRejected("[1, 2]", "must be an object");
  ExpectRejected("{\"description\": \"no name\"}", "name: is required");
  ExpectRejected("{\"name\": \"x\", \"durration_s\": 3}", "durration_s: unknown field");
  ExpectRejected("{\"name\": \"x\", \"duration_s\": -3}", "duration_s: must be in");
  ExpectRejected("{\"name\": \"x\", \"duration_s\": \"long\"}", "duration_s: must be a number");
  ExpectRejected("{\"name\": \"x\", \"resolution\": \"1920x1080\"}", "resolution: must be one of");
  ExpectRejected("{\"name\": \"x\", \"wall\": {\"brick_bgr\": [0, 0, 300]}}",
                 "brick_bgr: must be in");
  ExpectRejected("{\"name\": \"x\", \"wall\": {\"texture\": \"marble\"}}",
                 "wall.texture: must be one of");
  ExpectRejected("{\"name\": \"x\", \"floor\": {\"texture\": \"carpet\"}}",
                 "floor.texture: must be one of");
  ExpectRejected("{\"name\": \"x\", \"floor\": {\"colour_bgr\": [0, -1, 0]}}",
                 "floor.colour_bgr: must be in");
  ExpectRejected("{\"name\": \"x\", \"lighting\": {\"direction\": [0, 0, 0]}}",
                 "lighting.direction: must not be");
  ExpectRejected("{\"name\": \"x\", \"lighting\": {\"intensity\": 5}}",
                 "lighting.intensity: must be in");
  ExpectRejected(
      "{\"name\": \"x\", \"objects\": [{\"id\": \"a\", \"type\": \"cup\", \"position_m\": [0, 0, "
      "1]}]}",
      "objects[0].size_m: is required");
  ExpectRejected(
      "{\"name\": \"x\", \"objects\": [{\"id\": \"a\", \"type\": \"box\", \"position_m\": [0, 0, "
      "1], "
      "\"size_m\": [0.1, 0.1]}]}",
      "objects[0].size_m: must be a list of 3 numbers");
  ExpectRejected(
      "{\"name\": \"x\", \"objects\": [{\"id\": \"a\", \"type\": \"ball\", \"position_m\": [0, 0, "
      "1e9], "
      "\"size_m\": [0.1]}]}",
      "objects[0].position_m: must be in");
  ExpectRejected(
      "{\"name\": \"x\", \"objects\": [{\"id\": \"a\", \"type\": \"ball\", \"position_m\": [0, 0, "
      "1], "
      "\"size_m\": [0.1]}, {\"id\": \"a\", \"type\": \"ball\", \"position_m\": [0, 0, 1], "
      "\"size_m\": [0.1]}]}",
      "objects[1].id: duplicates");
  ExpectRejected(
      "{\"name\": \"x\", \"person\": {\"gaze\": [{\"t_s\": 1, \"target\": \"teapot\"}]}}",
      "person.gaze[0].target: 'teapot'");
  ExpectRejected("{\"name\": \"x\", \"person\": {\"path\": [{\"t_s\": 2}, {\"t_s\": 1}]}}",
                 "person.path[1].t_s: must increase");
  ExpectRejected(
      "{\"name\": \"x\", \"person\": {\"waves\": [{\"hand\": \"third\", \"start_s\": 0, \"end_s\": "
      "1}]}}",
      "person.waves[0].hand: must be one of");
  ExpectRejected("{\"name\": \"x\", \"head\": {\"initial_fixate\": \"moon\"}}",
                 "head.initial_fixate");
  ExpectRejected("{\"name\": \"x\", \"noise\": {\"image_sigma\": 1e400}}", "not valid JSON");
}

TEST(ScenarioTest, MissingFileIsAClearError) {
  EXPECT_THROW(LoadScenario("/nonexistent/scenario.json"), CheckError);
}

}  // namespace
}  // namespace ag::sim
