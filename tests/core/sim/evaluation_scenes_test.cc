#include "core/sim/evaluation_scenes.h"

#include <array>
#include <cmath>
#include <map>
#include <set>

#include <opencv2/core.hpp>

#include <gtest/gtest.h>

#include "core/geometry/head_ik.h"
#include "core/sim/stereo_rig.h"
#include "core/sim/world.h"
#include "core/util/check.h"

namespace ag::sim {
namespace {

const std::string kFace = std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png";

double Luma(const Eigen::Vector3d& bgr) {
  return 0.114 * bgr.x() + 0.587 * bgr.y() + 0.299 * bgr.z();
}

TEST(EvaluationScenesTest, SetsAreDisjointAndScenesDeterministic) {
  EXPECT_EQ(EvaluationFirstSeed(EvaluationSet::kTuning), 1u);
  EXPECT_EQ(EvaluationFirstSeed(EvaluationSet::kTest), 100001u);
  EXPECT_EQ(ParseEvaluationSet("test"), EvaluationSet::kTest);
  EXPECT_THROW(ParseEvaluationSet("train"), CheckError);
  EXPECT_EQ(EvaluationSceneJson(7), EvaluationSceneJson(7));
  EXPECT_NE(EvaluationSceneJson(7), EvaluationSceneJson(8));
  EXPECT_EQ(EvaluationScene(100001).name, "eval_100001");
}

// Every scene of both sets' first 150 keeps the ranges; over them, every kind of object,
// texture, wall and floor appears.
TEST(EvaluationScenesTest, ScenesKeepTheirRangesAndCoverEveryKind) {
  std::set<std::string> types, target_textures, distractor_textures, walls, floors;
  int skin_walls = 0, scenes = 0;
  double smallest = 1, largest = 0;
  for (EvaluationSet set : {EvaluationSet::kTuning, EvaluationSet::kTest}) {
    for (unsigned i = 0; i < 150; ++i) {
      const unsigned seed = EvaluationFirstSeed(set) + i;
      SCOPED_TRACE(seed);
      const Scenario s = EvaluationScene(seed);
      ++scenes;
      ASSERT_EQ(s.person.path.size(), 1u);
      const Eigen::Vector3d person = s.person.path[0].position_m;
      EXPECT_TRUE(s.person.seated);
      EXPECT_GE(person.z(), 1.0);
      EXPECT_LE(person.z(), 1.35);
      EXPECT_LE(std::abs(person.x()), 0.25);
      EXPECT_GE(s.person.head_follow, 0.2);
      EXPECT_LE(s.person.head_follow, 0.7);
      EXPECT_GE(s.noise.gaze_sensor_sigma_deg, 0.5);
      EXPECT_LE(s.noise.gaze_sensor_sigma_deg, 2.0);
      EXPECT_GE(s.noise.image_sigma, 1.0);
      EXPECT_LE(s.noise.image_sigma, 3.0);
      EXPECT_EQ(s.head.initial_fixate, "face");
      ASSERT_GE(s.objects.size(), 2u);
      ASSERT_LE(s.objects.size(), 4u);
      // The looks: the head first, then 2-3 different objects.
      ASSERT_GE(s.person.gaze.size(), 3u);
      ASSERT_LE(s.person.gaze.size(), 4u);
      EXPECT_EQ(s.person.gaze[0].target_id, "head");
      std::set<std::string> looked;
      for (std::size_t k = 1; k < s.person.gaze.size(); ++k)
        looked.insert(s.person.gaze[k].target_id);
      EXPECT_EQ(looked.size(), s.person.gaze.size() - 1);
      const double half_w = s.table.size_m.x() / 2, half_d = s.table.size_m.z() / 2;
      for (std::size_t a = 0; a < s.objects.size(); ++a) {
        const ObjectSpec& o = s.objects[a];
        // On the table top, inside its edges.
        EXPECT_NEAR(o.position_m.y(), s.table.size_m.y(), 1e-9);
        EXPECT_LE(std::abs(o.position_m.x() - s.table.position_m.x()), half_w);
        EXPECT_LE(std::abs(o.position_m.z() - s.table.position_m.z()), half_d);
        EXPECT_LE(std::abs(o.position_m.x() - person.x()), 0.45 + 1e-9);  // within reach
        const double size = o.type == ObjectType::kBall  ? 2 * o.size_m[0]
                            : o.type == ObjectType::kCup ? o.size_m[1]
                                                         : o.size_m[0];
        EXPECT_GE(size, 0.03 - 1e-3);
        EXPECT_LE(size, 0.18 + 1e-3);
        smallest = std::min(smallest, size);
        largest = std::max(largest, size);
        types.insert(ObjectTypeName(o.type));
        if (looked.count(o.id)) {
          EXPECT_NE(o.texture, "solid");
          target_textures.insert(o.texture);
        } else {
          distractor_textures.insert(o.texture);
        }
        if (o.texture == "stripes" || o.texture == "checker")
          EXPECT_GE(std::abs(Luma(o.colour_bgr) - Luma(o.colour2_bgr)), 59.0);
        for (std::size_t b = a + 1; b < s.objects.size(); ++b) {
          const Eigen::Vector3d d = o.position_m - s.objects[b].position_m;
          EXPECT_GE(std::hypot(d.x(), d.z()), 0.15 - 1e-9);
        }
      }
      walls.insert(s.wall.texture);
      floors.insert(s.floor.texture);
      const Eigen::Vector3d w = s.wall.brick_bgr;
      skin_walls += w.z() > w.y() && w.y() > w.x() && w.z() - w.x() > 50;  // red > green > blue
    }
  }
  EXPECT_EQ(types, (std::set<std::string>{"cup", "box", "ball"}));
  EXPECT_EQ(target_textures, (std::set<std::string>{"stripes", "checker", "noise"}));
  EXPECT_TRUE(distractor_textures.count("solid"));
  EXPECT_EQ(walls, (std::set<std::string>{"brick", "plain", "wood"}));
  EXPECT_EQ(floors, (std::set<std::string>{"noise", "wood"}));
  EXPECT_LT(smallest, 0.04);
  EXPECT_GT(largest, 0.17);
  EXPECT_GT(skin_walls, scenes / 5);  // a third are drawn from skin tones
}

// Nothing stands between the person's eyes or the head's cameras (fixating it) and a looked-at
// object: the world's own ray caster, not the generator's bounding cylinders, decides, on every
// scene of both sets' first 150. And the person's gaze lands on it: with a low head_follow the eyes
// alone would not reach an object low on the table (tuning scenes 16, 18, 20 and 23 before the
// head made up what the eyes cannot turn).
TEST(EvaluationScenesTest, LookedAtObjectsAreInSightOfThePersonAndTheHead) {
  int looks = 0;
  for (EvaluationSet set : {EvaluationSet::kTuning, EvaluationSet::kTest}) {
    for (unsigned i = 0; i < 150; ++i) {
      const unsigned seed = EvaluationFirstSeed(set) + i;
      SCOPED_TRACE(seed);
      const World world(EvaluationScene(seed), kFace);
      const Scenario& s = world.GetScenario();
      const HeadKinematics kin = ScenarioKinematics(s);
      for (std::size_t k = 1; k < s.person.gaze.size(); ++k) {
        const WorldState st = world.StateAt(s.person.gaze[k].t_s + 1.5);
        ASSERT_EQ(st.person.gaze_target_id, s.person.gaze[k].target_id);
        const Eigen::Vector3d target = st.person.gaze_target_m;
        const JointState q = SolveFixationIk(kin, target).joints;
        const std::array<Eigen::Vector3d, 3> viewpoints = {
            st.person.HeadOrigin(), kin.WorldFromCamera(q, Eye::kLeft).translation(),
            kin.WorldFromCamera(q, Eye::kRight).translation()};
        for (const Eigen::Vector3d& from : viewpoints) {
          const auto hit = world.CastRay(st, from, (target - from).normalized());
          ASSERT_TRUE(hit);
          EXPECT_EQ(hit->id, st.person.gaze_target_id);
        }
        const auto gaze_hit = world.CastRay(st, st.person.HeadOrigin(), st.person.GazeDirection());
        ASSERT_TRUE(gaze_hit);
        EXPECT_EQ(gaze_hit->id, st.person.gaze_target_id);
        ++looks;
      }
    }
  }
  EXPECT_GT(looks, 600);
}

// The room varies: a dim lamp darkens the image, a wooden wall is not the brick one.
TEST(EvaluationScenesTest, LightingAndWallChangeTheImage) {
  Scenario s = EvaluationScene(3);
  s.noise.image_sigma = 0;
  auto mean_left = [&](const Scenario& sc) {
    const World world(sc, kFace);
    const HeadKinematics kin = ScenarioKinematics(sc);
    StereoRig rig(world, kin, ScenarioCamera(sc));
    return cv::mean(rig.Render(0.0, InitialJoints(world, kin), 1.0, 0).left);
  };
  s.lighting.intensity = 1.0;
  const cv::Scalar bright = mean_left(s);
  s.lighting.intensity = 0.6;
  const cv::Scalar dim = mean_left(s);
  for (int c = 0; c < 3; ++c) {
    EXPECT_LT(dim[c], 0.7 * bright[c]);  // every surface lit 0.6 as much (saturation aside)
    EXPECT_GT(dim[c], 0.5 * bright[c]);
  }
  s.lighting.intensity = 1.0;
  s.wall.texture = "brick";
  const cv::Scalar brick = mean_left(s);
  s.wall.texture = "wood";
  const cv::Scalar wood = mean_left(s);
  EXPECT_GT(cv::norm(brick - wood), 3.0);
}

}  // namespace
}  // namespace ag::sim
