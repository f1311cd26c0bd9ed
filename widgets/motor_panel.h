// The motors panel: joint readouts (pan, tilt, both vergences, zoom), jog buttons per joint, home
// and stop, the torque, and reconnecting the motors after a fault. Jogging and homing need manual
// control, which suspends the behaviour: while the engine drives the head they are disabled. Stop
// always works (it stops the motors at once and holds the head in manual control). Torque off frees
// the joints (the head can be moved by hand); on holds them there. Emits requests; the session
// controller carries them out.
#pragma once

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QWidget>

#include <array>

#include "core/geometry/head_kinematics.h"

namespace ag {

class MotorPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MotorPanel(QWidget* parent = nullptr);

  void ShowJoints(const JointState& joints, double zoom);
  void SetManual(bool manual);  // reflects the engine's mode (no signal)
  void SetTorque(bool on);      // reflects the motors' torque (no signal)
  // The motors' state: "ok" or why not (the reconnect button is offered when not ok).
  void ShowMotorStatus(const QString& status, bool ok);
  void SetEnabledForRun(bool has_run);
  bool JogEnabled() const;
  QString Readout(Joint joint) const { return readouts_[static_cast<int>(joint)]->text(); }
  QPushButton* JogButton(Joint joint, bool positive) {
    return jog_[static_cast<int>(joint)][positive ? 1 : 0];
  }
  QCheckBox* ManualBox() { return manual_; }
  QPushButton* StopButton() { return stop_; }
  QPushButton* HomeButton() { return home_; }
  QCheckBox* TorqueBox() { return torque_; }
  QPushButton* ReconnectButton() { return reconnect_; }
  QString MotorStatusText() const { return status_->text(); }

 signals:
  void manualRequested(bool manual);
  void jogRequested(ag::Joint joint, double delta_rad);
  void homeRequested();
  void stopRequested();
  void torqueRequested(bool on);
  void reconnectRequested();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void Retranslate();
  void UpdateEnabled();

  std::array<QLabel*, kNumJoints> names_{}, readouts_{};
  std::array<std::array<QPushButton*, 2>, kNumJoints> jog_{};
  QLabel* zoom_name_;
  QLabel* zoom_readout_;
  QLabel* step_label_;
  QDoubleSpinBox* step_deg_;
  QCheckBox* manual_;
  QPushButton* home_;
  QPushButton* stop_;
  QCheckBox* torque_;
  QPushButton* reconnect_;
  QLabel* status_;
  bool has_run_ = false, motors_ok_ = true;
};

}  // namespace ag

Q_DECLARE_METATYPE(ag::Joint)
