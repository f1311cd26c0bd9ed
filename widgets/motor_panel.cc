#include "widgets/motor_panel.h"

#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include <cmath>

namespace ag {

MotorPanel::MotorPanel(QWidget* parent)
    : QWidget(parent), zoom_name_(new QLabel(this)), zoom_readout_(new QLabel(this)),
      step_label_(new QLabel(this)), step_deg_(new QDoubleSpinBox(this)),
      manual_(new QCheckBox(this)), home_(new QPushButton(this)), stop_(new QPushButton(this)),
      torque_(new QCheckBox(this)), reconnect_(new QPushButton(this)), status_(new QLabel(this)) {
  qRegisterMetaType<Joint>();
  auto* grid = new QGridLayout;
  for (int j = 0; j < kNumJoints; ++j) {
    names_[j] = new QLabel(this);
    readouts_[j] = new QLabel("-", this);
    readouts_[j]->setMinimumWidth(70);
    readouts_[j]->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    for (int sign = 0; sign < 2; ++sign) {
      jog_[j][sign] = new QPushButton(sign ? "+" : "-", this);
      jog_[j][sign]->setAutoRepeat(true);
      jog_[j][sign]->setMaximumWidth(36);
      connect(jog_[j][sign], &QPushButton::clicked, this, [this, j, sign] {
        const double step = step_deg_->value() * M_PI / 180.0;
        emit jogRequested(static_cast<Joint>(j), sign ? step : -step);
      });
    }
    grid->addWidget(names_[j], j, 0);
    grid->addWidget(readouts_[j], j, 1);
    grid->addWidget(jog_[j][0], j, 2);
    grid->addWidget(jog_[j][1], j, 3);
  }
  grid->addWidget(zoom_name_, kNumJoints, 0);
  grid->addWidget(zoom_readout_, kNumJoints, 1);
  step_deg_->setRange(0.1, 10.0);
  step_deg_->setValue(1.0);
  step_deg_->setSuffix(" °");
  auto* step_row = new QHBoxLayout;
  step_row->addWidget(step_label_);
  step_row->addWidget(step_deg_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(home_);
  buttons->addWidget(stop_);
  stop_->setStyleSheet("QPushButton { background: #c62828; color: white; font-weight: bold; }");
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(grid);
  layout->addLayout(step_row);
  layout->addWidget(manual_);
  layout->addLayout(buttons);
  torque_->setChecked(true);
  layout->addWidget(torque_);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  layout->addWidget(reconnect_);
  layout->addStretch(1);
  connect(torque_, &QCheckBox::toggled, this, [this](bool on) { emit torqueRequested(on); });
  connect(reconnect_, &QPushButton::clicked, this, [this] { emit reconnectRequested(); });
  connect(manual_, &QCheckBox::toggled, this, [this](bool on) {
    UpdateEnabled();
    emit manualRequested(on);
  });
  connect(home_, &QPushButton::clicked, this, [this] { emit homeRequested(); });
  connect(stop_, &QPushButton::clicked, this, [this] { emit stopRequested(); });
  Retranslate();
  UpdateEnabled();
}

void MotorPanel::ShowJoints(const JointState& q, double zoom) {
  for (int j = 0; j < kNumJoints; ++j)
    readouts_[j]->setText(QString::number(q[static_cast<Joint>(j)] * 180.0 / M_PI, 'f', 2) + " °");
  zoom_readout_->setText(QString::number(zoom, 'f', 2) + " x");
}

void MotorPanel::SetManual(bool manual) {
  const QSignalBlocker block(manual_);
  manual_->setChecked(manual);
  UpdateEnabled();
}

void MotorPanel::SetTorque(bool on) {
  const QSignalBlocker block(torque_);
  torque_->setChecked(on);
}

void MotorPanel::ShowMotorStatus(const QString& status, bool ok) {
  status_->setText(status);
  status_->setStyleSheet(ok ? QString() : QStringLiteral("QLabel { color: #c62828; }"));
  motors_ok_ = ok;
  UpdateEnabled();
}

void MotorPanel::SetEnabledForRun(bool has_run) {
  has_run_ = has_run;
  UpdateEnabled();
}

bool MotorPanel::JogEnabled() const { return jog_[0][0]->isEnabled(); }

void MotorPanel::UpdateEnabled() {
  const bool jog = has_run_ && manual_->isChecked();
  for (auto& pair : jog_)
    for (QPushButton* b : pair) b->setEnabled(jog);
  home_->setEnabled(jog);
  step_deg_->setEnabled(jog);
  manual_->setEnabled(has_run_);
  stop_->setEnabled(has_run_);
  torque_->setEnabled(has_run_ && motors_ok_);
  reconnect_->setVisible(has_run_ && !motors_ok_);
}

void MotorPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QWidget::changeEvent(event);
}

void MotorPanel::Retranslate() {
  names_[0]->setText(tr("Pan"));
  names_[1]->setText(tr("Tilt"));
  names_[2]->setText(tr("Left vergence"));
  names_[3]->setText(tr("Right vergence"));
  zoom_name_->setText(tr("Zoom"));
  step_label_->setText(tr("Jog step"));
  manual_->setText(tr("Manual control (suspends the behaviour)"));
  home_->setText(tr("Home"));
  stop_->setText(tr("Stop motors"));
  torque_->setText(tr("Torque on (off: the joints are free to move by hand)"));
  reconnect_->setText(tr("Reconnect motors"));
}

}  // namespace ag
