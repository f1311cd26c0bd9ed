#include "widgets/calibration_capture_page.h"

#include <QEvent>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QMetaObject>
#include <QVBoxLayout>

#include <algorithm>
#include <chrono>
#include <exception>

#include "widgets/calibration_wizard.h"

namespace ag {
namespace {

// Frames without a new view before an automatic run gives up on a zoom (the board is still, so
// more frames show the same).
constexpr int kIdleFramesBeforeSkip = 3;
constexpr int kFrameIntervalMs = 30;  // at most ~30 frames a second

ImageOverlay CornerOverlay(const calib::BoardDetection& d) {
  ImageOverlay o;
  std::vector<std::pair<int, cv::Point2f>> corners;
  for (std::size_t i = 0; i < d.image_points.size(); ++i)
    corners.push_back({i < d.ids.size() ? d.ids[i] : static_cast<int>(i), d.image_points[i]});
  std::sort(corners.begin(), corners.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& c : corners) o.board_corners_px.emplace_back(c.second.x, c.second.y);
  o.board_found = d.Found();
  return o;
}

}  // namespace

CalibrationCapturePage::CalibrationCapturePage(CalibrationWizard* wizard, QWidget* parent)
    : QWizardPage(parent),
      wizard_(wizard),
      bars_(new CoverageBars(this)),
      step_label_(new QLabel(this)),
      coverage_label_(new QLabel(this)),
      instruction_(new QLabel(this)),
      timing_(new QLabel(this)),
      capture_(new QPushButton(this)),
      skip_(new QPushButton(this)),
      next_station_(new QPushButton(this)),
      automatic_(new QCheckBox(this)),
      progress_(new QProgressBar(this)),
      log_(new QListWidget(this)) {
  auto* images = new QHBoxLayout;
  for (int side = 0; side < 2; ++side) {
    views_[side] = new ImageView(this);
    views_[side]->setMinimumSize(320, 240);
    images->addWidget(views_[side], 1);
  }
  QFont big = instruction_->font();
  big.setPointSizeF(big.pointSizeF() * 1.2);
  big.setBold(true);
  instruction_->setFont(big);
  instruction_->setWordWrap(true);
  instruction_->setMinimumHeight(48);
  instruction_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  auto* side = new QVBoxLayout;
  side->addWidget(step_label_);
  side->addWidget(coverage_label_);
  side->addWidget(bars_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(capture_);
  buttons->addWidget(skip_);
  buttons->addWidget(next_station_);
  side->addLayout(buttons);
  side->addWidget(automatic_);
  side->addStretch(1);
  auto* lower = new QHBoxLayout;
  auto* left = new QVBoxLayout;
  left->addWidget(instruction_);
  left->addWidget(progress_);
  left->addWidget(timing_);
  left->addWidget(log_, 1);
  lower->addLayout(left, 3);
  lower->addLayout(side, 2);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(images, 3);
  layout->addLayout(lower, 2);
  log_->setMinimumHeight(60);
  log_->setWordWrap(true);
  log_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  automatic_->setChecked(wizard_->Options().automatic);
  timer_.setInterval(kFrameIntervalMs);
  connect(&timer_, &QTimer::timeout, this, [this] {
    if (active_ && !in_flight_) RequestFrame();
  });
  connect(capture_, &QPushButton::clicked, this, [this] { TakeView(true); });
  connect(skip_, &QPushButton::clicked, this, [this] {
    const CaptureStep& s = steps_[step_];
    Advance(tr("Station %1, zoom %2x: skipped").arg(s.station).arg(s.zoom, 0, 'g', 3));
  });
  connect(next_station_, &QPushButton::clicked, this, [this] { MoveBoard(); });
  connect(automatic_, &QCheckBox::toggled, this, [this](bool on) {
    if (on && waiting_for_board_) MoveBoard();
  });
  Retranslate();
}

void CalibrationCapturePage::initializePage() {
  wizard_->SetPlan(wizard_->Board()->Plan());
  steps_ = PlanSteps(wizard_->Plan());
  step_ = 0;
  failed_.clear();
  moved_generation_ = -1;
  bars_zoom_ = 0;
  station_ = -1;
  zoom_ = -1;
  done_ = false;
  active_ = true;
  latest_ = CalibrationFrame();
  log_->clear();
  progress_->setRange(0, std::max(1, StepCount()));
  for (ImageView* v : views_) v->ClearOverlay();
  if (steps_.empty()) {
    Finish();
    return;
  }
  BeginStep();
  timer_.start();
}

void CalibrationCapturePage::cleanupPage() {
  active_ = false;
  timer_.stop();
  ++generation_;  // a frame in flight is drawn but no longer counts
  done_ = false;
}

void CalibrationCapturePage::BeginStep() {
  ++generation_;
  idle_frames_ = 0;
  hint_.clear();
  const CaptureStep& s = steps_[step_];
  if (s.station != station_) {
    if (automatic_->isChecked()) {
      MoveBoard();
      return;
    }
    waiting_for_board_ = true;
    ShowState();
    return;
  }
  if (s.zoom != zoom_) {
    zoom_ = s.zoom;
    const double z = zoom_;
    PostOrFail([z](calib::CalibrationCapture& capture) { capture.SetZoom(z); });
  }
  ShowState();
}

void CalibrationCapturePage::PostOrFail(
    std::function<void(calib::CalibrationCapture&)> task) {
  calib::CalibrationCapture& capture = wizard_->Source();
  // The page lives until the wizard has stopped the capture thread, so `this` outlives the task.
  wizard_->CaptureThread().Post([this, &capture, task = std::move(task)] {
    try {
      task(capture);
    } catch (const std::exception& e) {
      const QString why = QString::fromStdString(e.what());
      QMetaObject::invokeMethod(this, [this, why] { Fail(why); }, Qt::QueuedConnection);
    }
  });
}

void CalibrationCapturePage::MoveBoard() {
  if (done_ || !failed_.isEmpty() || step_ >= StepCount()) return;
  waiting_for_board_ = false;
  station_ = steps_[step_].station;
  const int station = station_;
  PostOrFail([station](calib::CalibrationCapture& capture) { capture.GoToStation(station); });
  log_->addItem(tr("Board at station %1").arg(station));
  log_->scrollToBottom();
  BeginStep();
}

void CalibrationCapturePage::RequestFrame() {
  in_flight_ = true;
  calib::CalibrationCapture& capture = wizard_->Source();
  const calib::BoardSpec spec = wizard_->Plan().spec;
  const int generation = generation_;
  // A head-motion step (of the kinematic plan or its check) moves the head once, before its
  // frame.
  const bool move = !waiting_for_board_ && !done_ && step_ < StepCount() &&
                    (steps_[step_].kind == CaptureStep::Kind::kMove ||
                     steps_[step_].kind == CaptureStep::Kind::kCheck) &&
                    moved_generation_ != generation_;
  const int station = move ? steps_[step_].station : 0, index = move ? steps_[step_].zoom_index : 0;
  const bool check = move && steps_[step_].kind == CaptureStep::Kind::kCheck;
  if (move) moved_generation_ = generation_;
  // The page lives until the wizard has stopped the capture thread, so `this` outlives the task.
  wizard_->CaptureThread().Post([this, &capture, spec, generation, move, check, station, index] {
    CalibrationFrame f;
    f.generation = generation;
    try {
      if (move) {
        f.moved = true;
        if (const auto home = capture.HomeJoints(station)) {
          const std::vector<JointState> plan =
              check ? calib::KinematicCheckJoints(*home) : calib::KinematicJointPlan(*home);
          if (index < static_cast<int>(plan.size())) f.reading = capture.MoveJoints(plan[index]);
        }
      }
      const std::array<cv::Mat, 2> images = capture.Grab();
      const auto t0 = std::chrono::steady_clock::now();
      for (int side = 0; side < 2; ++side) {
        f.images[side] = images[side].clone();
        f.detections[side] = calib::DetectBoard(f.images[side], spec);
      }
      f.detect_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    } catch (const std::exception& e) {
      f.error = e.what();
      for (auto& d : f.detections) d.problem = std::string("the capture failed: ") + e.what();
    }
    QMetaObject::invokeMethod(
        this, [this, f] { OnFrame(f); }, Qt::QueuedConnection);
  });
}

void CalibrationCapturePage::OnFrame(const CalibrationFrame& frame) {
  in_flight_ = false;
  latest_ = frame;
  last_detect_ms_ = frame.detect_ms;
  for (int side = 0; side < 2; ++side) {
    views_[side]->SetImage(frame.images[side]);
    views_[side]->SetOverlay(CornerOverlay(frame.detections[side]), 0.0, 1.0);
    const QString name = side == 0 ? tr("left") : tr("right");
    views_[side]->SetTitle(
        frame.detections[side].Found()
            ? tr("%1: %n corner(s)", "", static_cast<int>(frame.detections[side].ids.size()))
                  .arg(name)
            : tr("%1: no board").arg(name));
  }
  timing_->setText(tr("Board detection: %1 ms for both images").arg(frame.detect_ms, 0, 'f', 1));
  emit frameShown();
  if (!frame.error.empty() && active_) {
    Fail(QString::fromStdString(frame.error));
    return;
  }
  if (!active_ || done_ || waiting_for_board_ || frame.generation != generation_) {
    ShowState();
    return;
  }
  const CaptureStep& s = steps_[step_];
  const cv::Size size = frame.images[0].size();
  if (s.kind == CaptureStep::Kind::kMove || s.kind == CaptureStep::Kind::kCheck) {
    if (!frame.moved) {  // a frame grabbed before this step's move
      ShowState();
      return;
    }
    const bool check = s.kind == CaptureStep::Kind::kCheck;
    const QString where = check ? tr("Station %1, check at %2x, joint state %3")
                                      .arg(s.station)
                                      .arg(s.zoom, 0, 'g', 3)
                                      .arg(s.zoom_index + 1)
                                : tr("Station %1, joint state %2").arg(s.station).arg(s.zoom_index + 1);
    QString note;
    if (!frame.reading)
      note = tr("%1: the head cannot move there (%2)")
                 .arg(where)
                 .arg(frame.detections[0].problem.empty()
                          ? tr("this capture cannot move the head")
                          : QString::fromStdString(frame.detections[0].problem));
    else if (!(check ? wizard_->Views().AddCheck(s.station, s.zoom, s.zoom_index, *frame.reading,
                                                 frame.detections)
                     : wizard_->Views().AddMove(s.station, s.zoom_index, *frame.reading,
                                                frame.detections)))
      note = tr("%1: the board is not found in both images").arg(where);
    Advance(note);
    return;
  }
  if (s.kind == CaptureStep::Kind::kSweep) {
    QStringList missing;
    for (int side = 0; side < 2; ++side) {
      if (frame.detections[side].Found())
        wizard_->Views().AddSweep(side, frame.detections[side], frame.images[side].size());
      else
        missing << (side == 0 ? tr("left") : tr("right"));
    }
    Advance(missing.isEmpty() ? QString()
                              : tr("Zoom sweep at %1x: the board is not found (%2)")
                                    .arg(s.zoom, 0, 'g', 3)
                                    .arg(missing.join(", ")));
    return;
  }
  hint_.clear();
  const bool found[2] = {frame.detections[0].Found(), frame.detections[1].Found()};
  const std::optional<calib::ViewPose> pose =
      found[0] ? wizard_->Views().PoseOf(frame.detections[0], size) : std::nullopt;
  if (!found[0] || !found[1]) {
    const int side = found[0] ? 1 : 0;
    hint_ = tr("The board is not found in the %1 image (%2).")
                .arg(side == 0 ? tr("left") : tr("right"),
                     QString::fromStdString(frame.detections[side].problem));
  } else if (!pose) {
    hint_ = tr("The corners found do not fix the board's pose: show more of the board.");
  } else if (!wizard_->Views().IsNew(0, s.zoom_index, *pose)) {
    hint_ = tr("This view adds nothing new at this zoom: move or tilt the board.");
  } else {
    TakeView(false);
    return;
  }
  ++idle_frames_;
  if (automatic_->isChecked() && idle_frames_ >= kIdleFramesBeforeSkip) {
    Advance(
        tr("Station %1, zoom %2x: skipped (%3)").arg(s.station).arg(s.zoom, 0, 'g', 3).arg(hint_));
    return;
  }
  ShowState();
}

void CalibrationCapturePage::TakeView(bool manual) {
  if (!active_ || done_ || waiting_for_board_ || latest_.generation != generation_) return;
  const CaptureStep& s = steps_[step_];
  if (s.kind != CaptureStep::Kind::kView) return;
  int taken = 0;
  for (int side = 0; side < 2; ++side)
    if (latest_.detections[side].Found()) {
      wizard_->Views().AddView(side, s.zoom_index, s.station, latest_.detections[side],
                               latest_.images[side].size());
      ++taken;
    }
  if (taken == 0) return;
  emit viewTaken(s.zoom_index);
  Advance(manual
              ? tr("Station %1, zoom %2x: view taken by hand").arg(s.station).arg(s.zoom, 0, 'g', 3)
              : QString());
}

void CalibrationCapturePage::Advance(const QString& note) {
  if (!note.isEmpty()) {
    log_->addItem(note);
    log_->scrollToBottom();
  }
  ++step_;
  if (step_ >= StepCount()) {
    Finish();
    return;
  }
  BeginStep();
}

void CalibrationCapturePage::Fail(const QString& why) {
  if (!active_ || done_) return;
  failed_ = why;
  active_ = false;
  timer_.stop();
  ++generation_;
  log_->addItem(tr("The capture stopped: %1").arg(why));
  log_->scrollToBottom();
  ShowState();
}

void CalibrationCapturePage::Finish() {
  done_ = true;
  active_ = false;
  timer_.stop();
  ++generation_;
  wizard_->StartCalibration();
  ShowState();
  emit completeChanged();
  emit captureDone();
}

void CalibrationCapturePage::ShowState() {
  progress_->setValue(std::min(step_, StepCount()));
  const bool stepping = !done_ && step_ < StepCount();
  const CaptureStep* s = stepping ? &steps_[step_] : nullptr;
  const int zooms = static_cast<int>(wizard_->Plan().zooms.size());
  const int stations = static_cast<int>(wizard_->Plan().stations.size());
  int station_index = 0;
  if (s)
    station_index = static_cast<int>(
        std::find(wizard_->Plan().stations.begin(), wizard_->Plan().stations.end(), s->station) -
        wizard_->Plan().stations.begin());
  // The coverage shown: the present zoom's, or during a sweep and at the end the last one's.
  if (s && s->kind == CaptureStep::Kind::kView) bars_zoom_ = s->zoom_index;
  const int zoom_index = std::clamp(bars_zoom_, 0, std::max(0, zooms - 1));
  if (!s) {
    step_label_->setText(tr("All stations done"));
  } else if (s->kind == CaptureStep::Kind::kSweep) {
    step_label_->setText(tr("Station %1 (%2 of %3): zoom sweep, step %4 of %5 (%6x)")
                             .arg(s->station)
                             .arg(station_index + 1)
                             .arg(stations)
                             .arg(s->zoom_index + 1)
                             .arg(wizard_->Plan().sweep_steps)
                             .arg(s->zoom, 0, 'f', 2));
  } else if (s->kind == CaptureStep::Kind::kMove) {
    step_label_->setText(tr("Head-motion station %1: joint state %2 of %3 (%4 kept)")
                             .arg(s->station)
                             .arg(s->zoom_index + 1)
                             .arg(wizard_->Plan().moves_per_station)
                             .arg(wizard_->Views().MoveCount()));
  } else if (s->kind == CaptureStep::Kind::kCheck) {
    step_label_->setText(tr("Head-motion station %1: check at %2x, joint state %3 of %4 (%5 kept)")
                             .arg(s->station)
                             .arg(s->zoom, 0, 'g', 3)
                             .arg(s->zoom_index + 1)
                             .arg(wizard_->Plan().checks_per_zoom)
                             .arg(wizard_->Views().CheckCount()));
  } else {
    step_label_->setText(tr("Station %1 (%2 of %3), zoom %4x (%5 of %6)")
                             .arg(s->station)
                             .arg(station_index + 1)
                             .arg(stations)
                             .arg(s->zoom, 0, 'g', 3)
                             .arg(s->zoom_index + 1)
                             .arg(zooms));
  }
  if (zooms > 0) {
    const calib::Coverage c = wizard_->Views().CoverageAt(0, zoom_index);
    bars_->SetCoverage(c);
    coverage_label_->setText(
        tr("Left camera's coverage at %1x").arg(wizard_->Plan().zooms[zoom_index], 0, 'g', 3));
  }
  QString text;
  if (!failed_.isEmpty()) {
    text = tr("The capture stopped: %1\nFix it, then press Back and Next to start again.")
               .arg(failed_);
  } else if (done_) {
    text = tr("All views are taken (%n view(s)). The cameras are being calibrated: press Next.", "",
              wizard_->Views().TotalViews());
  } else if (waiting_for_board_ && s &&
             (s->kind == CaptureStep::Kind::kMove || s->kind == CaptureStep::Kind::kCheck)) {
    text = tr("Put the board about 1 m in front of the head, centred in both images, and hold it "
              "still while the head moves (station %1); then press Next station.")
               .arg(s->station);
  } else if (waiting_for_board_ && s) {
    text = tr("Put the board at station %1 and hold it still, then press Next station.")
               .arg(s->station);
  } else if (s && s->kind == CaptureStep::Kind::kMove) {
    text = tr("Hold the board still: the head pans, tilts and verges through its joint states.");
  } else if (s && s->kind == CaptureStep::Kind::kCheck) {
    text = tr("Hold the board still: the head checks its kinematics at new joint states and "
              "zooms.");
  } else if (s && s->kind == CaptureStep::Kind::kSweep) {
    text = tr("Hold the board still: the head sweeps the zoom.");
  } else if (s) {
    text =
        hint_.isEmpty() ? tr("Hold the board still: the head takes a view at each zoom.") : hint_;
    const QString advice = CoverageAdvice(wizard_->Views().CoverageAt(0, zoom_index));
    if (!advice.isEmpty()) text += "\n" + tr("Still missing at this zoom: %1").arg(advice);
  }
  instruction_->setText(text);
  const bool view_step =
      s && s->kind == CaptureStep::Kind::kView && !waiting_for_board_ && failed_.isEmpty();
  capture_->setEnabled(view_step && latest_.generation == generation_ &&
                       (latest_.detections[0].Found() || latest_.detections[1].Found()));
  skip_->setEnabled(view_step && failed_.isEmpty());
  next_station_->setEnabled(waiting_for_board_ && !done_ && failed_.isEmpty());
}

void CalibrationCapturePage::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QWizardPage::changeEvent(event);
}

void CalibrationCapturePage::Retranslate() {
  setTitle(tr("Capture"));
  setSubTitle(tr("Show the board to both cameras; the head steps the zoom itself."));
  capture_->setText(tr("Capture"));
  capture_->setToolTip(tr("Take the present frame as this station's view at this zoom"));
  skip_->setText(tr("Skip zoom"));
  next_station_->setText(tr("Next station"));
  next_station_->setToolTip(tr("The board is at its next place: go on"));
  automatic_->setText(tr("Step the stations automatically"));
  automatic_->setToolTip(
      tr("Go on to the next station by itself, and skip a zoom that gives no view (the "
         "simulator's board)"));
  progress_->setFormat(tr("%v of %m steps"));
  if (!steps_.empty()) ShowState();
}

}  // namespace ag
