#include "widgets/behaviour_panel.h"

#include <QCoreApplication>
#include <QEvent>
#include <QHeaderView>
#include <QVBoxLayout>

namespace ag {

QString StateDisplayName(BehaviourState state) {
  switch (state) {
    case BehaviourState::kIdle: return BehaviourPanel::tr("Idle");
    case BehaviourState::kTrackHead: return BehaviourPanel::tr("Tracking the head");
    case BehaviourState::kWaitSteadyGaze: return BehaviourPanel::tr("Waiting for a steady gaze");
    case BehaviourState::kToLineStart: return BehaviourPanel::tr("Moving to the gaze line");
    case BehaviourState::kSearchLine: return BehaviourPanel::tr("Searching the gaze line");
    case BehaviourState::kShowObject: return BehaviourPanel::tr("Showing the object");
    case BehaviourState::kReturnToFace: return BehaviourPanel::tr("Returning to the face");
    case BehaviourState::kAttention: return BehaviourPanel::tr("Gaining attention");
    case BehaviourState::kTrackPerson: return BehaviourPanel::tr("Tracking the person");
  }
  return QString();
}

QString AcquisitionFailureDisplayName(AcquisitionFailure failure) {
  switch (failure) {
    case AcquisitionFailure::kNone:
      return QString();
    case AcquisitionFailure::kBadInput:
      return BehaviourPanel::tr("bad input");
    case AcquisitionFailure::kNoFace:
      return BehaviourPanel::tr("no face found");
    case AcquisitionFailure::kWeakFace:
      return BehaviourPanel::tr("only a doubtful face found");
    case AcquisitionFailure::kFaceTooSmall:
      return BehaviourPanel::tr("face too small");
    case AcquisitionFailure::kStereo:
      return BehaviourPanel::tr("stereo match failed");
    case AcquisitionFailure::kImplausible:
      return BehaviourPanel::tr("not a plausible face");
  }
  return QString();
}

QString EventDisplayName(const std::string& name) {
  if (name.rfind("state:", 0) == 0) {
    for (int i = 0; i <= static_cast<int>(BehaviourState::kTrackPerson); ++i) {
      const auto state = static_cast<BehaviourState>(i);
      if (name.substr(6) == BehaviourStateName(state))
        return BehaviourPanel::tr("state: %1").arg(StateDisplayName(state));
    }
  }
  if (name == "steady_gaze_on") return BehaviourPanel::tr("steady gaze");
  if (name == "steady_gaze_off") return BehaviourPanel::tr("gaze no longer steady");
  if (name == "motion_onset") return BehaviourPanel::tr("motion onset");
  if (name == "motion_done") return BehaviourPanel::tr("motion done");
  if (name == "search_started") return BehaviourPanel::tr("search started");
  if (name == "search_skipped") return BehaviourPanel::tr("search skipped");
  if (name == "hypotheses_confirmed") return BehaviourPanel::tr("candidates checked");
  if (name == "object_found") return BehaviourPanel::tr("object found");
  if (name == "ik_limit") return BehaviourPanel::tr("joint limit");
  if (name == "watchdog_hold") return BehaviourPanel::tr("watchdog: holding");
  if (name == "settle_timeout") return BehaviourPanel::tr("settle timeout");
  if (name == "manual_on") return BehaviourPanel::tr("manual control");
  if (name == "manual_off") return BehaviourPanel::tr("behaviour in control");
  if (name == "emergency_stop") return BehaviourPanel::tr("motors stopped");
  if (name == "error") return BehaviourPanel::tr("error");
  if (name == "motors_disconnected") return BehaviourPanel::tr("motors disconnected");
  if (name == "motors_fault") return BehaviourPanel::tr("motor fault");
  if (name == "motors_ok") return BehaviourPanel::tr("motors answering again");
  if (name == "motors_reconnected") return BehaviourPanel::tr("motors reconnected");
  if (name == "motors_reconnect_failed") return BehaviourPanel::tr("reconnecting failed");
  if (name == "torque_on") return BehaviourPanel::tr("torque on");
  if (name == "torque_off") return BehaviourPanel::tr("torque off");
  if (name == "torque_failed") return BehaviourPanel::tr("torque switch failed");
  if (name == "attention") return BehaviourPanel::tr("attention: a person");
  if (name == "person_lost") return BehaviourPanel::tr("person lost");
  if (name == "gaze_lost") return BehaviourPanel::tr("gaze measurements lost");
  return QString::fromStdString(name);
}

BehaviourPanel::BehaviourPanel(QWidget* parent)
    : QWidget(parent),
      state_(new QLabel(this)),
      face_(new QLabel(this)),
      table_(new QTableWidget(0, 3, this)) {
  QFont big = state_->font();
  big.setPointSizeF(big.pointSizeF() * 1.4);
  big.setBold(true);
  state_->setFont(big);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(state_);
  face_->setWordWrap(true);
  face_->hide();
  layout->addWidget(face_);
  layout->addWidget(table_, 1);
  Retranslate();
}

void BehaviourPanel::SetState(BehaviourState state) {
  current_ = state;
  state_->setText(StateDisplayName(state));
}

void BehaviourPanel::ShowFace(const std::optional<FaceView>& face, double t_s) {
  last_face_ = face;
  last_t_s_ = t_s;
  if (!face) {
    face_->hide();
    return;
  }
  face_->show();
  if (face->has_model) {
    face_->setText(face->pose_valid ? tr("Face: tracked") : tr("Face: lost, searching"));
    face_->setToolTip(QString());
    return;
  }
  if (face->acquisition_attempts == 0) {
    face_->setText(tr("Face: no model yet"));
    face_->setToolTip(QString());
    return;
  }
  const QString why = AcquisitionFailureDisplayName(face->last_failure);
  if (face->face_first_seen_s >= 0)
    face_->setText(tr("Face: no model yet; a face in view for %1 s, %2 attempts, last: %3")
                       .arg(t_s - face->face_first_seen_s, 0, 'f', 1)
                       .arg(face->acquisition_attempts)
                       .arg(why));
  else
    face_->setText(tr("Face: no model yet; no face found in %1 s, %2 attempts")
                       .arg(t_s - face->first_attempt_s, 0, 'f', 1)
                       .arg(face->acquisition_attempts));
  face_->setToolTip(QString::fromStdString(face->last_error));
}

void BehaviourPanel::AddEvent(const EngineEvent& event) {
  const int row = table_->rowCount();
  table_->insertRow(row);
  table_->setItem(row, 0, new QTableWidgetItem(QString::number(event.t_s, 'f', 2)));
  auto* name = new QTableWidgetItem(EventDisplayName(event.name));
  name->setData(Qt::UserRole, QString::fromStdString(event.name));
  if (event.name == "error" || event.name == "emergency_stop") name->setForeground(Qt::red);
  if (event.name == "object_found") name->setForeground(QColor(0, 140, 0));
  table_->setItem(row, 1, name);
  table_->setItem(row, 2, new QTableWidgetItem(QString::fromStdString(event.detail)));
  table_->scrollToBottom();
}

void BehaviourPanel::Clear() {
  table_->setRowCount(0);
  ShowFace(std::nullopt, 0.0);
  SetState(BehaviourState::kIdle);
}

void BehaviourPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QWidget::changeEvent(event);
}

void BehaviourPanel::Retranslate() {
  table_->setHorizontalHeaderLabels({tr("t (s)"), tr("event"), tr("detail")});
  SetState(current_);
  ShowFace(last_face_, last_t_s_);
  for (int row = 0; row < table_->rowCount(); ++row) {
    QTableWidgetItem* item = table_->item(row, 1);
    item->setText(EventDisplayName(item->data(Qt::UserRole).toString().toStdString()));
  }
}

}  // namespace ag
