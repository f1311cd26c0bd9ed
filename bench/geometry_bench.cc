// Geometry hot paths: the paper's closed-form IK (eq 3, the baseline) against the numeric IK for
// the general chain, cold (from the eq 3 guess) and warm (from the previous step, as the search
// uses it), plus projection and rotational flow per pixel. Compare the rows of one run:
//   ./build/bench/geometry_bench --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include "core/geometry/camera_model.h"
#include "core/geometry/ego_motion.h"
#include "core/geometry/head_ik.h"

namespace ag {
namespace {

const Eigen::Vector3d kTarget(0.12, -0.05, 1.1);

void BM_ClosedFormIkEq3(benchmark::State& state) {
  Eigen::Vector3d p = kTarget;
  for (auto _ : state) {
    auto j = SymmetricInverseKinematics(p, 0.3);
    benchmark::DoNotOptimize(j);
    p.x() += 1e-9;
  }
}
BENCHMARK(BM_ClosedFormIkEq3);

void BM_NumericIkCold(benchmark::State& state) {
  const HeadKinematics kin;
  Eigen::Vector3d p = kTarget;
  for (auto _ : state) {
    auto r = SolveFixationIk(kin, p);
    benchmark::DoNotOptimize(r);
    p.x() += 1e-9;
  }
}
BENCHMARK(BM_NumericIkCold);

void BM_NumericIkWarm7p5mm(benchmark::State& state) {
  // One search step: the previous solution is 7.5 mm away along the line.
  const HeadKinematics kin;
  const JointState previous = SolveFixationIk(kin, kTarget).joints;
  const Eigen::Vector3d next = kTarget + Eigen::Vector3d(0.0075, 0, 0);
  for (auto _ : state) {
    auto r = SolveFixationIk(kin, next, previous);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_NumericIkWarm7p5mm);

void BM_ProjectDistorted(benchmark::State& state) {
  CameraIntrinsics k;
  k.k1 = -0.1;
  Eigen::Vector3d p(0.1, 0.05, 1.0);
  for (auto _ : state) {
    auto px = k.Project(p);
    benchmark::DoNotOptimize(px);
    p.x() += 1e-12;
  }
}
BENCHMARK(BM_ProjectDistorted);

void BM_RotationalFlow80x60Grid(benchmark::State& state) {
  // The ego-motion field on the paper's 80x60 flow grid for one 320x240 image.
  CameraIntrinsics k;
  k.k1 = -0.1;
  const Eigen::Vector3d w =
      CameraAngularVelocity({0.1, 0.05, -0.1, 0.1}, {0.5, 0.2, 0, 0}, Eye::kLeft);
  for (auto _ : state) {
    double sum = 0;
    for (int y = 0; y < 60; ++y)
      for (int x = 0; x < 80; ++x) sum += RotationalImageFlow(k, {x * 4.0 + 2, y * 4.0 + 2}, w).x();
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_RotationalFlow80x60Grid);

}  // namespace
}  // namespace ag

BENCHMARK_MAIN();
