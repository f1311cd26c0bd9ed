// The out-of-sample evaluation (docs/evaluation.md): the gaze-line searches, with the simulated
// gaze sensor or gaze from the images, over randomised scenes of core/sim/evaluation_scenes.h.
//   ./build/bench/evaluation_sweep --set tuning|test [--scenes N] [--skip K]
//       [--search fast|stepping|both] [--gaze-source simulated|vision|both] [--write-scenes DIR]
//       [--write-only] [--quiet] [--detail] [--face-only]
// Runs scenes K+1..K+N of the set (24 by default). Prints one line per look (found, error, time),
// then per method: the looks found (the found point on the looked-at object and within 3 cm of
// its chord, as search_sweep counts), the median and worst error of those found, the worst
// t_search, and the misses listed, then counted by where they went wrong (never searched; the
// true gaze line misses the object; no peak of the line scoring on it; a peak on it whose zoomed
// candidate lies off it; a zoomed candidate on it, but another chosen). With gaze from the images
// it also prints when each scene's first face model was acquired (t_first_model_s; the person looks
// at the head, frontal, from t = 0). --write-scenes writes each scene's JSON, to run it with
// activegaze-cli (--write-only: only that, no runs). --face-only runs each scene with gaze from the
// images for its first 2 s only (the person looks at the head, frontal) and prints only when the
// first face model came: the acquisition's figure over many scenes in minutes (issue 29).
// Each fast search's line ends with what chose its point (confirmed_by: contrast, surface or line
// scoring), counted per method at the end.
// --detail adds, for each miss, the hypotheses (line score -> confirmed score, contrast,
// and the candidate that passed the surface test), where
// the true gaze line at the steady gaze passes through the object and the found point's distance
// from the object's surface.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "core/pipeline/sim_session.h"
#include "core/sim/evaluation_scenes.h"
#include "core/util/allocator.h"
#include "core/util/logging.h"

using namespace ag;

namespace {

struct Tally {
  int looks = 0, found = 0;
  std::vector<double> errors;  // of the found
  double worst_t = 0;
  std::vector<std::string> misses;
  std::map<std::string, int> causes;  // of the misses (MissCause)
  std::map<std::string, std::pair<int, int>> by_rule;  // fast search: per confirmed_by, found / all
  std::vector<double> t_first_model;  // per scene (-1: never)
  std::vector<std::string> no_model;
};

// Where a miss went wrong, from the search's record and the true gaze line at the steady gaze
// (a distance on the line within 3 cm of the true chord counts as on the object).
std::string MissCause(const SearchRecord& rec,
                      const std::optional<std::pair<double, double>>& chord) {
  if (!rec.completed) return "not completed";
  if (!chord) return "the true gaze line misses the object";
  const auto on = [&](double d) { return d >= chord->first - 0.03 && d <= chord->second + 0.03; };
  bool confirmed_on = false, peak_on = false;
  for (const auto& h : rec.hypotheses) {
    confirmed_on |= on(h.confirmed.d_m);
    peak_on |= on(h.peak.d_m);
  }
  if (confirmed_on) return "a candidate on the object, another chosen";
  if (peak_on) return "a line peak on the object, its zoomed candidate off it";
  return "no line peak on the object";
}

double Median(std::vector<double> v) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Experiment knobs for choosing the surface test's parameters on the tuning set (environment
// variables; unset: the defaults).
void ApplyExperimentKnobs(BehaviourOptions* b) {
  const auto num = [](const char* name, double* v) {
    if (const char* s = std::getenv(name)) *v = std::atof(s);
  };
  if (const char* s = std::getenv("AG_SURFACE")) b->confirm_surface = std::atoi(s) != 0;
  if (const char* s = std::getenv("AG_SURFACE_FIRST")) b->surface_first = std::atoi(s) != 0;
  if (const char* s = std::getenv("AG_CONFIRM_FIRST")) b->confirm_first = std::atoi(s) != 0;
  if (const char* s = std::getenv("AG_FALLBACK_ZOOMED"))
    b->fallback_best_zoomed = std::atoi(s) != 0;
  if (const char* s = std::getenv("AG_SPARE")) b->spare_hypotheses = std::atoi(s);
  if (const char* s = std::getenv("AG_MAX_COVER")) b->confirm_max_cover = std::atoi(s);
  num("AG_SURFACE_RANGE", &b->surface_range_px);
  num("AG_SURFACE_TOL", &b->surface_shift_tol_px);
  num("AG_SURFACE_MIN_NCC", &b->surface_min_ncc);
  num("AG_SURFACE_UNIQUENESS", &b->surface_min_uniqueness);
}

// Writes the scene's JSON into dir (created if missing); false, with a message, when it cannot.
bool WriteScene(const std::string& dir, unsigned seed) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = dir + "/eval_" + std::to_string(seed) + ".json";
  std::ofstream out(path);
  out << sim::EvaluationSceneJson(seed);
  out.close();
  if (!out) {
    std::fprintf(stderr, "evaluation_sweep: cannot write %s%s%s\n", path.c_str(), ec ? ": " : "",
                 ec ? ec.message().c_str() : "");
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string set_name = "test", which = "fast", gaze_which = "simulated", write_dir;
  int scenes = 24, skip = 0;
  bool quiet = false, detail = false, write_only = false, face_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--quiet") {
      quiet = true;
    } else if (a == "--detail") {
      detail = true;
    } else if (a == "--write-only") {
      write_only = true;
    } else if (a == "--face-only") {
      face_only = true;
    } else if (a == "--set" && has_value) {
      set_name = argv[++i];
    } else if (a == "--scenes" && has_value) {
      scenes = std::atoi(argv[++i]);
    } else if (a == "--skip" && has_value) {
      skip = std::atoi(argv[++i]);
    } else if (a == "--search" && has_value) {
      which = argv[++i];
    } else if (a == "--gaze-source" && has_value) {
      gaze_which = argv[++i];
    } else if (a == "--write-scenes" && has_value) {
      write_dir = argv[++i];
    } else {
      std::fprintf(stderr, "evaluation_sweep: unknown or incomplete option '%s'\n", a.c_str());
      return 2;
    }
  }
  const sim::EvaluationSet set = sim::ParseEvaluationSet(set_name);
  ConfigureAllocatorForImages();
  Logger::Instance().SetMinLevel(LogLevel::kError);
  const unsigned first = sim::EvaluationFirstSeed(set) + static_cast<unsigned>(skip);
  if (write_only) {
    if (write_dir.empty()) {
      std::fprintf(stderr, "evaluation_sweep: --write-only needs --write-scenes DIR\n");
      return 2;
    }
    for (int i = 0; i < scenes; ++i) {
      const unsigned seed = first + static_cast<unsigned>(i);
      if (!WriteScene(write_dir, seed)) return 1;
    }
    std::printf("wrote %d scenes of the %s set to %s\n", scenes, sim::EvaluationSetName(set),
                write_dir.c_str());
    return 0;
  }
  std::printf("evaluation set '%s': scenes %u-%u\n", sim::EvaluationSetName(set), first,
              first + scenes - 1);
  if (face_only) gaze_which = "vision", which = "fast";
  for (const char* gaze : {"simulated", "vision"}) {
    if (gaze_which != "both" && gaze_which != gaze) continue;
    for (SearchMethod method : {SearchMethod::kFast, SearchMethod::kStepping}) {
      if (which != "both" && which != SearchMethodName(method)) continue;
      Tally tally;
      for (int i = 0; i < scenes; ++i) {
        const unsigned seed = first + static_cast<unsigned>(i);
        if (!write_dir.empty() && !WriteScene(write_dir, seed)) return 1;
        const sim::Scenario s = sim::EvaluationScene(seed);
        const std::vector<sim::Look> looks = sim::LooksOf(s);
        SimRunOptions options;
        options.engine.behaviour.search = method;
        options.gaze_source = gaze;
        ApplyExperimentKnobs(&options.engine.behaviour);
        if (face_only) options.until_s = 2.0 + 0.5 / 30;  // the frame at 2 s included
        SimSession session(s, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png", options);
        const RunReport r = session.Run();
        if (std::string(gaze) == "vision") {
          tally.t_first_model.push_back(r.face.t_first_model_s);
          if (r.face.t_first_model_s < 0 || r.face.t_first_model_s > 2.0) {
            char line[160];
            std::snprintf(line, sizeof line, "eval_%u: first face model %s", seed,
                          r.face.t_first_model_s < 0
                              ? "never"
                              : ("at " + std::to_string(r.face.t_first_model_s) + " s").c_str());
            std::string why = line;
            for (const auto& [reason, n] : r.face.acquisition_failures)
              why += " " + reason + " x" + std::to_string(n);
            if (!r.face.last_acquisition_error.empty())
              why += "; last: " + r.face.last_acquisition_error;
            tally.no_model.push_back(why);
          }
          if (face_only) {
            if (!quiet)
              std::printf("  eval_%u: first face model %.2f s (%d attempts)\n", seed,
                          r.face.t_first_model_s, r.face.acquisition_attempts);
            std::fflush(stdout);
            continue;
          }
        }
        for (const sim::Look& look : looks) {
          ++tally.looks;
          const SearchEvaluation* e = SearchOfLook(r, look.object_id, look.t_start_s, look.t_end_s);
          char line[256];
          if (!e) {
            std::snprintf(line, sizeof line, "eval_%u %s (%.0f-%.0f s): never searched", seed,
                          look.object_id.c_str(), look.t_start_s, look.t_end_s);
          } else {
            const bool ok = FoundWithin(*e, 0.03);
            tally.found += ok;
            if (ok) tally.errors.push_back(e->object_error_m);
            tally.worst_t = std::max(tally.worst_t, e->t_search_s);
            const std::string& rule = e->record.confirmed_by;
            if (!rule.empty()) {
              tally.by_rule[rule].first += ok;
              ++tally.by_rule[rule].second;
            }
            std::snprintf(line, sizeof line,
                          "eval_%u %s: %s found '%s' error %.3f m ncc_max %.2f t_search %.2f s%s%s",
                          seed, look.object_id.c_str(), ok ? "ok  " : "MISS",
                          e->found_object_id.c_str(), e->object_error_m, e->record.ncc_max,
                          e->t_search_s, rule.empty() ? "" : " by ", rule.c_str());
            if (ok) {
              if (!quiet) std::printf("  %s %s: %s\n", gaze, SearchMethodName(method), line);
              continue;
            }
          }
          if (!quiet) std::printf("  %s %s: %s\n", gaze, SearchMethodName(method), line);
          tally.misses.push_back(line);
          if (!e) {
            ++tally.causes["never searched"];
          } else {
            const sim::WorldState st = session.World().StateAt(e->record.t_steady_s);
            ++tally.causes[MissCause(e->record, session.World().IntersectObject(
                                                    st, look.object_id, st.person.HeadOrigin(),
                                                    st.person.GazeDirection()))];
          }
          if (detail && e) {
            std::printf("    hypotheses:");
            for (const auto& h : e->record.hypotheses) {
              std::printf(" d=%.3f(%.3f) -> d=%.3f(%.3f c %.3f)", h.peak.d_m, h.peak.score,
                          h.confirmed.d_m, h.confirmed.score, h.contrast);
              if (h.surface)
                std::printf(" surface d=%.3f(%.3f)", h.surface_point.d_m, h.surface_point.score);
            }
            const sim::WorldState st = session.World().StateAt(e->record.t_steady_s);
            const auto span = session.World().IntersectObject(
                st, look.object_id, st.person.HeadOrigin(), st.person.GazeDirection());
            if (span) std::printf("; true chord d=%.3f..%.3f", span->first, span->second);
            const sim::WorldState at = session.World().StateAt(e->record.t_found_s);
            std::printf(
                "; found %.3f m from the object\n",
                session.World().DistanceToObject(at, look.object_id, e->record.found_point_m));
          }
        }
        std::fflush(stdout);
      }
      if (!face_only)
        std::printf(
            "%s gaze, %s search: %d of %d looks found (%.1f%%); error median %.3f m worst %.3f m; "
            "worst t_search %.2f s\n",
            gaze, SearchMethodName(method), tally.found, tally.looks,
            tally.looks ? 100.0 * tally.found / tally.looks : 0.0, Median(tally.errors),
            tally.errors.empty() ? -1.0
                                 : *std::max_element(tally.errors.begin(), tally.errors.end()),
            tally.worst_t);
      for (const std::string& m : tally.misses) std::printf("  miss: %s\n", m.c_str());
      for (const auto& [cause, n] : tally.causes)
        std::printf("  misses: %d %s\n", n, cause.c_str());
      for (const auto& [rule, n] : tally.by_rule)
        std::printf("  chosen by %s: %d searches, %d found\n", rule.c_str(), n.second, n.first);
      if (!tally.t_first_model.empty()) {
        int within = 0, never = 0;
        std::vector<double> acquired;
        for (double t : tally.t_first_model) {
          within += t >= 0 && t <= 2.0;
          never += t < 0;
          if (t >= 0) acquired.push_back(t);
        }
        std::printf(
            "  face model within 2 s on %d of %zu scenes, never on %d; t_first_model_s of those "
            "acquired: median %.2f s, worst %.2f s\n",
            within, tally.t_first_model.size(), never, Median(acquired),
            acquired.empty() ? -1.0 : *std::max_element(acquired.begin(), acquired.end()));
        if (face_only)
          std::printf("  (--face-only: each run ends at 2 s; never is not within 2 s)\n");
        for (const std::string& m : tally.no_model) std::printf("  late or none: %s\n", m.c_str());
      }
    }
  }
  return 0;
}
