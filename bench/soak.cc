// Soak: a scenario run for a long time, stepped (as fast as the CPU allows) or in real time, with
// the process's resident memory sampled every simulated minute. Memory growth after the first
// minute (when the caches, the history ring and the heap have settled) must stay <= 1 %.
//   ./build/bench/soak [--scenario FILE] [--sim-s 3600] [--realtime]
// Prints one line per simulated minute and a summary; exit code 1 if the growth exceeds 1 %.
// Under the asan preset the same run also checks for sanitizer reports (docs/reliability.md).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "core/pipeline/sim_session.h"
#include "core/util/allocator.h"
#include "core/util/logging.h"

namespace {

double ResidentMiB() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
}

}  // namespace

int main(int argc, char** argv) {
  ag::ConfigureAllocatorForImages();
  std::string scenario_path = std::string(AG_RESOURCE_DIR) + "/scenarios/wave_and_walk.json";
  double sim_s = 3600.0;
  bool realtime = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--scenario") && i + 1 < argc) {
      scenario_path = argv[++i];
    } else if (!std::strcmp(argv[i], "--sim-s") && i + 1 < argc) {
      sim_s = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--realtime")) {
      realtime = true;
    } else {
      std::fprintf(stderr, "usage: soak [--scenario FILE] [--sim-s S] [--realtime]\n");
      return 2;
    }
  }
  ag::Logger::Instance().SetStderrEnabled(false);
  ag::sim::Scenario scenario = ag::sim::LoadScenario(scenario_path);
  scenario.duration_s = sim_s;
  ag::SimRunOptions options;
  options.realtime = realtime;
  ag::SimSession session(scenario, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png",
                         options);
  const auto start = std::chrono::steady_clock::now();
  const auto wall_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  double after_first_minute = 0.0, peak = 0.0, last = 0.0;
  int minute = 0;
  if (realtime) session.StartLive();
  for (;;) {
    if (realtime) {
      while (session.NowSeconds() < 60.0 * (minute + 1) && session.NowSeconds() < sim_s)
        usleep(100000);
    } else {
      session.Advance(60.0);
    }
    ++minute;
    last = ResidentMiB();
    if (minute == 1) after_first_minute = last;
    if (minute > 1) peak = std::max(peak, last);
    std::printf("minute %3d: sim %7.1f s, wall %7.1f s, frames %8llu, rss %7.1f MiB\n", minute,
                session.NowSeconds(), wall_s(), static_cast<unsigned long long>(
                                                   session.GetEngine().Frames()),
                last);
    std::fflush(stdout);
    if (session.NowSeconds() >= sim_s - 1e-6 || session.GetEngine().SourceEnded()) break;
  }
  if (realtime) session.StopLive();
  const double growth = minute > 1 ? 100.0 * (peak - after_first_minute) / after_first_minute : 0;
  std::printf("soak %s (%s): %.0f simulated s in %.0f s, rss %.1f MiB after the first minute, "
              "peak after it %.1f MiB, end %.1f MiB: growth %.2f %% (limit 1 %%)\n",
              scenario.name.c_str(), realtime ? "real time" : "stepped", session.NowSeconds(),
              wall_s(), after_first_minute, peak, last, growth);
  return growth <= 1.0 ? 0 : 1;
}
