// Simulator throughput: stereo pairs rendered per second (one core) for look_at_cup at 320x240 and
// 640x480, with the scenario's sensor noise; the noise-free rasterisation alone as the baseline
// row.
//   ./build/bench/render_bench --benchmark_min_time=1
// items_per_second is stereo pairs per second.
#include <benchmark/benchmark.h>

#include "core/sim/stereo_rig.h"

namespace ag::sim {
namespace {

void RenderPairs(benchmark::State& state, int width, bool noise) {
  Scenario s = LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json");
  s.width = width;
  s.height = width * 3 / 4;
  if (!noise) s.noise.image_sigma = 0.0;
  const World world(s, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
  const HeadKinematics kin = ScenarioKinematics(s);
  StereoRig rig(world, kin, ScenarioCamera(s));
  const JointState q = InitialJoints(world, kin);
  std::uint64_t frame = 0;
  for (auto _ : state) {
    const StereoImages images = rig.Render(frame / 30.0, q, 1.0, frame);
    benchmark::DoNotOptimize(images.left.data);
    ++frame;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

void BM_StereoPair320x240(benchmark::State& state) { RenderPairs(state, 320, true); }
void BM_StereoPair320x240NoNoise(benchmark::State& state) { RenderPairs(state, 320, false); }
void BM_StereoPair640x480(benchmark::State& state) { RenderPairs(state, 640, true); }
BENCHMARK(BM_StereoPair320x240)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StereoPair320x240NoNoise)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StereoPair640x480)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ag::sim

BENCHMARK_MAIN();
