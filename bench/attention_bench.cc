// The attention pipeline's per-frame cost at 320x240 on simulator frames (walk_3kmh, head still):
// one Bayesian flow at full and at half resolution (FlowOptions::finest_level), the skin map, and
// one camera's whole AttentionTracker::Process (two flows, forward-backward check, skin, particle
// filter) at both resolutions. A stereo frame costs two Process calls; at 30 Hz the budget for
// everything is 33 ms. Compare the rows of one run:
//   ./build/bench/attention_bench --benchmark_min_time=0.5
#include <benchmark/benchmark.h>
#include <opencv2/core/utility.hpp>

#include <vector>

#include "core/sim/stereo_rig.h"
#include "core/vision/attention_tracker.h"

namespace ag {
namespace {

const std::vector<cv::Mat>& Frames() {
  static const std::vector<cv::Mat> frames = [] {
    std::vector<cv::Mat> out;
    const sim::Scenario s =
        sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/walk_3kmh.json");
    const sim::World world(s, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
    const HeadKinematics kin = sim::ScenarioKinematics(s);
    sim::StereoRig rig(world, kin, sim::ScenarioCamera(s));
    const JointState q = sim::InitialJoints(world, kin);
    for (int i = 0; i < 16; ++i) out.push_back(rig.Render(1.2 + i / 30.0, q, 1.0, i).left);
    return out;
  }();
  return frames;
}

void BM_Flow(benchmark::State& state) {
  cv::setNumThreads(1);
  FlowOptions options;
  options.finest_level = static_cast<int>(state.range(0));
  const auto& f = Frames();
  std::size_t i = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ComputeBayesianFlow(f[i - 1], f[i], options));
    i = i + 1 < f.size() ? i + 1 : 1;
  }
}
BENCHMARK(BM_Flow)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_SkinMap(benchmark::State& state) {
  cv::setNumThreads(1);
  const SkinChart chart = SkinChart::Load(std::string(AG_RESOURCE_DIR) + "/skin/skin_chart.yml");
  const auto& f = Frames();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(chart.ProbabilityMap(f[i]));
    i = (i + 1) % f.size();
  }
}
BENCHMARK(BM_SkinMap)->Unit(benchmark::kMillisecond);

void BM_AttentionTrackerProcess(benchmark::State& state) {
  cv::setNumThreads(1);
  const SkinChart chart = SkinChart::Load(std::string(AG_RESOURCE_DIR) + "/skin/skin_chart.yml");
  AttentionOptions options;
  options.flow.finest_level = static_cast<int>(state.range(0));
  AttentionTracker tracker(320, 240, chart, options);
  const auto& f = Frames();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.Process(f[i]));
    i = (i + 1) % f.size();
  }
}
BENCHMARK(BM_AttentionTrackerProcess)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ag

BENCHMARK_MAIN();
