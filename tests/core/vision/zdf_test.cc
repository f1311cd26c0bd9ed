#include "core/vision/zdf.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/geometry/head_ik.h"
#include "core/geometry/rotation.h"
#include "core/sim/renderer.h"
#include "tests/support/test_util.h"

namespace ag {
namespace {

// A random-dot pair: the right image is the left shifted by `disparity` px.
std::pair<cv::Mat, cv::Mat> RandomDotPair(int disparity, unsigned seed) {
  cv::Mat wide(240, 320 + 40, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(wide, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(wide, wide, cv::Size(3, 3), 0.8);
  cv::Mat left = wide(cv::Rect(20, 0, 320, 240)).clone();
  cv::Mat right = wide(cv::Rect(20 - disparity, 0, 320, 240)).clone();
  return {left, right};
}

TEST(ZdfTest, NccIsOneAtTheTrueDisparityAndLowElsewhere) {
  ZdfOptions o;
  const auto [l8, r8] = RandomDotPair(5, 1);
  const cv::Mat l = PrepareZdfImage(l8, o), r = PrepareZdfImage(r8, o);
  // The point at left (160, 120) is at right (165, 120).
  const auto match = FoveaNcc(l, r, {160, 120}, {165, 120}, 30, o);
  const auto miss = FoveaNcc(l, r, {160, 120}, {160, 120}, 30, o);
  ASSERT_TRUE(match && miss);
  EXPECT_NEAR(*match, 1.0, 1e-9);
  EXPECT_LT(*miss, 0.2);  // blurred random dots decorrelate within ~2 px
  // Eq 7 is invariant to gain and offset.
  cv::Mat brighter;
  r8.convertTo(brighter, CV_8U, 0.5, 60);
  const auto gained = FoveaNcc(l, PrepareZdfImage(brighter, o), {160, 120}, {165, 120}, 30, o);
  EXPECT_GT(*gained, 0.99);  // 8-bit rounding of the scaled image costs a little
}

TEST(ZdfTest, CoverageFlatRegionsAndBadInput) {
  ZdfOptions o;
  const auto [l8, r8] = RandomDotPair(0, 2);
  const cv::Mat l = PrepareZdfImage(l8, o), r = PrepareZdfImage(r8, o);
  EXPECT_TRUE(FoveaNcc(l, r, {5, 120}, {5, 120}, 30, o));       // half outside: still > 25%
  EXPECT_FALSE(FoveaNcc(l, r, {-25, 120}, {-25, 120}, 30, o));  // almost all outside
  const cv::Mat flat = PrepareZdfImage(cv::Mat(240, 320, CV_8UC1, cv::Scalar(90)), o);
  EXPECT_FALSE(FoveaNcc(flat, r, {160, 120}, {160, 120}, 30, o));
  EXPECT_FALSE(FoveaNcc(l, r, {std::nan(""), 120}, {160, 120}, 30, o));
  EXPECT_THROW(FoveaNcc(l8, r8, {160, 120}, {160, 120}, 30, o),
               std::runtime_error);  // not prepared
}

// A frontal wall 1.4 m ahead with smooth random texture (blur sigma 3 px: natural-image-like).
struct TexturedWall {
  sim::Texture texture;
  sim::Mesh mesh = sim::MakeQuad(4.0f, 3.0f, 4.0f * 400, 3.0f * 400);
  sim::Instance instance;
  TexturedWall() {
    cv::Mat noise(512, 512, CV_8UC3);
    cv::randu(noise, 0, 255);
    cv::GaussianBlur(noise, noise, cv::Size(0, 0), 3.0);
    cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
    texture = sim::Texture(noise, cv::Mat(), true);
    instance.mesh = &mesh;
    instance.material.texture = &texture;
    instance.world_from_object.linear() = RotY(kPi).cast<float>();
    instance.world_from_object.translation() = Eigen::Vector3f(0, 0, 1.4f);
  }
  TexturedWall(const TexturedWall&) = delete;
};

TEST(ZdfTest, CentreZdfPeaksWhenTheHeadFixatesATexturedPlane) {
  // A random-textured wall 1.4 m ahead; fixating points at several depths on the head's axis: the
  // paper's 100 px fovea responds most where the fixation lies on the wall.
  const TexturedWall wall;
  const sim::Instance& in = wall.instance;
  const HeadKinematics kin(HeadGeometry::Ideal(0.3));
  const CameraIntrinsics k;
  sim::Renderer renderer;
  // The paper's 100 px fovea reaches 20 deg from the centre, where a frontal plane lies well off
  // the horopter (the disparity there is not zero even when the centre is fixated), so its peak may
  // sit one 5 cm step beyond the plane; a 30 px fovea peaks on the plane.
  for (const auto& [radius, tolerance] : {std::pair<double, double>{100.0, 0.051}, {30.0, 0.026}}) {
    ZdfOptions o;
    o.fovea_radius_px = radius;
    double best = -2, best_z = 0;
    for (double z = 1.0; z <= 1.81; z += 0.05) {
      const IkResult ik = SolveFixationIk(kin, {0, 0, z});
      ASSERT_TRUE(ik.ok());
      sim::RenderOptions ro;
      const cv::Mat l =
          renderer.Render({in}, k, kin.WorldFromCamera(ik.joints, Eye::kLeft), sim::Lighting(), ro)
              .bgr;
      const cv::Mat r =
          renderer.Render({in}, k, kin.WorldFromCamera(ik.joints, Eye::kRight), sim::Lighting(), ro)
              .bgr;
      const auto c = CentreZdf(PrepareZdfImage(l, o), PrepareZdfImage(r, o), o);
      ASSERT_TRUE(c);
      if (*c > best) best = *c, best_z = z;
    }
    EXPECT_NEAR(best_z, 1.4, tolerance) << "radius " << radius;
    EXPECT_GT(best, 0.5) << "radius " << radius << " at z " << best_z;
  }
}

TEST(ZdfTest, CandidateScoresFromOnePairPeakWhereTheLineMeetsThePlane) {
  // The multi-candidate form: the head fixates one point; candidates along a slanted line crossing
  // the textured wall at 1.4 m are scored from that single pair.
  const TexturedWall wall;
  const sim::Instance& in = wall.instance;
  const HeadKinematics kin(HeadGeometry::Default());
  const CameraIntrinsics k;
  const IkResult ik = SolveFixationIk(kin, {0.05, 0.1, 1.2});
  ASSERT_TRUE(ik.ok());
  sim::Renderer renderer;
  sim::RenderOptions ro;
  ZdfOptions o;
  o.fovea_radius_px = 20;
  const cv::Mat l = PrepareZdfImage(
      renderer.Render({in}, k, kin.WorldFromCamera(ik.joints, Eye::kLeft), sim::Lighting(), ro).bgr,
      o);
  const cv::Mat r = PrepareZdfImage(
      renderer.Render({in}, k, kin.WorldFromCamera(ik.joints, Eye::kRight), sim::Lighting(), ro)
          .bgr,
      o);
  // The line from (0.2, 0.3, 1.0) toward the wall, crossing z = 1.4 at d = 0.5.
  const Eigen::Vector3d origin(0.2, 0.3, 1.0), dir = Eigen::Vector3d(-0.3, -0.0, 0.4).normalized();
  const GazeLine line{origin, dir};
  std::vector<double> ds;
  for (double d = 0.2; d <= 0.8; d += 0.0075) ds.push_back(d);
  const auto scores = ScoreGazeLine(l, r, kin, ik.joints, k, k, line, ds, o);
  double best = -2, best_d = 0;
  for (const auto& c : scores)
    if (c.ncc && *c.ncc > best) best = *c.ncc, best_d = c.d_m;
  EXPECT_NEAR(best_d, 0.5, 0.0075 + 1e-9) << "best " << best;  // within one candidate step
  EXPECT_GT(best, 0.8);
}

}  // namespace
}  // namespace ag
