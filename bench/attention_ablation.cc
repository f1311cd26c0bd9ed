// The attention ablation (issue 6): each attention scenario run through the engine (stepped, the
// same as `activegaze-cli run`) with the full pipeline and with one part switched off, in the same
// process: ego-motion compensation (k_v = 0), the forward-backward flow check, and the
// motion-consistent skin evidence. Prints one row per scenario and variant: attention time,
// tracking error of the centroid and of the true head (mean ± std px, left/right), depth RMSE
// (Kalman / raw), the share of the person's frames spent tracking, false attention events, and
// the floor under the centroid error's RMS that the pan motor's limits leave (L/R px).
//   ./build/bench/attention_ablation [--scenario NAME]...   (default: the four attention scenes)
// Takes about 20 s per run on this machine; a sweep, not a test.
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "core/pipeline/sim_session.h"
#include "core/util/allocator.h"
#include "core/util/logging.h"

using namespace ag;

namespace {

struct Variant {
  const char* name;
  std::function<void(PersonTrackerOptions*)> apply;
};

std::string Err(const MeanStd& l, const MeanStd& r) {
  char b[96];
  std::snprintf(b, sizeof b, "%6.1f±%5.1f /%6.1f±%5.1f", l.mean, l.std, r.mean, r.std);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> scenarios;
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "--scenario")) scenarios.push_back(argv[++i]);
  if (scenarios.empty())
    scenarios = {"walk_3kmh", "walk_brick_wall", "wave_and_walk", "distractors_only"};
  const std::vector<Variant> variants = {
      {"full", [](PersonTrackerOptions*) {}},
      {"no ego-motion (k_v=0)", [](PersonTrackerOptions* o) { o->attention.k_v = 0.0; }},
      {"no forward-backward",
       [](PersonTrackerOptions* o) { o->attention.forward_backward_px = 0; }},
      {"no motion-consistent skin",
       [](PersonTrackerOptions* o) { o->attention.motion_consistent_skin = false; }},
      {"no flow velocity", [](PersonTrackerOptions* o) { o->flow_velocity = false; }},
      {"no still-skin background",
       [](PersonTrackerOptions* o) { o->attention.background_skin_frames = 0; }},
      {"no flow v, lead+keep 0.05",
       [](PersonTrackerOptions* o) {
         o->flow_velocity = false;
         o->lead_s = 0.05;
         o->keep_threshold = 0.05;
       }},
  };
  ConfigureAllocatorForImages();
  Logger::Instance().SetMinLevel(LogLevel::kError);
  std::printf("%-17s %-26s %6s %-28s %-28s %-13s %5s %5s %s\n", "scenario", "variant", "t_att",
              "centroid err L / R (px)", "truth err L / R (px)", "depth K / raw", "track", "false",
              "floor L / R");
  for (const std::string& name : scenarios) {
    const sim::Scenario scenario =
        sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/" + name + ".json");
    for (const Variant& v : variants) {
      SimRunOptions options;
      v.apply(&options.engine.behaviour.person);
      SimSession session(scenario, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png", options);
      const RunReport r = session.Run();
      const AttentionReport& a = r.attention;
      std::printf("%-17s %-26s %6.2f %-28s %-28s %5.3f / %5.3f %5.2f %5d %5.1f / %5.1f\n",
                  name.c_str(), v.name, a.t_attention_s,
                  Err(a.tracking_err_left_px, a.tracking_err_right_px).c_str(),
                  Err(a.truth_err_left_px, a.truth_err_right_px).c_str(), a.depth_rmse_m,
                  a.depth_raw_rmse_m, a.tracking_fraction, a.false_attention,
                  a.tracking_floor_left_px, a.tracking_floor_right_px);
      std::fflush(stdout);
    }
  }
  return 0;
}
