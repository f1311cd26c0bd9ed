// The whole window on the real engine: look_at_cup runs with the GUI up and the event loop stays
// responsive; play, pause and step drive the run; the gaze-source switch reopens the scenario with
// gaze from the images; the language menu retranslates the window.
#include <QAction>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QSettings>
#include <QTemporaryDir>

#include "app/gui/main_window.h"
#include "core/pipeline/sim_session.h"
#include "tests/widgets/qtest_support.h"

namespace ag {

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    settings_ = std::make_unique<QSettings>(dir_.filePath("ag.ini"), QSettings::IniFormat);
    languages_ = std::make_unique<LanguageManager>();
    window_ = std::make_unique<MainWindow>(AG_RESOURCE_DIR, languages_.get(), settings_.get());
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() {
    window_.reset();
    languages_.reset();
    settings_.reset();
  }

  void StaysResponsiveWhileTheEngineRuns() {
    window_->Controller()->SetSpeed(2.0);  // 8 simulated seconds in about 4
    window_->OpenScenario(QString(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json", true);
    QTRY_VERIFY_WITH_TIMEOUT(window_->Controller()->CurrentSession() != nullptr, 30000);
    Session* session = window_->Controller()->CurrentSession();
    // Event-loop latency: a 10 ms timer's largest gap while the engine renders and searches.
    QElapsedTimer clock;
    clock.start();
    qint64 last = 0, worst = 0;
    int ticks = 0;
    QTimer probe;
    probe.setInterval(10);
    connect(&probe, &QTimer::timeout, [&] {
      const qint64 now = clock.elapsed();
      worst = std::max(worst, now - last);
      last = now;
      ++ticks;
    });
    probe.start();
    // A plain event loop (QTest::qWait sleeps between its event processing, hiding the latency).
    QEventLoop loop;
    QTimer done;
    connect(&done, &QTimer::timeout, [&] {
      if (session->NowSeconds() >= 8.0 || clock.elapsed() > 60000) loop.quit();
    });
    done.start(50);
    loop.exec();
    probe.stop();
    qInfo("event loop: %d ticks, largest gap %lld ms, %.1f simulated s in %.1f s", ticks, worst,
          session->NowSeconds(), clock.elapsed() / 1000.0);
    QVERIFY(session->NowSeconds() >= 8.0);
    // 250 ms: about what an operator notices as a stall. The GUI thread only converts images,
    // paints and renders the 3-D view (software GL under Xvfb); a GUI that waited on the engine
    // would stall for whole frames of rendering and search, and over a pause for seconds.
    QVERIFY2(worst < 250, qPrintable(QString::number(worst)));
    // The views followed the run: by 8 s the head has tracked the face and waits for, or has
    // seen, a steady gaze (it comes at about 5 s in look_at_cup).
    QVERIFY(window_->Stereo()->Left()->Image().width() == 320);
    QVERIFY(window_->Behaviour()->EventCount() >= 3);
    QVERIFY(window_->Ncc()->TimePoints() > 100);
    QVERIFY(window_->Sigma()->Points() > 100);
    QVERIFY(window_->StateText() != StateDisplayName(BehaviourState::kIdle));
    QVERIFY(window_->Scene()->TrueObjectCount() >= 2);  // the table and the cup
  }

  void SyntheticSnapshotsThroughTheBridgeReachEveryView() {
    std::vector<std::shared_ptr<const Snapshot>> history;
    std::vector<EngineEvent> events;
    SnapshotFeed feed;
    feed.latest = [&] { return history.empty() ? nullptr : history.back(); };
    feed.history = [&] { return history; };
    feed.events = [&] { return events; };
    window_->Bridge()->SetFeed(feed);
    for (int i = 0; i < 40; ++i) {
      auto s = testing::MakeSnapshot(
          i, i / 30.0, i < 20 ? BehaviourState::kTrackHead : BehaviourState::kSearchLine,
          0.3 + 0.01 * i, 6.0 - 0.1 * i, 2.0, i >= 30);
      s->search_line =
          GazeLine::FromPoints(Eigen::Vector3d(0, 0, 1.2), Eigen::Vector3d(0, -0.3, 0.6));
      s->ncc_curve = {{0.3, 0.2}, {0.5, 0.7}, {0.7, 0.4}};
      s->found_points_m = {Eigen::Vector3d(0, -0.2, 0.7)};
      history.push_back(s);
    }
    events = {{0.0, "state:TrackHead", ""},
              {0.66, "state:SearchLine", ""},
              {1.2, "object_found", "d = 0.50 m"}};
    window_->RefreshAll();
    QCOMPARE(window_->StateText(), StateDisplayName(BehaviourState::kSearchLine));
    QCOMPARE(window_->Behaviour()->EventCount(), 3);
    QCOMPARE(window_->Ncc()->TimePoints(), 40);
    QCOMPARE(window_->Ncc()->Maximum()->x(), 0.5);
    QCOMPARE(window_->Sigma()->SteadyPoints(), 10);
    QCOMPARE(window_->Scene()->CandidateCount(), 3);
    QCOMPARE(window_->Scene()->FoundCount(), 1);
    QVERIFY(window_->Stereo()->Caption().contains("39"));
    QCOMPARE(static_cast<int>(window_->Stereo()->Left()->Overlay().candidates_px.size()), 3);
  }

  void PauseHoldsAndStepAdvancesOneFrame() {
    window_->Controller()->SetSpeed(1.0);
    window_->OpenScenario(QString(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json", true);
    QTRY_VERIFY_WITH_TIMEOUT(window_->Controller()->CurrentSession() != nullptr, 30000);
    Engine& engine = window_->Controller()->CurrentSession()->GetEngine();
    QTRY_VERIFY_WITH_TIMEOUT(engine.Frames() >= 5, 20000);
    window_->Controller()->Pause();
    QTRY_COMPARE_WITH_TIMEOUT(*window_->Controller()->Mode(), SessionRunner::Mode::kPaused, 5000);
    QTest::qWait(100);  // a frame in flight when pausing finishes
    const auto frames = engine.Frames();
    QTest::qWait(300);
    QCOMPARE(engine.Frames(), frames);
    window_->Controller()->Step();
    QTRY_COMPARE_WITH_TIMEOUT(engine.Frames(), frames + 1, 5000);
    window_->Controller()->Stop();  // stop the motors: manual control holds the head
    QVERIFY(engine.Manual());
    QTRY_VERIFY(window_->Motors()->JogEnabled());
  }

  void TheGazeSourceSwitchReopensTheScenario() {
    // Run > Gaze from the images: the loaded scenario is reopened with gaze from the face tracker
    // (the report's gaze_source says which), and back.
    auto source_of_current = [this]() -> std::string {
      auto* sim = dynamic_cast<SimSession*>(window_->Controller()->CurrentSession());
      return sim ? sim->Report().gaze_source : std::string();
    };
    window_->OpenScenario(QString(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json", false);
    QTRY_COMPARE_WITH_TIMEOUT(source_of_current(), std::string("simulated"), 30000);
    QVERIFY(!window_->VisionGazeAction()->isChecked());
    window_->VisionGazeAction()->trigger();
    QCOMPARE(window_->Controller()->GazeSource(), std::string("vision"));
    QTRY_COMPARE_WITH_TIMEOUT(source_of_current(), std::string("vision"), 30000);
    window_->VisionGazeAction()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(source_of_current(), std::string("simulated"), 30000);
  }

  void TheLanguageMenuRetranslatesTheWindow() {
    auto dock_title = [this] {
      return window_->findChild<QDockWidget*>("behaviour_dock")->windowTitle();
    };
    QCOMPARE(dock_title(), QString("Behaviour"));
    QVERIFY(languages_->SetLanguage("de"));
    QTRY_COMPARE(dock_title(), QString("Verhalten"));
    QCOMPARE(window_->StateText(), QString("Ruhezustand"));
    QVERIFY(languages_->SetLanguage("sv"));
    QTRY_COMPARE(dock_title(), QString("Beteende"));
    QVERIFY(languages_->SetLanguage("ja"));
    QTRY_COMPARE(dock_title(), QString::fromUtf8("行動"));
    QVERIFY(!languages_->SetLanguage("xx"));
    QCOMPARE(languages_->Language(), QString("ja"));
    QVERIFY(languages_->SetLanguage("en"));
    QTRY_COMPARE(dock_title(), QString("Behaviour"));
  }

 private:
  QTemporaryDir dir_;
  std::unique_ptr<QSettings> settings_;
  std::unique_ptr<LanguageManager> languages_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace ag

AG_QTEST_MAIN(ag::MainWindowTest)
#include "main_window_test.moc"
