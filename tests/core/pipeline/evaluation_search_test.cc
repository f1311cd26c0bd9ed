// The fast search on the evaluation's test set (docs/evaluation.md): the 24 scenes of seeds
// 100001-100024 with the simulated gaze sensor, the same runs as
// `./build/bench/evaluation_sweep --set test --search fast`. The test set is measured, never used
// to choose a parameter. Built twice, AG_EVAL_HALF 0 and 1, one half of the set each, so that
// ctest runs them side by side.
#include <cstdio>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "core/pipeline/sim_session.h"
#include "core/sim/evaluation_scenes.h"

namespace ag {
namespace {

// The looks found within 3 cm (FoundWithin) of test scenes first..first + count - 1, and all looks.
std::pair<int, int> RunTestScenes(unsigned first, int count) {
  int found = 0, looks = 0;
  for (int i = 0; i < count; ++i) {
    const unsigned seed = first + static_cast<unsigned>(i);
    const sim::Scenario s = sim::EvaluationScene(seed);
    SimRunOptions options;
    options.engine.behaviour.search = SearchMethod::kFast;
    SimSession session(s, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png", options);
    const RunReport r = session.Run();
    for (const sim::Look& look : sim::LooksOf(s)) {
      ++looks;
      const SearchEvaluation* e = SearchOfLook(r, look.object_id, look.t_start_s, look.t_end_s);
      const bool ok = e && FoundWithin(*e, 0.03);
      found += ok;
      std::printf("eval_%u %s: %s\n", seed, look.object_id.c_str(),
                  ok ? "found" : (e ? "missed" : "never searched"));
    }
  }
  return {found, looks};
}

const unsigned kFirst = sim::EvaluationFirstSeed(sim::EvaluationSet::kTest);

// Measured 2026-12-25: 38 of the set's 54 looks (70.4 %), 19 of 25 in the first half and 19 of 29
// in the second. The runs are deterministic; each bound is one look below its measurement, so
// that an unrelated change flipping one look does not fail the suite, and a real loss does. The
// issue's target is 97 %: far off (docs/evaluation.md lists where the misses go wrong).
#if AG_EVAL_HALF == 0
TEST(EvaluationSearchTest, FastSearchOnTheFirstHalfOfTheTestSet) {
  const auto [found, looks] = RunTestScenes(kFirst, 12);
  RecordProperty("found", found);
  EXPECT_EQ(looks, 25);
  EXPECT_GE(found, 18);
}
#else
TEST(EvaluationSearchTest, FastSearchOnTheSecondHalfOfTheTestSet) {
  const auto [found, looks] = RunTestScenes(kFirst + 12, 12);
  RecordProperty("found", found);
  EXPECT_EQ(looks, 29);
  EXPECT_GE(found, 18);
}
#endif

}  // namespace
}  // namespace ag
