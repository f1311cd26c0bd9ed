// 50 randomised variants of look_at_cup (person and cup positions, gaze-sensor noise, seed; the
// same as `./build/bench/search_sweep --variants 50 --search fast`). The issue asks for 95% of
// them within 3 cm of the cup with the fast search; it finds all 50 (measured 2026-12-13; before
// the zoomed confirmation of several hypotheses, 39: docs/report.md).
#include <gtest/gtest.h>

#include "core/pipeline/sim_session.h"
#include "core/sim/scenario_variants.h"

namespace ag {
namespace {

TEST(RandomisedSearchTest, FastSearchFindsTheCupInMostVariants) {
  const sim::Scenario base =
      sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json");
  constexpr int kVariants = 50;
  int found = 0;
  for (int i = 0; i < kVariants; ++i) {
    SimRunOptions options;
    options.stop_after_searches = true;
    options.expected_searches = 1;
    SimSession session(sim::RandomVariant(base, 1000 + i),
                       std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png", options);
    const RunReport r = session.Run();
    const bool ok =
        r.searches.size() == 1 && r.searches[0].found && r.searches[0].object_error_m <= 0.03;
    found += ok;
    if (!ok && !r.searches.empty()) {
      std::printf("variant %d: found '%s' error %.3f m\n", i, r.searches[0].found_object_id.c_str(),
                  r.searches[0].object_error_m);
    }
  }
  std::printf("fast search: %d of %d variants found the cup within 3 cm\n", found, kVariants);
  RecordProperty("found", found);
  EXPECT_GE(found, 48);  // the 95%; measured 50
}

}  // namespace
}  // namespace ag
