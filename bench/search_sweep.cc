// Robustness sweep of the gaze-line searches over randomised variants of a scenario (person and
// object positions, gaze-sensor noise, seed; core/sim/scenario_variants.h):
//   ./build/bench/search_sweep [--scenario NAME] [--variants N] [--search fast|stepping|both]
//   [--first SEED]
//   ./build/bench/search_sweep --base      (the three shipped search scenes as they are)
// Prints one line per variant and the success rate of each search. Knobs for experiments:
// AG_FOVEA_PX, AG_WEIGHT_SIGMA, AG_PEAK_MARGIN override the engine's defaults; AG_SHOW_PEAKS=1
// lists the best interior peaks of the candidate curve for each miss.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/pipeline/sim_session.h"
#include "core/sim/scenario_variants.h"
#include "core/util/allocator.h"
#include "core/util/logging.h"

using namespace ag;

namespace {
// Experiment knobs: AG_FOVEA_PX, AG_WEIGHT_SIGMA, AG_PEAK_MARGIN override the engine's defaults.
void ApplyExperimentKnobs(SimRunOptions* options) {
  BehaviourOptions& b = options->engine.behaviour;
  if (const char* r = std::getenv("AG_FOVEA_PX")) b.zdf.fovea_radius_px = std::atof(r);
  if (const char* w = std::getenv("AG_WEIGHT_SIGMA")) b.zdf.weight_sigma = std::atof(w);
  if (const char* m = std::getenv("AG_PEAK_MARGIN")) b.first_peak_margin = std::atof(m);
}
}  // namespace

int main(int argc, char** argv) {
  std::string scenario = "look_at_cup", which = "both";
  bool base_only =
      false;  // --base: run the scenarios as shipped (look_at_cup, three_objects, cluttered_table)
  int variants = 50;
  unsigned first = 1000;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--base")) base_only = true;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--scenario")) scenario = argv[i + 1];
    if (!std::strcmp(argv[i], "--variants")) variants = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--search")) which = argv[i + 1];
    if (!std::strcmp(argv[i], "--first")) first = static_cast<unsigned>(std::atoi(argv[i + 1]));
  }
  ConfigureAllocatorForImages();
  Logger::Instance().SetMinLevel(LogLevel::kError);
  if (base_only) {
    for (const char* name : {"look_at_cup", "three_objects", "cluttered_table"}) {
      SimRunOptions options;
      ApplyExperimentKnobs(&options);
      SimSession session(
          sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/" + name + ".json"),
          std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png", options);
      const RunReport r = session.Run();
      std::printf("%s: success %.2f worst error %.3f m\n", name, r.success_rate, r.object_error_m);
    }
    return 0;
  }
  const sim::Scenario base =
      sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/" + scenario + ".json");
  for (SearchMethod method : {SearchMethod::kFast, SearchMethod::kStepping}) {
    if (which != "both" && which != SearchMethodName(method)) continue;
    int found = 0;
    double worst_t = 0;
    for (int i = 0; i < variants; ++i) {
      const sim::Scenario s = sim::RandomVariant(base, first + i);
      SimRunOptions options;
      options.engine.behaviour.search = method;
      ApplyExperimentKnobs(&options);
      options.stop_after_searches = true;
      options.expected_searches = 1;
      SimSession session(s, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png", options);
      const RunReport r = session.Run();
      if (r.searches.empty()) {
        std::printf("%s variant %u: no search\n", SearchMethodName(method), first + i);
        continue;
      }
      const SearchEvaluation& e = r.searches[0];
      if (!e.record.completed) {
        for (std::size_t k = r.events.size() > 6 ? r.events.size() - 6 : 0; k < r.events.size();
             ++k)
          std::printf("    %.2f %s %s\n", r.events[k].t_s, r.events[k].name.c_str(),
                      r.events[k].detail.c_str());
      }
      // Where the true gaze line passes the looked-at object's centre.
      const sim::WorldState st = session.World().StateAt(e.record.t_steady_s);
      double centre_d = -1;
      for (const auto& o : st.objects)
        if (o.id == e.true_object_id)
          centre_d = (o.centre_m - st.person.HeadOrigin()).dot(st.person.GazeDirection());
      const bool ok = e.found && e.object_error_m <= 0.03;
      if (!ok && std::getenv("AG_SHOW_PEAKS")) {
        const auto& c = e.record.ncc_curve;
        std::vector<std::pair<double, double>> peaks;
        for (std::size_t k = 1; k + 1 < c.size(); ++k)
          if (c[k].second >= c[k - 1].second && c[k].second >= c[k + 1].second)
            peaks.push_back({c[k].second, c[k].first});
        std::sort(peaks.rbegin(), peaks.rend());
        std::printf("    peaks:");
        for (std::size_t k = 0; k < peaks.size() && k < 5; ++k)
          std::printf(" d=%.3f(%.3f)", peaks[k].second, peaks[k].first);
        std::printf("\n");
      }
      found += ok;
      if (e.t_search_s > worst_t) worst_t = e.t_search_s;
      std::printf(
          "%s variant %u: %s found '%s' d=%.3f (object centre at %.3f) score %.3f error %.3f m t "
          "%.2f s\n",
          SearchMethodName(method), first + i, ok ? "ok  " : "MISS", e.found_object_id.c_str(),
          e.record.found_d_m, centre_d, e.record.ncc_max, e.object_error_m, e.t_search_s);
    }
    std::printf(
        "%s search: %d of %d variants found the object within 3 cm (%.0f%%); worst t_search %.2f "
        "s\n",
        SearchMethodName(method), found, variants, 100.0 * found / variants, worst_t);
  }
  return 0;
}
