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

TEST(ZdfTest, DisparityPeakFindsTheSurfacesShiftAndRejectsAmbiguity) {
  ZdfOptions o;
  o.fovea_radius_px = 30.0;
  const auto [l8, r8] = RandomDotPair(5, 3);
  const cv::Mat l = PrepareZdfImage(l8, o), r = PrepareZdfImage(r8, o);
  // A candidate whose own correspondence is 5 px off sees the surface at +5 px.
  const auto off = FoveaDisparityPeak(l, r, {160, 120}, {160, 120}, o, 12);
  ASSERT_TRUE(off);
  EXPECT_NEAR(off->shift_px, 5.0, 0.05);  // an exact whole-pixel shift
  EXPECT_NEAR(off->ncc, 1.0, 1e-9);
  EXPECT_TRUE(off->interior);
  EXPECT_LT(off->second_ncc, 0.3);  // random dots: no second match
  // On the surface: the peak at 0.
  const auto on = FoveaDisparityPeak(l, r, {160, 120}, {165, 120}, o, 12);
  ASSERT_TRUE(on);
  EXPECT_NEAR(on->shift_px, 0.0, 0.05);
  // Beyond the range: random dots decorrelate (no match), a coarse texture rises to the end of
  // the range (not interior).
  const auto far = FoveaDisparityPeak(l, r, {160, 120}, {150, 120}, o, 12);
  ASSERT_TRUE(far);
  EXPECT_LT(far->ncc, 0.3);
  cv::Mat coarse_l, coarse_r;
  cv::GaussianBlur(l8, coarse_l, cv::Size(0, 0), 8.0);
  cv::GaussianBlur(r8, coarse_r, cv::Size(0, 0), 8.0);
  const auto rising = FoveaDisparityPeak(PrepareZdfImage(coarse_l, o), PrepareZdfImage(coarse_r, o),
                                         {160, 120}, {150, 120}, o, 12);
  ASSERT_TRUE(rising);
  EXPECT_FALSE(rising->interior);
  EXPECT_EQ(rising->shift_px, 12.0);
  // A half-pixel shift comes out within 0.25 px (the parabola's bias on blurred dots).
  cv::Mat half;
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 2.5, 0, 1, 0);
  cv::warpAffine(l8, half, shift, l8.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  const auto sub = FoveaDisparityPeak(l, PrepareZdfImage(half, o), {160, 120}, {160, 120}, o, 12);
  ASSERT_TRUE(sub);
  EXPECT_NEAR(sub->shift_px, 2.5, 0.25);
  // Vertical stripes 8 px apart match every 8 px: a second peak as good as the first.
  cv::Mat stripes(240, 320, CV_8UC1);
  for (int x = 0; x < 320; ++x) stripes.col(x).setTo((x / 4) % 2 ? 200 : 50);
  cv::GaussianBlur(stripes, stripes, cv::Size(5, 5), 1.0);
  const cv::Mat s = PrepareZdfImage(stripes, o);
  const auto repeat = FoveaDisparityPeak(s, s, {160, 120}, {160, 120}, o, 12);
  ASSERT_TRUE(repeat);
  EXPECT_GT(repeat->second_ncc, repeat->ncc - 0.05);
  // A smooth ramp correlates at every shift: the second as good as the best.
  cv::Mat ramp(240, 320, CV_8UC1);
  for (int x = 0; x < 320; ++x) ramp.col(x).setTo(x * 200 / 320 + 20);
  const cv::Mat rr = PrepareZdfImage(ramp, o);
  const auto flat = FoveaDisparityPeak(rr, rr, {160, 120}, {160, 120}, o, 12);
  ASSERT_TRUE(flat);
  EXPECT_GT(flat->second_ncc, flat->ncc - 0.05);
  // Not measurable, or no range: nullopt.
  EXPECT_FALSE(FoveaDisparityPeak(l, r, {-500, 120}, {-500, 120}, o, 12));
  EXPECT_FALSE(FoveaDisparityPeak(l, r, {160, 120}, {160, 120}, o, 1));
}

}  // namespace
}  // namespace ag
