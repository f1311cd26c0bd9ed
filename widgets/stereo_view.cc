#include "widgets/stereo_view.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace ag {

StereoView::StereoView(QWidget* parent)
    : QWidget(parent),
      left_(new ImageView(this)),
      right_(new ImageView(this)),
      caption_(new QLabel(this)),
      layer_(new QComboBox(this)) {
  layer_->addItems({QString(), QString(), QString()});
  auto* images = new QHBoxLayout;
  images->setContentsMargins(0, 0, 0, 0);
  images->addWidget(left_);
  images->addWidget(right_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(images, 1);
  auto* bottom = new QHBoxLayout;
  bottom->setContentsMargins(0, 0, 0, 0);
  bottom->addWidget(caption_, 1);
  bottom->addWidget(layer_);
  layout->addLayout(bottom);
  connect(layer_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          [this](int) { ShowSnapshot(shown_); });
  caption_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  Retranslate();
}

void StereoView::SetGeometry(const HeadKinematics& kinematics, const StereoZoomCamera& cameras,
                             const ZdfOptions& zdf) {
  kinematics_ = kinematics;
  cameras_ = cameras;
  zdf_ = zdf;
}

void StereoView::ShowSnapshot(const std::shared_ptr<const Snapshot>& snapshot) {
  shown_ = snapshot;
  if (!snapshot) {
    Clear();
    return;
  }
  const cv::Mat left_map = LayerImage(*snapshot, CurrentLayer(), true);
  const cv::Mat right_map = LayerImage(*snapshot, CurrentLayer(), false);
  left_->SetImage(left_map.empty() ? snapshot->left : left_map);
  right_->SetImage(right_map.empty() ? snapshot->right : right_map);
  const StereoOverlay o = ComputeOverlay(*snapshot, kinematics_, cameras_, zdf_, 0.0, 1.2);
  left_->SetOverlay(o.left, o.score_min, o.score_max);
  right_->SetOverlay(o.right, o.score_min, o.score_max);
  Retranslate();
}

void StereoView::Clear() {
  shown_.reset();
  left_->SetImage(cv::Mat());
  right_->SetImage(cv::Mat());
  left_->ClearOverlay();
  right_->ClearOverlay();
  Retranslate();
}

QString StereoView::Caption() const { return caption_->text(); }

void StereoView::SetLayer(Layer layer) { layer_->setCurrentIndex(static_cast<int>(layer)); }

cv::Mat StereoView::LayerImage(const Snapshot& s, Layer layer, bool left) {
  if (layer == Layer::kImages || !s.person) return cv::Mat();
  const cv::Mat& grid = layer == Layer::kSkin
                            ? (left ? s.person->left_skin : s.person->right_skin)
                            : (left ? s.person->left_motion : s.person->right_motion);
  const cv::Mat& image = left ? s.left : s.right;
  if (grid.empty() || grid.type() != CV_32F || image.empty()) return cv::Mat();
  cv::Mat bytes, big, out;
  cv::Mat clipped = cv::min(cv::max(grid, 0.0), 1.0);
  clipped.convertTo(bytes, CV_8U, 255.0);
  cv::resize(bytes, big, image.size(), 0, 0, cv::INTER_NEAREST);
  cv::applyColorMap(big, out, cv::COLORMAP_INFERNO);
  return out;
}

void StereoView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QWidget::changeEvent(event);
}

void StereoView::Retranslate() {
  left_->SetTitle(tr("Left camera"));
  right_->SetTitle(tr("Right camera"));
  layer_->setItemText(0, tr("Camera images"));
  layer_->setItemText(1, tr("Skin probability p_s"));
  layer_->setItemText(2, tr("Motion evidence p_m"));
  layer_->setToolTip(
      tr("What the stereo view shows: the camera images or the attention "
         "evidence of each camera"));
  if (!shown_) {
    caption_->setText(tr("No frame yet"));
    return;
  }
  const Snapshot& s = *shown_;
  auto deg = [](double rad) { return QString::number(rad * 180.0 / M_PI, 'f', 1); };
  caption_->setText(
      tr("t %1 s  frame %2  pan %3°  tilt %4°  vergence %5° / %6°  zoom %7x  "
         "grab %8 ms  behaviour %9 ms")
          .arg(QString::number(s.t_s, 'f', 2))
          .arg(s.frame)
          .arg(deg(s.joints.pan_rad), deg(s.joints.tilt_rad), deg(s.joints.left_vergence_rad),
               deg(s.joints.right_vergence_rad))
          .arg(QString::number(s.zoom, 'f', 1))
          .arg(QString::number(s.grab_ms, 'f', 1), QString::number(s.behaviour_ms, 'f', 1)));
}

}  // namespace ag
