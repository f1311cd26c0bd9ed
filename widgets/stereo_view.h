// The live stereo pair: left and right ImageViews with the overlay of each frame, and a caption
// with the frame's time, joints and per-stage timings. GUI thread only.
#pragma once

#include <QLabel>
#include <QWidget>

#include <memory>

#include "core/geometry/camera_model.h"
#include "core/geometry/head_kinematics.h"
#include "core/pipeline/snapshot.h"
#include "widgets/image_view.h"

namespace ag {

class StereoView : public QWidget {
  Q_OBJECT

 public:
  explicit StereoView(QWidget* parent = nullptr);

  void SetGeometry(const HeadKinematics& kinematics, const ZoomCameraModel& camera,
                   const ZdfOptions& zdf);
  void ShowSnapshot(const std::shared_ptr<const Snapshot>& snapshot);
  void Clear();

  ImageView* Left() { return left_; }
  ImageView* Right() { return right_; }
  QString Caption() const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void Retranslate();

  ImageView* left_;
  ImageView* right_;
  QLabel* caption_;
  HeadKinematics kinematics_;
  ZoomCameraModel camera_ = DefaultZoomCamera();
  ZdfOptions zdf_;
  std::shared_ptr<const Snapshot> shown_;
};

}  // namespace ag
