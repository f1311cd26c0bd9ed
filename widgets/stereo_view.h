// The live stereo pair: left and right ImageViews with the overlay of each frame, and a caption
// with the frame's time, joints and per-stage timings. A selector shows, instead of the camera
// images, the attention evidence of each camera: skin probability p_s or motion evidence p_m (the
// flow grid, colour-mapped, 0 black to 1 yellow), with the same overlay. GUI thread only.
#pragma once

#include <QComboBox>
#include <QLabel>
#include <QWidget>

#include <memory>

#include "core/geometry/head_kinematics.h"
#include "core/geometry/stereo_zoom_camera.h"
#include "core/pipeline/snapshot.h"
#include "widgets/image_view.h"

namespace ag {

class StereoView : public QWidget {
  Q_OBJECT

 public:
  enum class Layer { kImages = 0, kSkin = 1, kMotion = 2 };

  explicit StereoView(QWidget* parent = nullptr);

  void SetGeometry(const HeadKinematics& kinematics, const StereoZoomCamera& cameras,
                   const ZdfOptions& zdf);
  void ShowSnapshot(const std::shared_ptr<const Snapshot>& snapshot);
  void Clear();

  ImageView* Left() { return left_; }
  ImageView* Right() { return right_; }
  QString Caption() const;
  void SetLayer(Layer layer);
  Layer CurrentLayer() const { return static_cast<Layer>(layer_->currentIndex()); }
  // The map shown for a layer (BGR, the image size); empty for kImages or without attention data.
  static cv::Mat LayerImage(const Snapshot& snapshot, Layer layer, bool left);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void Retranslate();

  ImageView* left_;
  ImageView* right_;
  QLabel* caption_;
  QComboBox* layer_;
  HeadKinematics kinematics_;
  StereoZoomCamera cameras_ = DefaultZoomCamera();
  ZdfOptions zdf_;
  std::shared_ptr<const Snapshot> shown_;
};

}  // namespace ag
