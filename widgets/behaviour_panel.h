// The behaviour panel: the current state of Fig. 9's behaviour in large type and a timed log of
// the engine's events (state changes, motion onset/done, steady gaze, objects found, errors).
// GUI thread only.
#pragma once

#include <QLabel>
#include <QTableWidget>
#include <QWidget>

#include "core/pipeline/behaviour.h"

namespace ag {

class BehaviourPanel : public QWidget {
  Q_OBJECT

 public:
  explicit BehaviourPanel(QWidget* parent = nullptr);

  void SetState(BehaviourState state);
  void AddEvent(const EngineEvent& event);
  void Clear();
  int EventCount() const { return table_->rowCount(); }
  QString StateText() const { return state_->text(); }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void Retranslate();

  QLabel* state_;
  QTableWidget* table_;
  BehaviourState current_ = BehaviourState::kIdle;
};

// The translated name of a behaviour state and of an engine event.
QString StateDisplayName(BehaviourState state);
QString EventDisplayName(const std::string& name);

}  // namespace ag
