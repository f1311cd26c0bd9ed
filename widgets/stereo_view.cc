#include "widgets/stereo_view.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include <cmath>

namespace ag {

StereoView::StereoView(QWidget* parent)
    : QWidget(parent), left_(new ImageView(this)), right_(new ImageView(this)),
      caption_(new QLabel(this)) {
  auto* images = new QHBoxLayout;
  images->setContentsMargins(0, 0, 0, 0);
  images->addWidget(left_);
  images->addWidget(right_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(images, 1);
  layout->addWidget(caption_);
  caption_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  Retranslate();
}

void StereoView::SetGeometry(const HeadKinematics& kinematics, const ZoomCameraModel& camera,
                             const ZdfOptions& zdf) {
  kinematics_ = kinematics;
  camera_ = camera;
  zdf_ = zdf;
}

void StereoView::ShowSnapshot(const std::shared_ptr<const Snapshot>& snapshot) {
  shown_ = snapshot;
  if (!snapshot) {
    Clear();
    return;
  }
  left_->SetImage(snapshot->left);
  right_->SetImage(snapshot->right);
  const StereoOverlay o = ComputeOverlay(*snapshot, kinematics_, camera_, zdf_, 0.0, 1.2);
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

void StereoView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QWidget::changeEvent(event);
}

void StereoView::Retranslate() {
  left_->SetTitle(tr("Left camera"));
  right_->SetTitle(tr("Right camera"));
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
