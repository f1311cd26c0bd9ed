// The operator GUI's event-loop latency while the engine runs look_at_cup at 2x (the
// measurement the widget test once bounded by wall clock; tests now check by events that the GUI
// never waits on the engine). A 10 ms timer's gaps are measured twice in one run: with the window
// idle (the baseline: what the event loop and the X server give anyway) and with the engine
// rendering, tracking and searching. Prints p50 / p95 / max of each and the ratios.
//   xvfb-run -a -s "-screen 0 1600x1000x24" ./build/bench/gui_latency [SIM_SECONDS]
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "app/gui/main_window.h"
#include "core/pipeline/session.h"
#include "core/util/allocator.h"
#include "core/util/logging.h"
#include "widgets/language.h"

namespace {

struct Gaps {
  std::vector<double> ms;
  double Quantile(double q) const {
    if (ms.empty()) return 0.0;
    std::vector<double> s = ms;
    std::sort(s.begin(), s.end());
    return s[static_cast<std::size_t>(q * (s.size() - 1))];
  }
};

// Runs the event loop until done() and returns the 10 ms timer's gaps.
template <typename Done>
Gaps Measure(Done done) {
  Gaps gaps;
  QElapsedTimer clock;
  clock.start();
  qint64 last = 0;
  QTimer probe;
  probe.setInterval(10);
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const qint64 now = clock.nsecsElapsed();
    if (last > 0) gaps.ms.push_back((now - last) / 1e6);
    last = now;
  });
  QEventLoop loop;
  QTimer check;
  QObject::connect(&check, &QTimer::timeout, [&] {
    if (done(clock.elapsed())) loop.quit();
  });
  probe.start();
  check.start(50);
  loop.exec();
  return gaps;
}

}  // namespace

int main(int argc, char** argv) {
  ag::ConfigureAllocatorForImages();
  QApplication app(argc, argv);
  const double sim_s = argc > 1 ? std::atof(argv[1]) : 8.0;
  ag::Logger::Instance().SetStderrEnabled(false);
  QTemporaryDir dir;
  QSettings settings(dir.filePath("ag.ini"), QSettings::IniFormat);
  ag::LanguageManager languages;
  ag::MainWindow window(AG_RESOURCE_DIR, &languages, &settings);
  window.show();
  const Gaps idle = Measure([](qint64 ms) { return ms > 3000; });
  window.Controller()->SetSpeed(2.0);
  window.OpenScenario(QString(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json", true);
  Measure([&](qint64) { return window.Controller()->CurrentSession() != nullptr; });
  ag::Session* session = window.Controller()->CurrentSession();
  QElapsedTimer wall;
  wall.start();
  const Gaps busy = Measure([&](qint64 ms) { return session->NowSeconds() >= sim_s || ms > 600000; });
  std::printf("gui_latency: 10 ms timer gaps, %zu idle / %zu running (%.1f simulated s in %.1f s)\n",
              idle.ms.size(), busy.ms.size(), session->NowSeconds(), wall.elapsed() / 1000.0);
  std::printf("%-22s %8s %8s %8s\n", "", "p50 ms", "p95 ms", "max ms");
  std::printf("%-22s %8.1f %8.1f %8.1f\n", "idle (baseline)", idle.Quantile(0.5),
              idle.Quantile(0.95), idle.Quantile(1.0));
  std::printf("%-22s %8.1f %8.1f %8.1f\n", "engine running at 2x", busy.Quantile(0.5),
              busy.Quantile(0.95), busy.Quantile(1.0));
  std::printf("%-22s %8.2f %8.2f %8.2f\n", "ratio", busy.Quantile(0.5) / idle.Quantile(0.5),
              busy.Quantile(0.95) / idle.Quantile(0.95), busy.Quantile(1.0) / idle.Quantile(1.0));
  return 0;
}
