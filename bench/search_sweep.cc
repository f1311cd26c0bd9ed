// Robustness sweep of the gaze-line searches over randomised variants of a scenario (person and
// object positions, gaze-sensor noise, seed; core/sim/scenario_variants.h):
//   ./build/bench/search_sweep [--scenario NAME] [--variants N] [--search fast|stepping|both]
//   [--first SEED]
//   ./build/bench/search_sweep --base      (the three shipped search scenes as they are)
// Prints one line per variant and the success rate of each search. Knobs for experiments:
// AG_FOVEA_PX, AG_WEIGHT_SIGMA (the line scoring), AG_HYP_MARGIN, AG_HYP_MAX, AG_HYP_SEPARATION
// (the hypotheses), AG_CONFIRM_ZOOM, AG_CONFIRM_FOVEA, AG_CONFIRM_WINDOW, AG_CONFIRM_FAR,
// AG_CONFIRM_CONTRAST, AG_CONFIRM_MIN_CONTRAST, AG_CONFIRM_MIN_SCORE, AG_CONFIRM_GRADIENT,
// AG_SPARE (the zoomed
// confirmation) override the engine's defaults. AG_SHOW_PEAKS=1 lists, for each miss, the
// hypotheses with their line and confirmed scores and the true chord (AG_SHOW_CURVES=1: the
// confirmation curve too); AG_SHOW_EVENTS=1 the last events of each run.
#include <algorithm>
#include <cmath>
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
// Experiment knobs (names in the header comment) override the engine's defaults.
void ApplyExperimentKnobs(SimRunOptions* options) {
  BehaviourOptions& b = options->engine.behaviour;
  if (const char* r = std::getenv("AG_FOVEA_PX")) b.zdf.fovea_radius_px = std::atof(r);
  if (const char* w = std::getenv("AG_WEIGHT_SIGMA")) b.zdf.weight_sigma = std::atof(w);
  if (const char* m = std::getenv("AG_HYP_MARGIN")) b.hypotheses.margin = std::atof(m);
  if (const char* n = std::getenv("AG_HYP_MAX")) b.hypotheses.max_count = std::atoi(n);
  if (const char* s = std::getenv("AG_HYP_SEPARATION")) b.hypotheses.separation_m = std::atof(s);
  if (const char* z = std::getenv("AG_CONFIRM_ZOOM")) b.confirm_zoom = std::atof(z);
  if (const char* f = std::getenv("AG_CONFIRM_FOVEA")) b.confirm_zdf.fovea_radius_px = std::atof(f);
  if (const char* w = std::getenv("AG_CONFIRM_WINDOW")) b.confirm_window_m = std::atof(w);
  if (const char* w = std::getenv("AG_CONFIRM_FAR")) b.confirm_window_far_m = std::atof(w);
  if (const char* n = std::getenv("AG_SPARE")) b.spare_hypotheses = std::atoi(n);
  if (const char* c = std::getenv("AG_CONFIRM_CONTRAST"))
    b.confirm_zdf.contrast_shift_px = std::atof(c);
  if (const char* c = std::getenv("AG_CONFIRM_MIN_CONTRAST")) b.confirm_min_contrast = std::atof(c);
  if (const char* c = std::getenv("AG_CONFIRM_MIN_SCORE")) b.confirm_min_score = std::atof(c);
  if (const char* g = std::getenv("AG_CONFIRM_GRADIENT"))
    b.confirm_zdf.gradient = std::atoi(g) != 0;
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
      for (const SearchEvaluation& e : r.searches) {
        std::printf("  true '%s' found '%s' d=%.3f error %.3f m t %.2f s; hypotheses:",
                    e.true_object_id.c_str(), e.found_object_id.c_str(), e.record.found_d_m,
                    e.object_error_m, e.t_search_s);
        for (const auto& h : e.record.hypotheses)
          std::printf(" d=%.3f(%.3f) -> d=%.3f(%.3f c %.3f)", h.peak.d_m, h.peak.score,
                      h.confirmed.d_m, h.confirmed.score, h.contrast);
        const sim::WorldState st = session.World().StateAt(e.record.t_steady_s);
        const auto span = session.World().IntersectObject(
            st, e.true_object_id, st.person.HeadOrigin(), st.person.GazeDirection());
        if (span) std::printf("; true chord d=%.3f..%.3f", span->first, span->second);
        const sim::WorldState at_found = session.World().StateAt(e.record.t_found_s);
        std::printf(
            "; found point %.3f m from the object's surface\n",
            session.World().DistanceToObject(at_found, e.true_object_id, e.record.found_point_m));
        if (std::getenv("AG_SHOW_CURVES")) {
          std::printf("    confirm:");
          for (const auto& [d, sc] : e.record.confirm_curve) std::printf(" %.3f:%.3f", d, sc);
          std::printf("\n");
        }
      }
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
      if (!e.record.completed || std::getenv("AG_SHOW_EVENTS")) {
        const std::size_t shown = std::getenv("AG_SHOW_EVENTS") ? 14 : 6;
        for (std::size_t k = r.events.size() > shown ? r.events.size() - shown : 0;
             k < r.events.size(); ++k)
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
        std::printf("    hypotheses:");
        for (const auto& h : e.record.hypotheses)
          std::printf(" d=%.3f(%.3f) -> d=%.3f(%.3f c %.3f)", h.peak.d_m, h.peak.score,
                      h.confirmed.d_m, h.confirmed.score, h.contrast);
        const auto span = session.World().IntersectObject(
            st, e.true_object_id, st.person.HeadOrigin(), st.person.GazeDirection());
        if (span) std::printf("; true chord d=%.3f..%.3f", span->first, span->second);
        std::printf("\n");
        if (std::getenv("AG_SHOW_CURVES")) {
          std::printf("    confirm:");
          for (const auto& [d, sc] : e.record.confirm_curve) std::printf(" %.3f:%.3f", d, sc);
          std::printf("\n");
        }
      }
      found += ok;
      if (e.t_search_s > worst_t) worst_t = e.t_search_s;
      double won = -2, won_c = -2;
      for (const auto& h : e.record.hypotheses)
        if (std::abs(h.confirmed.d_m - e.record.found_d_m) < 1e-9)
          won = h.confirmed.score, won_c = h.contrast;
      if (std::getenv("AG_SHOW_WINNER"))
        std::printf("    winner: confirmed score %.3f contrast %.3f\n", won, won_c);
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
