// The weighted rigid fit recovers known poses exactly, follows the weights, matches an iterative
// spring relaxation (the paper's method) on noisy data, rejects degenerate input, and drops a
// mismatched feature.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/estimation/pose_fit.h"

namespace ag {
namespace {

// A face-like configuration (m, head frame): four eye corners and two mouth corners.
std::vector<Eigen::Vector3d> FacePoints() {
  return {{-0.045, 0.0, -0.008}, {-0.015, 0.0, -0.003}, {0.015, 0.0, -0.003},
          {0.045, 0.0, -0.008},  {-0.025, -0.07, 0.0},  {0.025, -0.07, 0.0}};
}

Eigen::Isometry3d RandomPose(std::mt19937* rng) {
  std::uniform_real_distribution<double> a(-0.8, 0.8), t(-0.5, 0.5);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(a(*rng), Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(a(*rng), Eigen::Vector3d::UnitX()) *
                   Eigen::AngleAxisd(a(*rng), Eigen::Vector3d::UnitZ()))
                      .toRotationMatrix();
  pose.translation() = Eigen::Vector3d(t(*rng), t(*rng), 1.0 + t(*rng));
  return pose;
}

double RotationErrorRad(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(PoseFitTest, RecoversExactPoses) {
  std::mt19937 rng(7);
  const auto model = FacePoints();
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Isometry3d truth = RandomPose(&rng);
    std::vector<Eigen::Vector3d> measured;
    for (const auto& m : model) measured.push_back(truth * m);
    std::uniform_real_distribution<double> w(0.1, 1.0);
    std::vector<double> weights;
    for (std::size_t i = 0; i < model.size(); ++i) weights.push_back(w(rng));
    const auto fit = FitRigidPose(model, measured, weights);
    ASSERT_TRUE(fit.has_value());
    // Exact data: only rounding error remains.
    EXPECT_LT(RotationErrorRad(fit->target_from_model.linear(), truth.linear()), 1e-9);
    EXPECT_LT((fit->target_from_model.translation() - truth.translation()).norm(), 1e-9);
    EXPECT_LT(fit->weighted_rms_m, 1e-9);
    EXPECT_NEAR(fit->target_from_model.linear().determinant(), 1.0, 1e-12);
  }
}

TEST(PoseFitTest, ZeroWeightIgnoresAPoint) {
  const auto model = FacePoints();
  std::vector<Eigen::Vector3d> measured = model;
  measured[2] += Eigen::Vector3d(0.5, -0.3, 0.2);  // wildly wrong, but weightless
  std::vector<double> weights(6, 1.0);
  weights[2] = 0.0;
  const auto fit = FitRigidPose(model, measured, weights);
  ASSERT_TRUE(fit.has_value());
  EXPECT_LT((fit->target_from_model.translation()).norm(), 1e-12);
  EXPECT_LT(RotationErrorRad(fit->target_from_model.linear(), Eigen::Matrix3d::Identity()), 1e-12);
}

// The paper's virtual springs: relax the pose by small steps under the spring forces and torques
// until it stops; the closed form must land on the same minimum.
Eigen::Isometry3d RelaxSprings(const std::vector<Eigen::Vector3d>& model,
                               const std::vector<Eigen::Vector3d>& measured,
                               const std::vector<double>& weights) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int it = 0; it < 20000; ++it) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double wsum = 0;
    for (std::size_t i = 0; i < model.size(); ++i) {
      centre += weights[i] * (pose * model[i]);
      wsum += weights[i];
    }
    centre /= wsum;
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
    double inertia = 0;
    for (std::size_t i = 0; i < model.size(); ++i) {
      const Eigen::Vector3d x = pose * model[i];
      const Eigen::Vector3d f = weights[i] * (measured[i] - x);
      force += f;
      torque += (x - centre).cross(f);
      inertia += weights[i] * (x - centre).squaredNorm();
    }
    const Eigen::Vector3d dtheta = 0.5 * torque / inertia;
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    if (dtheta.norm() > 0)
      step.linear() = Eigen::AngleAxisd(dtheta.norm(), dtheta.normalized()).toRotationMatrix();
    step.translation() = centre - step.linear() * centre + 0.5 * force / wsum;
    pose = step * pose;
  }
  return pose;
}

TEST(PoseFitTest, MatchesSpringRelaxationOnNoisyData) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.002);
  const auto model = FacePoints();
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.linear() =
      Eigen::AngleAxisd(0.2, Eigen::Vector3d(0.3, 1, 0.1).normalized()).toRotationMatrix();
  truth.translation() = Eigen::Vector3d(0.01, -0.02, 0.015);
  std::vector<Eigen::Vector3d> measured;
  for (const auto& m : model)
    measured.push_back(truth * m + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  const std::vector<double> weights = {0.9, 0.5, 0.8, 0.3, 1.0, 0.6};
  const auto fit = FitRigidPose(model, measured, weights);
  ASSERT_TRUE(fit.has_value());
  const Eigen::Isometry3d relaxed = RelaxSprings(model, measured, weights);
  // Both minimise the same energy; the relaxation converges to ~1e-9 of its minimum.
  EXPECT_LT(RotationErrorRad(fit->target_from_model.linear(), relaxed.linear()), 1e-6);
  EXPECT_LT((fit->target_from_model.translation() - relaxed.translation()).norm(), 1e-7);
  // And the closed form's energy is not beaten by nudging it.
  auto energy = [&](const Eigen::Isometry3d& p) {
    double e = 0;
    for (std::size_t i = 0; i < model.size(); ++i)
      e += weights[i] * (p * model[i] - measured[i]).squaredNorm();
    return e;
  };
  const double e0 = energy(fit->target_from_model);
  for (int axis = 0; axis < 3; ++axis) {
    for (double s : {-1e-4, 1e-4}) {
      Eigen::Isometry3d p = fit->target_from_model;
      p.linear() =
          Eigen::AngleAxisd(s, Eigen::Vector3d::Unit(axis)).toRotationMatrix() * p.linear();
      EXPECT_GE(energy(p), e0);
      p = fit->target_from_model;
      p.translation() += s * Eigen::Vector3d::Unit(axis);
      EXPECT_GE(energy(p), e0);
    }
  }
}

TEST(PoseFitTest, NoReflectionForMirroredData) {
  // Measurements mirrored through a plane are best matched by a reflection, which is not a pose:
  // the fit must stay a proper rotation.
  const auto model = FacePoints();
  std::vector<Eigen::Vector3d> measured;
  for (const auto& m : model) measured.push_back(Eigen::Vector3d(-m.x(), m.y(), m.z()));
  const auto fit = FitRigidPose(model, measured, std::vector<double>(6, 1.0));
  ASSERT_TRUE(fit.has_value());
  EXPECT_NEAR(fit->target_from_model.linear().determinant(), 1.0, 1e-12);
}

TEST(PoseFitTest, RejectsDegenerateInput) {
  const auto model = FacePoints();
  const std::vector<double> ones(6, 1.0);
  EXPECT_FALSE(FitRigidPose(model, model, std::vector<double>(5, 1.0)).has_value());
  EXPECT_FALSE(FitRigidPose(model, model, {1, 1, 0, 0, 0, 0}).has_value());  // two points
  EXPECT_FALSE(FitRigidPose(model, model, {1, 1, 1, 1, -1, 1}).has_value());
  auto nan = model;
  nan[3].x() = std::nan("");
  EXPECT_FALSE(FitRigidPose(model, nan, ones).has_value());
  // Collinear: the eye corners alone lie (almost) on one line in this model... make it exact.
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 6; ++i) line.push_back(Eigen::Vector3d(0.01 * i, 0, 0));
  EXPECT_FALSE(FitRigidPose(line, line, ones).has_value());
}

TEST(PoseFitTest, RobustFitDropsAMismatchedFeature) {
  const auto model = FacePoints();
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.translation() = Eigen::Vector3d(0.05, 0.0, 1.2);
  std::vector<Eigen::Vector3d> measured;
  for (const auto& m : model) measured.push_back(truth * m);
  measured[4] += Eigen::Vector3d(0.0, 0.04, 0.0);  // mouth corner matched on the nose: 4 cm off
  const std::vector<double> weights(6, 0.9);
  const auto plain = FitRigidPose(model, measured, weights);
  ASSERT_TRUE(plain.has_value());
  EXPECT_GT((plain->target_from_model.translation() - truth.translation()).norm(), 0.003);
  const auto robust = FitRigidPoseRobust(model, measured, weights);
  ASSERT_TRUE(robust.has_value());
  EXPECT_FALSE(robust->inlier[4]);
  for (int i : {0, 1, 2, 3, 5}) EXPECT_TRUE(robust->inlier[i]);
  EXPECT_LT((robust->fit.target_from_model.translation() - truth.translation()).norm(), 1e-9);
}

}  // namespace
}  // namespace ag
