// The 3-D view (VTK in a QVTKOpenGLNativeWidget): the head's base and both cameras with their view
// frusta at the current joint angles, the person's head with pose axes, the gaze line from its
// start to its end point, the fixation point, the candidate points coloured by score, the found
// objects, and in simulation the true objects and the table. Mouse orbit/zoom (VTK's trackball
// camera); ResetView() returns to the default viewpoint. GUI thread only.
#pragma once

#include <QTimer>
#include <QWidget>

#include <memory>
#include <optional>

#include <Eigen/Geometry>

#include "core/geometry/camera_model.h"
#include "core/geometry/head_kinematics.h"
#include "core/pipeline/snapshot.h"

class QVTKOpenGLNativeWidget;
class QToolButton;

namespace ag {
namespace sim {
class World;
}

class SceneView : public QWidget {
  Q_OBJECT

 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  void SetGeometry(const HeadKinematics& kinematics, const ZoomCameraModel& camera);
  // Ground truth to draw (the true objects and the person); nullptr for real data. Not owned; must
  // outlive its use here (SetWorld(nullptr) before it goes).
  void SetWorld(const sim::World* world);
  void ShowSnapshot(const std::shared_ptr<const Snapshot>& snapshot);
  void ResetView();
  // Renders now. ShowSnapshot renders at most at the rate set here (default 15 Hz): software
  // OpenGL (Mesa llvmpipe, as under Xvfb) takes 10-20 ms per frame of this scene.
  void Render();
  void SetMaxRenderRateHz(double hz);

  // For tests: what is shown.
  int CandidateCount() const;
  int FoundCount() const;
  int TrueObjectCount() const;
  bool GazeLineVisible() const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  struct Scene;
  void Retranslate();

  QVTKOpenGLNativeWidget* vtk_widget_;
  QToolButton* reset_button_;
  std::unique_ptr<Scene> scene_;
  HeadKinematics kinematics_;
  ZoomCameraModel camera_ = DefaultZoomCamera();
  const sim::World* world_ = nullptr;
  QTimer* render_timer_;
  bool dirty_ = false;
};

}  // namespace ag
