#include "widgets/face_model_dialog.h"

#include <QEvent>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QMouseEvent>
#include <QPainter>
#include <QVBoxLayout>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/util/check.h"
#include "core/vision/face_model.h"

namespace ag {

namespace {

QImage ToQImage(const cv::Mat& bgr) {
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, bgr.channels() == 1 ? cv::COLOR_GRAY2RGB : cv::COLOR_BGR2RGB);
  return QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888)
      .copy();
}

const char* FeatureLabel(int f) {
  static const char* labels[kNumFaceFeatures] = {
      QT_TRANSLATE_NOOP("ag::FaceModelDialog", "Right eye, outer corner"),
      QT_TRANSLATE_NOOP("ag::FaceModelDialog", "Right eye, inner corner"),
      QT_TRANSLATE_NOOP("ag::FaceModelDialog", "Left eye, inner corner"),
      QT_TRANSLATE_NOOP("ag::FaceModelDialog", "Left eye, outer corner"),
      QT_TRANSLATE_NOOP("ag::FaceModelDialog", "Mouth, right corner"),
      QT_TRANSLATE_NOOP("ag::FaceModelDialog", "Mouth, left corner")};
  return labels[f];
}

const QColor kPointColours[kNumFaceFeatures] = {QColor(255, 80, 80),   QColor(255, 170, 0),
                                                QColor(80, 220, 80),   QColor(0, 200, 255),
                                                QColor(190, 120, 255), QColor(255, 255, 80)};

}  // namespace

FeaturePickView::FeaturePickView(const cv::Mat& image, bool picking, QWidget* parent)
    : QWidget(parent), image_(ToQImage(image)), picking_(picking) {
  setMouseTracking(picking);
  setMinimumSize(sizeHint());
  if (picking) setCursor(Qt::CrossCursor);
}

QSize FeaturePickView::sizeHint() const {
  return QSize(static_cast<int>(image_.width() * scale_),
               static_cast<int>(image_.height() * scale_));
}

QPointF FeaturePickView::ToWidget(const QPointF& p) const {
  return QPointF((p.x() + 0.5) * scale_, (p.y() + 0.5) * scale_);
}

QPointF FeaturePickView::ToImage(const QPointF& w) const {
  return QPointF(w.x() / scale_ - 0.5, w.y() / scale_ - 0.5);
}

void FeaturePickView::SetPoint(int index, std::optional<QPointF> image_px, const QString& label) {
  points_[index] = image_px;
  labels_[index] = label;
  update();
}

void FeaturePickView::SetCurrent(int index) {
  current_ = index;
  update();
}

void FeaturePickView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.drawImage(QRectF(0, 0, image_.width() * scale_, image_.height() * scale_), image_);
  p.setRenderHint(QPainter::Antialiasing);
  for (int i = 0; i < kNumFaceFeatures; ++i) {
    if (!points_[i]) continue;
    const QPointF c = ToWidget(*points_[i]);
    p.setPen(QPen(kPointColours[i], i == current_ ? 2.5 : 1.5));
    p.drawLine(c - QPointF(6, 0), c + QPointF(6, 0));
    p.drawLine(c - QPointF(0, 6), c + QPointF(0, 6));
    p.drawText(c + QPointF(5, -5), labels_[i].isEmpty() ? QString::number(i + 1) : labels_[i]);
  }
  if (picking_ && cursor_) {
    // The magnifier: 8x around the cursor, in the corner away from it.
    const int half = 10, zoom = 8;
    const QPointF at = ToImage(*cursor_);
    const QRect src(static_cast<int>(std::floor(at.x())) - half,
                    static_cast<int>(std::floor(at.y())) - half, 2 * half + 1, 2 * half + 1);
    const int side = (2 * half + 1) * zoom;
    const bool left_half = cursor_->x() < width() / 2.0;
    const QRect dst(left_half ? width() - side - 4 : 4, 4, side, side);
    p.fillRect(dst.adjusted(-2, -2, 2, 2), Qt::black);
    p.drawImage(dst, image_.copy(src));
    p.setPen(QPen(Qt::white, 1));
    const QPointF centre(dst.left() + (at.x() - src.left() + 0.5) * zoom,
                         dst.top() + (at.y() - src.top() + 0.5) * zoom);
    p.drawLine(centre - QPointF(8, 0), centre + QPointF(8, 0));
    p.drawLine(centre - QPointF(0, 8), centre + QPointF(0, 8));
  }
}

void FeaturePickView::mousePressEvent(QMouseEvent* event) {
  if (!picking_ || event->button() != Qt::LeftButton) return;
  // Near a placed point: drag it; else place the current feature here.
  dragging_ = -1;
  double best = 8.0;
  for (int i = 0; i < kNumFaceFeatures; ++i) {
    if (!points_[i]) continue;
    const QPointF d = ToWidget(*points_[i]) - event->pos();
    const double dist = std::hypot(d.x(), d.y());
    if (dist < best) {
      best = dist;
      dragging_ = i;
    }
  }
  const int index = dragging_ >= 0 ? dragging_ : current_;
  if (dragging_ < 0) dragging_ = current_;
  emit pointPlaced(index, ToImage(event->pos()));
}

void FeaturePickView::mouseMoveEvent(QMouseEvent* event) {
  cursor_ = event->pos();
  if (picking_ && dragging_ >= 0 && (event->buttons() & Qt::LeftButton))
    emit pointPlaced(dragging_, ToImage(event->pos()));
  update();
}

void FeaturePickView::mouseReleaseEvent(QMouseEvent*) { dragging_ = -1; }

void FeaturePickView::leaveEvent(QEvent*) {
  cursor_.reset();
  update();
}

FaceModelDialog::FaceModelDialog(const cv::Mat& left, const cv::Mat& right,
                                 const StereoCameras& cameras, QWidget* parent)
    : QDialog(parent), left_(left.clone()), right_(right.clone()), cameras_(cameras) {
  THROW_CHECK_MSG(!left_.empty() && !right_.empty(), "face model dialog: needs a stereo frame");
  left_grey_ = ToGrey(left_);
  right_grey_ = ToGrey(right_);
  setObjectName("face_model_dialog");
  left_view_ = new FeaturePickView(left_, true);
  right_view_ = new FeaturePickView(right_, false);
  left_view_->setObjectName("left_pick_view");
  list_ = new QListWidget;
  for (int f = 0; f < kNumFaceFeatures; ++f) list_->addItem(QString());
  list_->setCurrentRow(0);
  list_->setMinimumWidth(300);
  help_ = new QLabel;
  help_->setWordWrap(true);
  help_->setMaximumWidth(300);
  status_ = new QLabel;
  save_ = new QPushButton;
  close_ = new QPushButton;
  auto* views = new QHBoxLayout;
  views->addWidget(left_view_);
  views->addWidget(right_view_);
  auto* side = new QVBoxLayout;
  side->addWidget(help_);
  side->addWidget(list_);
  side->addWidget(status_);
  side->addWidget(save_);
  side->addWidget(close_);
  auto* top = new QHBoxLayout(this);
  top->addLayout(views);
  top->addLayout(side);
  connect(left_view_, &FeaturePickView::pointPlaced, this,
          [this](int f, QPointF p) { SetFeature(f, p); });
  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row < 0) return;
    current_ = row;
    left_view_->SetCurrent(row);
  });
  connect(save_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save face model"), QString(),
                                                      tr("Face models (*.yml *.yaml)"));
    if (path.isEmpty()) return;
    QString error;
    if (!SaveTo(path, &error)) status_->setText(error);
  });
  connect(close_, &QPushButton::clicked, this, &QDialog::reject);
  Retranslate();
}

StereoFeature FaceModelDialog::MatchPoint(int f) const {
  // The stereo match with the patch the acquisition will cut (0.3 x the eye distance once both
  // outer corners are placed; the smallest patch before).
  FaceAcquisitionOptions options;
  int side = options.min_patch_side_px;
  if (points_[kRightEyeOuter] && points_[kLeftEyeOuter]) {
    const QPointF d = *points_[kLeftEyeOuter] - *points_[kRightEyeOuter];
    side =
        std::max(side, static_cast<int>(options.patch_eye_fraction * std::hypot(d.x(), d.y())) | 1);
  }
  // The eye opening left out once both corners of that eye are placed (as the acquisition does).
  cv::Mat mask;
  const bool right_eye = f == kRightEyeOuter || f == kRightEyeInner;
  const bool left_eye = f == kLeftEyeOuter || f == kLeftEyeInner;
  if ((right_eye && points_[kRightEyeOuter] && points_[kRightEyeInner]) ||
      (left_eye && points_[kLeftEyeOuter] && points_[kLeftEyeInner])) {
    std::array<Eigen::Vector2d, kNumFaceFeatures> px;
    for (int k = 0; k < kNumFaceFeatures; ++k)
      px[k] =
          points_[k] ? Eigen::Vector2d(points_[k]->x(), points_[k]->y()) : Eigen::Vector2d::Zero();
    mask = EyeMask(px, f, side, options);
  }
  StereoFeature m = MatchAlongEpipolar(left_grey_, right_grey_, cameras_,
                                       Eigen::Vector2d(points_[f]->x(), points_[f]->y()), side,
                                       mask, options.min_depth_m, options.max_depth_m, options);
  if (m.right_ncc > -1.5) {
    // Refined with the patch warped as the right camera sees a plane facing the cameras.
    const Eigen::Vector3d mid = cameras_.Midpoint();
    const StereoFeature refined =
        RefineStereoMatch(left_grey_, right_grey_, cameras_, m, (mid - m.point_m).normalized(),
                          side, mask, 2, options);
    if (refined.right_ncc > -1.5) m = refined;
  }
  return m;
}

void FaceModelDialog::SetFeature(int f, const QPointF& px) {
  if (f < 0 || f >= kNumFaceFeatures) return;
  const QPointF clamped(std::clamp(px.x(), 0.0, left_.cols - 1.0),
                        std::clamp(px.y(), 0.0, left_.rows - 1.0));
  points_[f] = clamped;
  // Every placed point is matched again: the patch size follows the outer eye corners and an eye
  // corner's mask needs both corners of its eye.
  for (int k = 0; k < kNumFaceFeatures; ++k)
    if (points_[k]) matches_[k] = MatchPoint(k);
  // On to the next feature still missing.
  if (f == current_) {
    for (int k = 1; k <= kNumFaceFeatures; ++k) {
      const int next = (f + k) % kNumFaceFeatures;
      if (!points_[next]) {
        list_->setCurrentRow(next);
        break;
      }
    }
  }
  Refresh();
}

void FaceModelDialog::Refresh() {
  int placed = 0;
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    left_view_->SetPoint(f, points_[f]);
    QString text = tr(FeatureLabel(f));
    if (points_[f]) {
      ++placed;
      const StereoFeature& m = *matches_[f];
      if (m.right_ncc > -1.5) {
        right_view_->SetPoint(f, QPointF(m.right_px.x(), m.right_px.y()),
                              QString::number(m.right_ncc, 'f', 2));
        text += "  " + tr("correlation %1").arg(m.right_ncc, 0, 'f', 2);
      } else {
        right_view_->SetPoint(f, std::nullopt);
        text += "  " + tr("no stereo match");
      }
    }
    list_->item(f)->setText(text);
  }
  save_->setEnabled(placed == kNumFaceFeatures);
  status_->setText(tr("%1 of 6 features placed").arg(placed));
}

bool FaceModelDialog::SaveTo(const QString& path, QString* error) {
  std::array<Eigen::Vector2d, kNumFaceFeatures> px;
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    if (!points_[f]) {
      *error = tr("Place all six features first.");
      return false;
    }
    px[f] = Eigen::Vector2d(points_[f]->x(), points_[f]->y());
  }
  const FaceAcquisition a = AcquireFaceModelAt(left_, right_, cameras_, px, cv::Rect(), "manual");
  if (!a.model) {
    *error = tr("The model could not be built: %1").arg(QString::fromStdString(a.error));
    return false;
  }
  try {
    SaveFaceModel(*a.model, path.toStdString());
  } catch (const std::exception& e) {
    *error = tr("The model could not be saved: %1").arg(QString::fromUtf8(e.what()));
    return false;
  }
  status_->setText(tr("Saved %1").arg(path));
  return true;
}

void FaceModelDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QDialog::changeEvent(event);
}

void FaceModelDialog::Retranslate() {
  setWindowTitle(tr("Face model"));
  help_->setText(
      tr("Click each feature in the left image (drag a point to adjust it). The right "
         "image shows its stereo match and correlation."));
  save_->setText(tr("Save..."));
  close_->setText(tr("Close"));
  Refresh();
}

}  // namespace ag
