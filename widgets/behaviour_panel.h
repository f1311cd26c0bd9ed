// The behaviour panel: the current state of Fig. 9's behaviour in large type and a timed log of
// the engine's events (state changes, motion onset/done, steady gaze, objects found, errors).
// GUI thread only.
#pragma once

#include <QLabel>
#include <QTableWidget>
#include <QWidget>

#include <optional>

#include "core/pipeline/behaviour.h"
#include "core/pipeline/face_view.h"

namespace ag {

class BehaviourPanel : public QWidget {
  Q_OBJECT

 public:
  explicit BehaviourPanel(QWidget* parent = nullptr);

  void SetState(BehaviourState state);
  // With gaze from the images: the face tracker's state under the behaviour's, and while there is
  // no model, why (the last attempt's failure) and how long the face has been seen without one.
  // Hidden without a face view (the simulated gaze sensor).
  void ShowFace(const std::optional<FaceView>& face, double t_s);
  QString FaceText() const { return face_->isHidden() ? QString() : face_->text(); }
  void AddEvent(const EngineEvent& event);
  void Clear();
  int EventCount() const { return table_->rowCount(); }
  QString StateText() const { return state_->text(); }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void Retranslate();

  QLabel* state_;
  QLabel* face_;
  std::optional<FaceView> last_face_;
  double last_t_s_ = 0.0;
  QTableWidget* table_;
  BehaviourState current_ = BehaviourState::kIdle;
};

// The translated name of a behaviour state and of an engine event, and of why a face acquisition
// failed.
QString StateDisplayName(BehaviourState state);
QString AcquisitionFailureDisplayName(AcquisitionFailure failure);
QString EventDisplayName(const std::string& name);

}  // namespace ag
