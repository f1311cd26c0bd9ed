// The whole window on the real engine: look_at_cup runs with the GUI up and the GUI never waits on
// the engine; play, pause and step drive the run; the gaze-source switch reopens the scenario with
// gaze from the images; the engine's camera and kinematics files (File menu, the wizard's Apply)
// restart the scenario on them and show in the status bar, a bad one changes nothing; the language
// menu retranslates the window.
#include <QAction>
#include <QDockWidget>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <tuple>

#include "app/gui/main_window.h"
#include "core/geometry/camera_io.h"
#include "core/geometry/kinematics_io.h"
#include "core/pipeline/sim_session.h"
#include "tests/widgets/qtest_support.h"

namespace ag {

// Holds a session's Advance once `frames` frames have run, until Open().
class Gate {
 public:
  void WaitIfClosed() {
    std::unique_lock<std::mutex> lock(mutex_);
    held_ = true;
    opened_.wait(lock, [this] { return open_; });
    held_ = false;
  }
  void Open() {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = true;
    opened_.notify_all();
  }
  bool Held() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return held_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable opened_;
  bool open_ = false, held_ = false;
};

class GatedSession : public Session {
 public:
  GatedSession(std::unique_ptr<SimSession> inner, std::shared_ptr<Gate> gate, int frames)
      : inner_(std::move(inner)), gate_(std::move(gate)), frames_(frames) {}
  ~GatedSession() override { gate_->Open(); }
  Engine& GetEngine() override { return inner_->GetEngine(); }
  std::string Describe() const override { return "gated " + inner_->Describe(); }
  bool Stepped() const override { return true; }
  bool Advance(double dt_s) override {
    if (static_cast<int>(inner_->GetEngine().Frames()) >= frames_) gate_->WaitIfClosed();
    return inner_->Advance(dt_s);
  }
  double NowSeconds() const override { return inner_->NowSeconds(); }
  double DurationSeconds() const override { return inner_->DurationSeconds(); }
  double FrameRateHz() const override { return inner_->FrameRateHz(); }
  const HeadKinematics& Kinematics() const override { return inner_->Kinematics(); }
  const StereoZoomCamera& Cameras() const override { return inner_->Cameras(); }
  JointState HomeJoints() const override { return inner_->HomeJoints(); }
  const sim::World* GroundTruth() const override { return inner_->GroundTruth(); }

 private:
  std::unique_ptr<SimSession> inner_;
  std::shared_ptr<Gate> gate_;
  int frames_;
};

// Accepts the next message box as soon as it is shown (polled on the event loop) and keeps its
// text.
class MessageBoxCatcher : public QObject {
  Q_OBJECT

 public:
  MessageBoxCatcher() {
    connect(&timer_, &QTimer::timeout, this, [this] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
        text_ = box->text();
        box->accept();
        timer_.stop();
      }
    });
    timer_.start(10);
  }
  QString Text() const { return text_; }

 private:
  QTimer timer_;
  QString text_;
};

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

  void TheGuiNeverWaitsOnTheEngine() {
    // The engine is held inside a frame (a gate in the session's Advance) while the GUI works:
    // its timers fire, the operator's controls answer and the views show the snapshots already
    // published. A GUI that waited on the engine anywhere would stop here until the gate opens.
    // Checked by events and their order, not by time (the event-loop latency is measured in
    // bench/gui_latency).
    auto gate = std::make_shared<Gate>();
    const sim::Scenario scenario =
        sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json");
    window_->Controller()->SetSpeed(0.0);
    window_->Controller()->Open("gated look_at_cup", [scenario, gate] {
      return std::make_unique<GatedSession>(
          std::make_unique<SimSession>(scenario, std::string(AG_RESOURCE_DIR) +
                                                     "/faces/astronaut.png",
                                       SimRunOptions()),
          gate, 240);  // 8 s of frames, then held
    });
    QTRY_VERIFY_WITH_TIMEOUT(window_->Controller()->CurrentSession() != nullptr, 60000);
    window_->Controller()->Play();
    QTRY_VERIFY_WITH_TIMEOUT(gate->Held(), 120000);  // the engine is now inside a frame
    Session* session = window_->Controller()->CurrentSession();
    const double held_at_s = session->NowSeconds();
    int ticks = 0;
    QTimer probe;
    connect(&probe, &QTimer::timeout, [&] { ++ticks; });
    probe.start(5);
    QTRY_VERIFY_WITH_TIMEOUT(ticks >= 20, 60000);
    // The controls answer while the engine is held: pause, speed, the language menu.
    window_->Controller()->Pause();
    window_->Controller()->SetSpeed(1.0);
    QVERIFY(languages_->SetLanguage("de"));
    QVERIFY(languages_->SetLanguage("en"));
    window_->RefreshAll();
    QCoreApplication::processEvents();
    QVERIFY(gate->Held());  // all of that happened with the engine inside its frame
    QCOMPARE(session->NowSeconds(), held_at_s);
    // The views followed the run up to the gate: by 8 s the head has tracked the face and waits
    // for, or has seen, a steady gaze (it comes at about 5 s in look_at_cup).
    QVERIFY(window_->Stereo()->Left()->Image().width() == 320);
    QVERIFY(window_->Behaviour()->EventCount() >= 3);
    QVERIFY(window_->Ncc()->TimePoints() > 100);
    QVERIFY(window_->Sigma()->Points() > 100);
    QVERIFY(window_->StateText() != StateDisplayName(BehaviourState::kIdle));
    QVERIFY(window_->Scene()->TrueObjectCount() >= 2);  // the table and the cup
    // Released, the frame in flight completes and the run stays paused.
    gate->Open();
    QTRY_VERIFY_WITH_TIMEOUT(window_->Controller()->Idle(), 60000);
    QCOMPARE(*window_->Controller()->Mode(), SessionRunner::Mode::kPaused);
    QVERIFY(session->NowSeconds() > held_at_s);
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
    QTRY_VERIFY_WITH_TIMEOUT(engine.Frames() >= 5, 60000);
    window_->Controller()->Pause();
    QTRY_VERIFY_WITH_TIMEOUT(window_->Controller()->Idle(), 30000);  // a frame in flight finishes
    const auto frames = engine.Frames();
    QTest::qWait(300);  // nothing runs while paused, however long
    QCOMPARE(engine.Frames(), frames);
    window_->Controller()->Step();
    QTRY_COMPARE_WITH_TIMEOUT(engine.Frames(), frames + 1, 30000);
    window_->Controller()->Stop();  // stop the motors: manual control holds the head
    QVERIFY(engine.Manual());
    QTRY_VERIFY(window_->Motors()->JogEnabled());
  }

  void RecordStepsAndReplaysScored() {
    // Run > Record on a paused scenario: three single steps recorded, then the recording opened
    // again as a replay, scored against the scenario it was made from.
    window_->OpenScenario(QString(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json", false);
    QTRY_VERIFY_WITH_TIMEOUT(window_->Controller()->CurrentSession() != nullptr, 30000);
    Engine& engine = window_->Controller()->CurrentSession()->GetEngine();
    QTRY_VERIFY_WITH_TIMEOUT(window_->Controller()->Idle(), 30000);
    QVERIFY(window_->RecordAction()->isEnabled());
    const QString dir = dir_.filePath("gui_recording");
    QVERIFY(window_->StartRecording(dir));
    QVERIFY(window_->RecordAction()->isChecked());
    const auto frames = engine.Frames();
    for (int i = 1; i <= 3; ++i) {
      window_->Controller()->Step();
      QTRY_COMPARE_WITH_TIMEOUT(engine.Frames(), frames + i, 30000);
      QTRY_VERIFY_WITH_TIMEOUT(window_->Controller()->Idle(), 30000);
    }
    QCOMPARE(window_->Controller()->StopRecording(), std::uint64_t{3});
    QVERIFY(!window_->RecordAction()->isChecked());
    QVERIFY(QFileInfo::exists(dir + "/scenario.json"));
    QVERIFY(!window_->StartRecording(dir, false));  // a recording is never replaced unasked
    window_->OpenRecording(dir, false);
    QTRY_VERIFY_WITH_TIMEOUT(window_->Controller()->CurrentSession() != nullptr &&
                                 !window_->Controller()->Loading(),
                             30000);
    Session* replay = window_->Controller()->CurrentSession();
    QVERIFY(replay->GroundTruth() != nullptr);  // the truth came with the recording
    while (replay->Advance(0.1)) {
    }
    QCOMPARE(replay->GetEngine().Frames(), std::uint64_t{3});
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

  void TheRos2SwitchPutsTheBridgeOnTheScenario() {
    // Run > Publish on ROS 2: the scenario reopens with the bridge on its engine (loopback only,
    // this test's own domain), the status bar says so, the settings keep it; and off again.
    SessionController* controller = window_->Controller();
    ros2::Ros2Options options;
    options.loopback = true;
    options.domain_id = 93;
    window_->SetRos2(options);
    window_->OpenScenario(QString(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json", false);
    QTRY_VERIFY_WITH_TIMEOUT(controller->CurrentSession() && !controller->Loading(), 30000);
    QVERIFY(!controller->Ros2Ok());
    QVERIFY(window_->Ros2StatusText().isEmpty());
    QSignalSpy ros2(controller, &SessionController::ros2Changed);
    window_->Ros2Action()->trigger();
    QVERIFY(ros2.wait(30000));
    QVERIFY(ros2.takeFirst().at(1).toBool());
    QVERIFY(controller->Ros2Ok());
    QCOMPARE(window_->Ros2StatusText(), QString("ROS 2: domain 93"));
    QVERIFY(controller->Ros2Status().contains("loopback only"));
    QVERIFY(settings_->value("ros2/enabled").toBool());
    window_->Ros2Action()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(controller->CurrentSession() && !controller->Loading(), 30000);
    QVERIFY(!controller->Ros2Ok());
    QVERIFY(window_->Ros2StatusText().isEmpty());
    QVERIFY(!settings_->value("ros2/enabled").toBool());
  }

  void ChoosingEngineFilesRestartsTheScenarioOnThem() {
    // File > Engine camera file... and Head kinematics file...: each restarts the scenario with
    // the engine on the file's model while the simulator keeps the scenario's truth; the status
    // bar names the files; Use the scenario's own camera and head goes back.
    SessionController* controller = window_->Controller();
    window_->OpenScenario(QString(AG_RESOURCE_DIR) + "/scenarios/look_at_cup_offset_head.json",
                          false);
    QTRY_VERIFY_WITH_TIMEOUT(controller->CurrentSession() && !controller->Loading(), 30000);
    QCOMPARE(window_->CalibrationStatusText(),
             QString::fromUtf8("camera: scenario · kinematics: scenario"));
    auto sim = [&] { return dynamic_cast<SimSession*>(controller->CurrentSession()); };
    QVERIFY(sim());
    const ZoomCameraModel true_camera = sim()->TrueCamera();
    const HeadGeometry true_geometry = sim()->TrueKinematics().Geometry();
    ZoomCameraModel camera = true_camera;
    camera.zoom_centre_x += 1.5;
    camera.fx_slope_px *= 1.01;
    const QString camera_path = dir_.filePath("engine_camera.yml");
    WriteZoomCameraYaml(camera_path.toStdString(), camera);
    HeadGeometry geometry = true_geometry;
    geometry.baseline_m += 0.002;
    const QString kinematics_path = dir_.filePath("engine_head.yml");
    WriteHeadGeometryYaml(kinematics_path.toStdString(), geometry);

    QSignalSpy closing(controller, &SessionController::sessionClosing);
    QSignalSpy opened(controller, &SessionController::sessionOpened);
    QVERIFY(window_->ChooseEngineCamera(camera_path));
    // Ordered: the status bar at once, then the old session closes and the new one opens.
    QVERIFY(window_->CalibrationStatusText().contains("camera: " + camera_path));
    QCOMPARE(closing.count(), 1);
    QVERIFY(opened.wait(30000));
    QCOMPARE(sim()->Camera().zoom_centre_x, camera.zoom_centre_x);
    QCOMPARE(sim()->Camera().fx_slope_px, camera.fx_slope_px);
    QCOMPARE(sim()->TrueCamera().zoom_centre_x, true_camera.zoom_centre_x);  // the truth stays
    QCOMPARE(sim()->Kinematics().Geometry().baseline_m, true_geometry.baseline_m);
    QCOMPARE(sim()->Report().engine_camera, camera_path.toStdString());

    QVERIFY(window_->ChooseEngineKinematics(kinematics_path));
    QVERIFY(opened.wait(30000));
    QCOMPARE(opened.count(), 2);
    QCOMPARE(sim()->Kinematics().Geometry().baseline_m, geometry.baseline_m);
    QCOMPARE(sim()->TrueKinematics().Geometry().baseline_m, true_geometry.baseline_m);
    QCOMPARE(sim()->Camera().zoom_centre_x, camera.zoom_centre_x);  // the camera file stays
    QCOMPARE(window_->CalibrationStatusText(),
             QString::fromUtf8("camera: %1 · kinematics: %2").arg(camera_path, kinematics_path));

    // The calibration wizard's Apply, unsaved (the wizard's own test applies a saved one).
    camera.zoom_centre_y -= 2.0;
    QVERIFY(window_->ApplyCalibratedCamera(camera, QString()));
    QVERIFY(opened.wait(30000));
    QCOMPARE(sim()->Camera().zoom_centre_y, camera.zoom_centre_y);
    QVERIFY(window_->AppliedCamera().has_value());
    QVERIFY2(window_->CalibrationStatusText().startsWith("camera: calibration wizard (unsaved) · "),
             qPrintable(window_->CalibrationStatusText()));

    window_->ScenarioCalibrationAction()->trigger();
    QVERIFY(opened.wait(30000));
    QCOMPARE(sim()->Camera().zoom_centre_y, true_camera.zoom_centre_y);
    QCOMPARE(sim()->Kinematics().Geometry().baseline_m, true_geometry.baseline_m);
    QCOMPARE(window_->CalibrationStatusText(),
             QString::fromUtf8("camera: scenario · kinematics: scenario"));
    QCOMPARE(sim()->Report().engine_camera, std::string("scenario"));
  }

  void ABadEngineFileChangesNothing() {
    // A malformed file, and a valid one of another resolution: a message names the file and what
    // is wrong, and the session open runs on untouched (no reload at all).
    SessionController* controller = window_->Controller();
    window_->OpenScenario(QString(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json", false);
    QTRY_VERIFY_WITH_TIMEOUT(controller->CurrentSession() && !controller->Loading(), 30000);
    Session* session = controller->CurrentSession();
    const QString status = window_->CalibrationStatusText();
    std::string yaml = ZoomCameraToYamlString(session->Camera());
    const std::size_t at = yaml.find("fx_slope_px:");
    QVERIFY(at != std::string::npos);
    yaml.replace(at, yaml.find('\n', at) - at, "fx_slope_px: many");
    const QString bad = dir_.filePath("bad_camera.yml");
    {
      QFile f(bad);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(yaml.c_str());
    }
    ZoomCameraModel large = session->Camera();
    large.width = 640;
    large.height = 480;
    const QString other_size = dir_.filePath("camera_640x480.yml");
    WriteZoomCameraYaml(other_size.toStdString(), large);
    const QString not_kinematics = QString(AG_RESOURCE_DIR) + "/cameras/default_320x240.yml";

    QSignalSpy loading(controller, &SessionController::loadingStarted);
    QSignalSpy closing(controller, &SessionController::sessionClosing);
    for (const auto& [path, kinematics, needle] :
         {std::tuple{bad, false, QString("fx_slope_px")},
          std::tuple{other_size, false, QString("640x480")},
          std::tuple{not_kinematics, true, QString("camera model")}}) {
      MessageBoxCatcher catcher;
      QVERIFY(!(kinematics ? window_->ChooseEngineKinematics(path)
                           : window_->ChooseEngineCamera(path)));
      QVERIFY2(catcher.Text().contains(path) && catcher.Text().contains(needle),
               qPrintable(catcher.Text()));
      QVERIFY(catcher.Text().contains("nothing was changed"));
    }
    QCOMPARE(loading.count(), 0);
    QCOMPARE(closing.count(), 0);
    QCOMPARE(controller->CurrentSession(), session);
    QVERIFY(!controller->Calibration().camera && !controller->Calibration().geometry);
    QCOMPARE(window_->CalibrationStatusText(), status);
    // The session still runs.
    const auto frames = session->GetEngine().Frames();
    controller->Step();
    QTRY_COMPARE_WITH_TIMEOUT(session->GetEngine().Frames(), frames + 1, 30000);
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
