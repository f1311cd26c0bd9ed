#include "app/gui/main_window.h"
#include "widgets/calibration_wizard.h"
#include "widgets/face_model_dialog.h"
#include "widgets/device_dialog.h"

#include <QActionGroup>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>

#include <cmath>

#include "core/pipeline/head_config.h"
#include "core/pipeline/live_calibration_capture.h"
#include "core/pipeline/live_head.h"
#include "core/sim/sim_calibration_capture.h"
#include "core/util/logging.h"

namespace ag {
namespace {

const char kPickScenarioFile[] = "ag:scenario-file";
const char kPickRecording[] = "ag:recording";
const char kPickCameras[] = "ag:cameras";

}  // namespace

MainWindow::MainWindow(const QString& resource_dir, LanguageManager* languages, QSettings* settings)
    : resource_dir_(resource_dir),
      languages_(languages),
      settings_(settings),
      bridge_(this),
      controller_(&bridge_, this) {
  controller_.SetFacePhotoPath((resource_dir + "/faces/astronaut.png").toStdString());
  stereo_ = new StereoView;
  scene_ = new SceneView;
  ncc_ = new NccPlot;
  sigma_ = new SigmaPlot;
  attention_ = new AttentionPlot;
  plots_ = new QTabWidget;
  plots_->addTab(sigma_, QString());
  plots_->addTab(attention_, QString());
  auto* top = new QSplitter(Qt::Horizontal);
  top->addWidget(stereo_);
  top->addWidget(scene_);
  top->setStretchFactor(0, 3);
  top->setStretchFactor(1, 2);
  auto* bottom = new QSplitter(Qt::Horizontal);
  bottom->addWidget(ncc_);
  bottom->addWidget(plots_);
  bottom->setStretchFactor(0, 3);
  bottom->setStretchFactor(1, 2);
  auto* central = new QSplitter(Qt::Vertical);
  central->addWidget(top);
  central->addWidget(bottom);
  central->setStretchFactor(0, 3);
  central->setStretchFactor(1, 2);
  setCentralWidget(central);
  BuildActions();
  BuildToolBar();
  BuildDocks();
  BuildMenus();
  status_label_ = new QLabel;
  statusBar()->addWidget(status_label_, 1);
  calibration_label_ = new QLabel;
  calibration_label_->setObjectName("calibration_status");
  statusBar()->addPermanentWidget(calibration_label_);
  device_label_ = new QLabel;
  device_label_->setObjectName("device_status");
  statusBar()->addPermanentWidget(device_label_);
  ros2_label_ = new QLabel;
  ros2_label_->setObjectName("ros2_status");
  ros2_label_->setVisible(false);
  statusBar()->addPermanentWidget(ros2_label_);
  connect(&device_timer_, &QTimer::timeout, this, [this] { UpdateDeviceStatus(); });
  device_timer_.start(250);
  run_progress_ = new QProgressBar;
  run_progress_->setMaximumWidth(260);
  run_progress_->setVisible(false);
  statusBar()->addPermanentWidget(run_progress_);
  Wire();
  controller_.SetOptions(parameters_->Options());
  sigma_->SetThresholds(parameters_->Options().behaviour.steady);
  attention_->SetThreshold(
      parameters_->Options().behaviour.person.attention.filter.presence_threshold);
  Retranslate();
  UpdateRunActions();
  resize(1500, 950);
}

MainWindow::~MainWindow() {
  scene_->SetWorld(nullptr);
  controller_.Close();
}

void MainWindow::BuildActions() {
  start_ = new QAction(style()->standardIcon(QStyle::SP_MediaPlay), QString(), this);
  pause_ = new QAction(style()->standardIcon(QStyle::SP_MediaPause), QString(), this);
  step_ = new QAction(style()->standardIcon(QStyle::SP_MediaSeekForward), QString(), this);
  stop_ = new QAction(style()->standardIcon(QStyle::SP_MediaStop), QString(), this);
  start_->setShortcut(Qt::Key_F5);
  pause_->setShortcut(Qt::Key_F6);
  step_->setShortcut(Qt::Key_F10);
  stop_->setShortcut(Qt::Key_Escape);
  open_scenario_ = new QAction(this);
  open_scenario_->setShortcut(QKeySequence::Open);
  open_recording_ = new QAction(this);
  open_cameras_ = new QAction(this);
  face_model_ = new QAction(this);
  open_head_ = new QAction(this);
  open_head_->setObjectName("open_head_action");
  devices_ = new QAction(this);
  devices_->setObjectName("devices_action");
  calibrate_ = new QAction(this);
  calibrate_->setObjectName("calibrate_action");
  record_ = new QAction(style()->standardIcon(QStyle::SP_DialogSaveButton), QString(), this);
  record_->setCheckable(true);
  record_->setObjectName("record_action");
  vision_gaze_ = new QAction(this);
  vision_gaze_->setCheckable(true);
  ros2_ = new QAction(this);
  ros2_->setCheckable(true);
  ros2_->setObjectName("ros2_action");
  face_model_->setObjectName("face_model_action");
  quit_ = new QAction(this);
  quit_->setShortcut(QKeySequence::Quit);
  reset_view_ = new QAction(this);
  connect(start_, &QAction::triggered, this, [this] { controller_.Play(); });
  connect(pause_, &QAction::triggered, this, [this] { controller_.Pause(); });
  connect(step_, &QAction::triggered, this, [this] { controller_.Step(); });
  connect(stop_, &QAction::triggered, this, [this] { controller_.Stop(); });
  connect(open_scenario_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open a scenario"), resource_dir_ + "/scenarios", tr("Scenarios (*.json)"));
    if (!path.isEmpty()) OpenScenario(path, false);
  });
  connect(open_recording_, &QAction::triggered, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a recording"));
    if (!dir.isEmpty()) OpenRecording(dir, false);
  });
  connect(open_cameras_, &QAction::triggered, this, [this] { ChooseCameras(); });
  connect(open_head_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a head file"),
                                                      resource_dir_ + "/heads",
                                                      tr("Head files (*.yml *.yaml)"));
    if (!path.isEmpty()) OpenHead(path, false);
  });
  connect(devices_, &QAction::triggered, this, [this] { OpenDeviceDialog(); });
  connect(calibrate_, &QAction::triggered, this, [this] { OpenCalibrationWizard(); });
  connect(record_, &QAction::triggered, this, [this](bool on) {
    if (!on) {
      const std::uint64_t frames = controller_.StopRecording();
      statusBar()->showMessage(
          tr("%n frame(s) recorded into %1", "", static_cast<int>(frames))
              .arg(controller_.RecordingDir()),
          10000);
      return;
    }
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Record into a folder"));
    if (dir.isEmpty() || !StartRecording(dir)) {
      const QSignalBlocker block(record_);
      record_->setChecked(false);
    }
  });
  connect(face_model_, &QAction::triggered, this, [this] { OpenFaceModelDialog(); });
  connect(vision_gaze_, &QAction::toggled, this, [this](bool on) { SetVisionGaze(on); });
  connect(ros2_, &QAction::toggled, this, [this](bool on) {
    ros2::Ros2Options options = controller_.Ros2();
    if (options.enabled == on) return;
    options.enabled = on;
    SetRos2(options);
  });
  connect(quit_, &QAction::triggered, this, &QWidget::close);
  connect(reset_view_, &QAction::triggered, this, [this] {
    scene_->ResetView();
    scene_->Render();
    stereo_->Left()->ResetView();
    stereo_->Right()->ResetView();
  });
  BuildEngineFileActions();
}

void MainWindow::BuildToolBar() {
  QToolBar* bar = addToolBar(QStringLiteral("run"));
  bar->setObjectName("run_toolbar");
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->addActions({start_, pause_, step_, stop_, record_});
  bar->addSeparator();
  source_label_ = new QLabel;
  source_ = new QComboBox;
  source_->setMinimumWidth(200);
  const QStringList files = QDir(resource_dir_ + "/scenarios").entryList({"*.json"}, QDir::Files);
  for (const QString& f : files)
    source_->addItem(QFileInfo(f).completeBaseName(), resource_dir_ + "/scenarios/" + f);
  source_->insertSeparator(source_->count());
  source_->addItem(QString(), kPickScenarioFile);
  source_->addItem(QString(), kPickRecording);
  source_->addItem(QString(), kPickCameras);
  bar->addWidget(source_label_);
  bar->addWidget(source_);
  speed_label_ = new QLabel;
  speed_ = new QComboBox;
  for (double s : {0.25, 0.5, 1.0, 2.0, 4.0}) speed_->addItem(QString("%1x").arg(s), s);
  speed_->addItem(QString(), 0.0);
  speed_->setCurrentIndex(2);
  bar->addSeparator();
  bar->addWidget(speed_label_);
  bar->addWidget(speed_);
  bar->addSeparator();
  state_label_ = new QLabel;
  QFont f = state_label_->font();
  f.setBold(true);
  f.setPointSizeF(f.pointSizeF() * 1.3);
  state_label_->setFont(f);
  state_label_->setMinimumWidth(260);
  bar->addWidget(state_label_);
  connect(source_, QOverload<int>::of(&QComboBox::activated), this, &MainWindow::SourceChosen);
  connect(speed_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          [this](int i) { controller_.SetSpeed(speed_->itemData(i).toDouble()); });
}

void MainWindow::BuildDocks() {
  behaviour_ = new BehaviourPanel;
  motors_ = new MotorPanel;
  parameters_ = new ParameterPanel(settings_);
  log_ = new LogPanel;
  auto dock = [this](QWidget* w, const char* name) {
    auto* d = new QDockWidget(this);
    d->setObjectName(name);
    d->setWidget(w);
    addDockWidget(Qt::RightDockWidgetArea, d);
    return d;
  };
  behaviour_dock_ = dock(behaviour_, "behaviour_dock");
  motors_dock_ = dock(motors_, "motors_dock");
  parameters_dock_ = dock(parameters_, "parameters_dock");
  log_dock_ = dock(log_, "log_dock");
  tabifyDockWidget(behaviour_dock_, parameters_dock_);
  tabifyDockWidget(parameters_dock_, log_dock_);
  behaviour_dock_->raise();
}

void MainWindow::BuildMenus() {
  file_menu_ = menuBar()->addMenu(QString());
  file_menu_->addActions({open_scenario_, open_recording_, open_cameras_, open_head_});
  file_menu_->addSeparator();
  file_menu_->addActions({engine_camera_, engine_kinematics_, scenario_calibration_});
  file_menu_->addSeparator();
  file_menu_->addAction(devices_);
  file_menu_->addAction(calibrate_);
  file_menu_->addSeparator();
  file_menu_->addAction(face_model_);
  file_menu_->addSeparator();
  file_menu_->addAction(quit_);
  run_menu_ = menuBar()->addMenu(QString());
  run_menu_->addActions({start_, pause_, step_, stop_});
  run_menu_->addAction(record_);
  run_menu_->addSeparator();
  run_menu_->addAction(vision_gaze_);
  run_menu_->addAction(ros2_);
  view_menu_ = menuBar()->addMenu(QString());
  view_menu_->addAction(reset_view_);
  view_menu_->addSeparator();
  for (QDockWidget* d : {behaviour_dock_, motors_dock_, parameters_dock_, log_dock_})
    view_menu_->addAction(d->toggleViewAction());
  language_menu_ = menuBar()->addMenu(QString());
  auto* group = new QActionGroup(this);
  for (const QString& code : LanguageManager::Codes()) {
    QAction* a = language_menu_->addAction(LanguageManager::NativeName(code));
    a->setCheckable(true);
    a->setChecked(code == languages_->Language());
    a->setData(code);
    group->addAction(a);
    language_actions_.push_back(a);
    connect(a, &QAction::triggered, this, [this, code] {
      languages_->SetLanguage(code);
      if (settings_) settings_->setValue("language", code);
    });
  }
}

void MainWindow::Wire() {
  connect(
      &bridge_, &CoreBridge::snapshotChanged, this,
      [this](const std::shared_ptr<const Snapshot>& s) {
        stereo_->ShowSnapshot(s);
        scene_->ShowSnapshot(s);
        motors_->ShowJoints(s->joints, s->zoom);
        behaviour_->ShowFace(s->face, s->t_s);
        const Session* session = controller_.CurrentSession();
        if (session && session->Stepped() && std::isfinite(session->DurationSeconds())) {
          run_progress_->setVisible(true);
          run_progress_->setRange(0, static_cast<int>(session->DurationSeconds() * 10));
          run_progress_->setValue(static_cast<int>(s->t_s * 10));
          run_progress_->setFormat(
              tr("%1 of %2 s").arg(s->t_s, 0, 'f', 1).arg(session->DurationSeconds(), 0, 'f', 1));
        }
      });
  connect(&bridge_, &CoreBridge::historyChanged, this, [this] {
    ncc_->ShowChart(bridge_.Chart(), bridge_.Latest());
    sigma_->ShowChart(bridge_.Chart());
    attention_->ShowChart(bridge_.Chart());
  });
  connect(&bridge_, &CoreBridge::eventLogged, behaviour_, &BehaviourPanel::AddEvent);
  connect(&bridge_, &CoreBridge::stateChanged, this, [this](BehaviourState state) {
    behaviour_->SetState(state);
    state_label_->setText(StateDisplayName(state));
  });
  connect(&bridge_, &CoreBridge::logMessage, log_, &LogPanel::Append);
  connect(&bridge_, &CoreBridge::reset, this, [this] {
    behaviour_->Clear();
    ncc_->Clear();
    sigma_->Clear();
    attention_->Clear();
    stereo_->Clear();
  });
  connect(&controller_, &SessionController::loadingStarted, this, [this](const QString& what) {
    loading_what_ = what;
    if (!progress_) {
      progress_ = new QProgressDialog(this);
      progress_->setRange(0, 0);  // busy: a load has no measurable steps
      progress_->setCancelButton(nullptr);
      progress_->setMinimumDuration(300);
    }
    progress_->setLabelText(tr("Loading %1 ...").arg(what));
    progress_->show();
    UpdateRunActions();
  });
  connect(
      &controller_, &SessionController::ros2Changed, this, [this](const QString& status, bool ok) {
        ros2_label_->setText(ok ? tr("ROS 2: domain %1").arg(controller_.Ros2().domain_id)
                                : tr("ROS 2 off: %1").arg(status));
        ros2_label_->setToolTip(status);
        ros2_label_->setStyleSheet(ok ? QString() : QStringLiteral("QLabel { color: #c62828; }"));
        ros2_label_->setVisible(true);
      });
  connect(&controller_, &SessionController::sessionOpened, this, [this](Session* session) {
    if (progress_) progress_->hide();
    scene_->SetWorld(session->GroundTruth());
    scene_->SetGeometry(session->Kinematics(), session->Camera());
    stereo_->SetGeometry(session->Kinematics(), session->Cameras(),
                         parameters_->Options().behaviour.zdf);
    motors_->SetEnabledForRun(true);
    status_label_->setText(QString::fromStdString(session->Describe()));
    UpdateCalibrationStatus();
    if (play_when_loaded_) controller_.Play();
    play_when_loaded_ = false;
    UpdateRunActions();
  });
  connect(&controller_, &SessionController::openFailed, this, [this](const QString& message) {
    if (progress_) progress_->hide();
    UpdateRunActions();
    QMessageBox::warning(this, tr("Cannot open"),
                         tr("%1 could not be opened:\n%2").arg(loading_what_, message));
  });
  connect(&controller_, &SessionController::sessionClosing, this, [this] {
    ros2_label_->setVisible(false);  // the next session's bridge says its own
    run_progress_->setVisible(false);
    scene_->SetWorld(nullptr);
    motors_->SetEnabledForRun(false);
  });
  connect(&controller_, &SessionController::modeChanged, this, [this] { UpdateRunActions(); });
  connect(&controller_, &SessionController::runFailed, this, [this](const QString& message) {
    QMessageBox::critical(
        this, tr("Run stopped"),
        tr("The run stopped with an error; the motors were stopped.\n%1").arg(message));
  });
  connect(&controller_, &SessionController::manualChanged, motors_, &MotorPanel::SetManual);
  connect(motors_, &MotorPanel::manualRequested, &controller_, &SessionController::SetManual);
  connect(motors_, &MotorPanel::jogRequested, &controller_, &SessionController::Jog);
  connect(motors_, &MotorPanel::homeRequested, &controller_, &SessionController::Home);
  connect(motors_, &MotorPanel::stopRequested, &controller_, &SessionController::Stop);
  connect(motors_, &MotorPanel::torqueRequested, &controller_, &SessionController::SetTorque);
  connect(&controller_, &SessionController::torqueChanged, motors_, &MotorPanel::SetTorque);
  connect(&controller_, &SessionController::recordingChanged, this, [this](bool on) {
    const QSignalBlocker block(record_);
    record_->setChecked(on);
  });
  connect(motors_, &MotorPanel::reconnectRequested, this, [this] {
    controller_.ReconnectMotors();
    UpdateDeviceStatus();
  });
  connect(parameters_, &ParameterPanel::optionsApplied, this, [this](const EngineOptions& o) {
    controller_.SetOptions(o);
    sigma_->SetThresholds(o.behaviour.steady);
    attention_->SetThreshold(o.behaviour.person.attention.filter.presence_threshold);
  });
}

void MainWindow::OpenScenario(const QString& path, bool play) {
  play_when_loaded_ = play;
  const int index = source_->findData(QFileInfo(path).absoluteFilePath());
  if (index >= 0) source_->setCurrentIndex(index);
  controller_.OpenScenario(path);
}

void MainWindow::OpenHead(const QString& path, bool play) {
  play_when_loaded_ = play;
  head_ports_.clear();
  head_camera_file_.clear();
  head_right_camera_file_.clear();
  head_kinematics_file_.clear();
  try {  // the ports for the device dialog and the files for the status bar; the session's own
         // load reports any error
    const HeadConfig head = LoadHeadConfig(path.toStdString());
    for (const std::string& p : {head.motors.port, head.zoom.port})
      if (!p.empty() && p != "emulated") head_ports_ << QString::fromStdString(p);
    head_camera_file_ = QString::fromStdString(head.camera_calibration);
    head_right_camera_file_ = QString::fromStdString(head.right_camera_calibration);
    head_kinematics_file_ = QString::fromStdString(head.kinematics_calibration);
  } catch (const std::exception&) {
  }
  controller_.OpenHead(path);
}

void MainWindow::OpenDeviceDialog() {
  if (controller_.CurrentSession())
    AG_LOG(INFO) << "device dialog: a session is open; its ports are busy until it is closed";
  DeviceDialog dialog(head_ports_, this);
  dialog.exec();
}

void MainWindow::OpenCalibrationWizard() {
  if (LiveSession() && !controller_.HeadPath().isEmpty()) {
    CalibrateLiveHead();
    return;
  }
  // Otherwise the simulated head of the calibration scenario.
  const QString path = resource_dir_ + "/scenarios/calibration.json";
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::SimCalibrationCapture> capture;
  try {
    world = std::make_unique<sim::World>(sim::LoadScenario(path.toStdString()),
                                         (resource_dir_ + "/faces/astronaut.png").toStdString());
    if (!world->GetScenario().calibration_board)
      throw std::runtime_error(path.toStdString() + ": no calibration_board");
    capture = std::make_unique<sim::SimCalibrationCapture>(
        *world, sim::InitialJoints(*world, sim::ScenarioKinematics(world->GetScenario())));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Calibrate cameras"),
                         tr("The calibration scenario could not be opened:\n%1").arg(e.what()));
    return;
  }
  CalibrationWizardOptions options;
  options.board = QString::fromStdString(world->GetScenario().calibration_board->board);
  options.source = tr("the simulated head (%1)").arg(QFileInfo(path).fileName());
  options.automatic = true;  // the simulator's board moves itself
  options.can_move = true;
  QStringList moves;
  for (int s : world->GetScenario().calibration_board->kinematic_stations) moves << QString::number(s);
  options.move_stations = moves.isEmpty() ? QStringLiteral("none") : moves.join(", ");
  CalibrationWizard wizard(*capture, options, this);
  FollowWizard(&wizard);
  wizard.exec();
}

void MainWindow::CalibrateLiveHead() {
  // The head's devices serve one owner at a time: the session closes, the wizard opens them
  // itself (no engine: only the wizard moves the head), and the head's session opens again after.
  const QString head_path = controller_.HeadPath();
  const bool was_playing = controller_.Mode() && *controller_.Mode() == SessionRunner::Mode::kPlaying;
  controller_.Close();
  std::unique_ptr<LiveCalibrationHead> head;
  std::unique_ptr<LiveCalibrationCapture> capture;
  QString name;
  try {
    const LiveHeadPlan plan = PlanLiveHead(head_path.toStdString(), "none");
    name = QString::fromStdString(plan.head.name);
    head = std::make_unique<LiveCalibrationHead>(
        plan.cameras, plan.devices, HeadKinematics(plan.kinematics.value_or(HeadGeometry::Default())),
        10.0);
    LiveCaptureOptions options;
    options.stations = 12;  // the board page's "all"; the operator may choose fewer
    // The wizard waits for the operator itself (Next station).
    capture = std::make_unique<LiveCalibrationCapture>(&head->Cameras(), &head->GetClock(),
                                                       head->Motors(), head->Zoom(), BoardPlacer(),
                                                       options, head->LiveCameras());
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Calibrate cameras"),
                         tr("The head could not be opened for calibration:\n%1").arg(e.what()));
    OpenHead(head_path, was_playing);
    return;
  }
  CalibrationWizardOptions options;
  options.source = tr("the live head %1 (%2)").arg(name, QString::fromStdString(head->Describe()));
  options.automatic = false;  // the operator moves the board
  options.can_apply = false;  // the head's files are named in its head file
  options.can_move = head->Motors() != nullptr;
  if (!head->Zoom()) {
    options.zooms = QStringLiteral("1");  // a fixed lens
    options.zoom_max = 1.0;
  } else {
    options.zoom_max = 10.0;  // the lens range LiveCalibrationHead opened the driver with
  }
  options.move_stations = QStringLiteral("0, 1, 2");  // three placements of the board
  {
    CalibrationWizard wizard(*capture, options, this);
    wizard.exec();
  }
  capture.reset();
  head.reset();  // the devices are free again
  OpenHead(head_path, was_playing);
}

QString MainWindow::DeviceStatusText() const { return device_label_->text(); }

bool MainWindow::StartRecording(const QString& dir, bool ask_overwrite) {
  bool overwrite = false;
  if (RecordingWriter::HoldsRecording(dir.toStdString())) {
    if (!ask_overwrite) return false;
    overwrite = QMessageBox::question(this, tr("Record"),
                                      tr("%1 already holds a recording. Replace it?").arg(dir)) ==
                QMessageBox::Yes;
    if (!overwrite) return false;
  }
  const QString error = controller_.StartRecording(dir, overwrite);
  if (!error.isEmpty()) {
    QMessageBox::warning(this, tr("Record"), tr("Cannot record into %1:\n%2").arg(dir, error));
    return false;
  }
  return true;
}

void MainWindow::UpdateDeviceStatus() {
  const Session* session = controller_.CurrentSession();
  if (!session) {
    device_label_->clear();
    motors_->ShowMotorStatus(QString(), true);
    return;
  }
  QStringList parts, details;
  bool all_ok = true;
  for (const DeviceState& d : session->Devices()) {
    const QString role = d.role == "motors"  ? tr("motors")
                         : d.role == "zoom"  ? tr("zoom")
                                             : tr("cameras");
    const QString state = d.ok() ? tr("ok") : QString::fromStdString(d.status);
    parts << QStringLiteral("%1 %2").arg(role, state);
    details << QStringLiteral("%1: %2 — %3").arg(role, QString::fromStdString(d.name), state);
    all_ok &= d.ok();
    if (d.role == "motors")
      motors_->ShowMotorStatus(d.ok() ? QString() : QString::fromStdString(d.status), d.ok());
  }
  device_label_->setText(parts.join(QStringLiteral(" · ")));
  device_label_->setToolTip(details.join('\n'));
  device_label_->setStyleSheet(all_ok ? QString() : QStringLiteral("QLabel { color: #c62828; }"));
}

void MainWindow::SetVisionGaze(bool vision) {
  if (vision_gaze_->isChecked() != vision) {
    vision_gaze_->setChecked(vision);  // toggled() comes back here
    return;
  }
  const std::string source = vision ? "vision" : "simulated";
  if (controller_.GazeSource() == source) return;
  controller_.SetGazeSource(source);
  AG_LOG(INFO) << "gaze source: " << source;
  if (!controller_.ScenarioPath().isEmpty()) RestartSession();  // a scenario is open or loading
}

void MainWindow::SetRos2(const ros2::Ros2Options& options, bool save) {
  if (ros2_->isChecked() != options.enabled) {
    const QSignalBlocker block(ros2_);
    ros2_->setChecked(options.enabled);
  }
  controller_.SetRos2(options);
  if (save && settings_) settings_->setValue("ros2/enabled", options.enabled);
  AG_LOG(INFO) << "ROS 2 bridge " << (options.enabled ? "on" : "off");
  if (!options.enabled) ros2_label_->setVisible(false);
  if (!controller_.ScenarioPath().isEmpty() || !controller_.ReplayDir().isEmpty()) RestartSession();
}

QString MainWindow::Ros2StatusText() const {
  return ros2_label_->isVisible() ? ros2_label_->text() : QString();
}

void MainWindow::OpenRecording(const QString& dir, bool play) {
  play_when_loaded_ = play;
  controller_.OpenRecording(dir);
}

void MainWindow::SourceChosen(int index) {
  const QString data = source_->itemData(index).toString();
  if (data == kPickScenarioFile) {
    open_scenario_->trigger();
  } else if (data == kPickRecording) {
    open_recording_->trigger();
  } else if (data == kPickCameras) {
    ChooseCameras();
  } else if (!data.isEmpty()) {
    OpenScenario(data, false);
  }
}

void MainWindow::ChooseCameras() {
  bool ok = false;
  const QString text =
      QInputDialog::getText(this, tr("Cameras"),
                            tr("Two device numbers (0,1), two video files (left.avi,right.avi),\n"
                               "or one side-by-side stream (a file or a device number):"),
                            QLineEdit::Normal, "0,1", &ok);
  if (!ok || text.trimmed().isEmpty()) return;
  OpenCvStereoSpec spec;
  try {
    spec = ParseCameraSpec(text.trimmed().toStdString());
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cameras"), QString::fromStdString(e.what()));
    return;
  }
  play_when_loaded_ = true;
  head_camera_file_.clear();
  head_right_camera_file_.clear();
  head_kinematics_file_.clear();
  controller_.OpenCameras(spec, QString());
}

void MainWindow::RefreshAll() {
  bridge_.PollNow();
  if (const auto s = bridge_.Latest()) {
    stereo_->ShowSnapshot(s);
    scene_->ShowSnapshot(s);
  }
  ncc_->ShowChart(bridge_.Chart(), bridge_.Latest());
  sigma_->ShowChart(bridge_.Chart());
  attention_->ShowChart(bridge_.Chart());
  scene_->Render();
}

void MainWindow::UpdateRunActions() {
  const auto mode = controller_.Mode();
  const bool have = mode.has_value() && !controller_.Loading();
  const bool playing = have && *mode == SessionRunner::Mode::kPlaying;
  const bool paused = have && *mode == SessionRunner::Mode::kPaused;
  start_->setEnabled(paused);
  pause_->setEnabled(playing);
  step_->setEnabled(paused && controller_.Stepped());
  stop_->setEnabled(have);
  record_->setEnabled(have || controller_.Recording());
  // A live head takes its files from its head file.
  for (QAction* a : {engine_camera_, engine_kinematics_, scenario_calibration_})
    a->setEnabled(!LiveSession());
  QString text;
  if (!have) {
    text = controller_.Loading() ? tr("loading") : tr("no run");
  } else {
    switch (*mode) {
      case SessionRunner::Mode::kPaused:
        text = tr("paused");
        break;
      case SessionRunner::Mode::kPlaying:
        text = tr("running");
        break;
      case SessionRunner::Mode::kEnded:
        text = tr("ended");
        break;
      case SessionRunner::Mode::kFailed:
        text = tr("failed");
        break;
    }
  }
  const Session* session = controller_.CurrentSession();
  status_label_->setText(
      session ? QString("%1 — %2").arg(QString::fromStdString(session->Describe()), text) : text);
}

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QMainWindow::changeEvent(event);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  controller_.Close();  // stops the runner and the motors before the window goes
  event->accept();
}

void MainWindow::OpenFaceModelDialog() {
  // Freeze: pause, then take the frame on screen with the head's pose and zoom at its exposure.
  controller_.Pause();
  const auto snap = bridge_.Latest();
  const Session* session = controller_.CurrentSession();
  if (!snap || !session || snap->left.empty() || snap->right.empty()) {
    QMessageBox::information(this, tr("Face model"), tr("There is no stereo frame yet."));
    return;
  }
  const StereoCameras cameras = StereoCameras::FromHead(
      session->Kinematics(), snap->joints, session->Cameras().AtZoom(Eye::kLeft, snap->zoom),
      session->Cameras().AtZoom(Eye::kRight, snap->zoom));
  FaceModelDialog dialog(snap->left, snap->right, cameras, this);
  dialog.exec();
}

void MainWindow::Retranslate() {
  setWindowTitle(tr("ActiveGaze"));
  plots_->setTabText(0, tr("Steady gaze"));
  plots_->setTabText(1, tr("Attention"));
  start_->setText(tr("Start"));
  pause_->setText(tr("Pause"));
  step_->setText(tr("Step"));
  stop_->setText(tr("Stop"));
  start_->setToolTip(tr("Run (F5)"));
  pause_->setToolTip(tr("Pause between frames (F6)"));
  step_->setToolTip(tr("One frame (F10)"));
  stop_->setToolTip(tr("Stop the motors and pause (Esc)"));
  open_scenario_->setText(tr("Open scenario..."));
  open_recording_->setText(tr("Open recording..."));
  open_cameras_->setText(tr("Cameras..."));
  face_model_->setText(tr("Face model from this frame..."));
  open_head_->setText(tr("Open head..."));
  open_head_->setToolTip(tr("A live session on a real head: its cameras, motors and zoom"));
  devices_->setText(tr("Devices..."));
  calibrate_->setText(tr("Calibrate cameras..."));
  calibrate_->setToolTip(tr("The camera and zoom calibration wizard"));
  record_->setText(tr("Record"));
  record_->setToolTip(tr("Record the run into a folder (frames, telemetry, gaze); replay it with "
                         "Open recording..."));
  vision_gaze_->setText(tr("Gaze from the images"));
  vision_gaze_->setToolTip(
      tr("Track the face and measure the eye gaze in the images instead of using the simulated "
         "gaze sensor (reopens the scenario)"));
  ros2_->setText(tr("Publish on ROS 2"));
  ros2_->setToolTip(
      tr("Publish the joint states, images, poses, markers, state and events on ROS 2 topics and "
         "take look_at, stop and resume commands (reopens the scenario)"));
  quit_->setText(tr("Quit"));
  reset_view_->setText(tr("Reset views"));
  file_menu_->setTitle(tr("&File"));
  run_menu_->setTitle(tr("&Run"));
  view_menu_->setTitle(tr("&View"));
  language_menu_->setTitle(tr("&Language"));
  source_label_->setText(tr(" Source: "));
  speed_label_->setText(tr(" Speed: "));
  speed_->setItemText(speed_->count() - 1, tr("as fast as possible"));
  const int n = source_->count();
  source_->setItemText(n - 3, tr("Scenario file..."));
  source_->setItemText(n - 2, tr("Recording..."));
  source_->setItemText(n - 1, tr("Cameras..."));
  behaviour_dock_->setWindowTitle(tr("Behaviour"));
  motors_dock_->setWindowTitle(tr("Motors"));
  parameters_dock_->setWindowTitle(tr("Parameters"));
  log_dock_->setWindowTitle(tr("Log"));
  RetranslateEngineFiles();
  if (const auto s = bridge_.Latest()) {
    state_label_->setText(StateDisplayName(s->state));
  } else {
    state_label_->setText(StateDisplayName(BehaviourState::kIdle));
  }
  UpdateRunActions();
}

}  // namespace ag
