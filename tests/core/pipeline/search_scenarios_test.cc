// The gaze-directed object search end to end on the shipped scenarios (stepped mode, the simulated
// gaze sensor): every search finds the looked-at object.
#include <gtest/gtest.h>

#include "core/pipeline/sim_session.h"

namespace ag {
namespace {

RunReport RunScenario(const std::string& name, SearchMethod method) {
  SimRunOptions options;
  options.engine.behaviour.search = method;
  SimSession session(
      sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/" + name + ".json"),
      std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png", options);
  return session.Run();
}

void ExpectEverySearchFinds(const RunReport& r, std::size_t searches) {
  ASSERT_EQ(r.searches.size(), searches) << r.scenario;
  EXPECT_EQ(r.success_rate, 1.0) << r.scenario;
  for (const auto& s : r.searches) {
    EXPECT_TRUE(s.found) << r.scenario << ": looked at " << s.true_object_id << ", found '"
                         << s.found_object_id << "'";
    // 3 cm: the tolerance; measured 0.2-1.4 cm (docs/report.md).
    EXPECT_LE(s.object_error_m, 0.03) << r.scenario << " " << s.true_object_id;
    // 1.5 s from steady gaze to object found; measured 0.73-1.47 s (the zoomed confirmation of
    // up to four hypotheses; docs/report.md).
    EXPECT_LE(s.t_search_s, 1.5) << r.scenario << " " << s.true_object_id;
    EXPECT_GT(s.t_search_s, 0.0);
  }
}

TEST(SearchScenariosTest, FastSearchFindsTheCup) {
  ExpectEverySearchFinds(RunScenario("look_at_cup", SearchMethod::kFast), 1);
}

TEST(SearchScenariosTest, FastSearchFindsEachOfThreeObjects) {
  ExpectEverySearchFinds(RunScenario("three_objects", SearchMethod::kFast), 3);
}

TEST(SearchScenariosTest, FastSearchTellsTheTwinCupsApartOnTheClutteredTable) {
  ExpectEverySearchFinds(RunScenario("cluttered_table", SearchMethod::kFast), 2);
}

TEST(SearchScenariosTest, SteppingSearchAsInThePaperFindsTheCup) {
  const RunReport r = RunScenario("look_at_cup", SearchMethod::kStepping);
  ASSERT_EQ(r.searches.size(), 1u);
  EXPECT_TRUE(r.searches[0].found) << r.searches[0].found_object_id;
  EXPECT_LE(r.searches[0].object_error_m, 0.03);
  // 67 fixations, each settled and measured: seconds, not the fast search's fraction of one
  // (the paper: about 11 s; here 3.5 s because the simulated motors settle in about 2 frames).
  EXPECT_GT(r.searches[0].t_search_s, 2.0);
  EXPECT_EQ(r.searches[0].record.ncc_curve.size(), 67u);
}

}  // namespace
}  // namespace ag
