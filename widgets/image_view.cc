#include "widgets/image_view.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace ag {

QColor ScoreColour(double score, double lo, double hi) {
  const double t = hi > lo ? std::clamp((score - lo) / (hi - lo), 0.0, 1.0) : 1.0;
  return QColor::fromHsvF((1.0 - t) * 240.0 / 360.0, 1.0, 1.0);
}

ImageView::ImageView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(160, 120);
  setMouseTracking(false);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void ImageView::SetImage(const cv::Mat& image) {
  if (image.empty()) {
    image_ = QImage();
  } else {
    cv::Mat rgb;
    if (image.channels() == 1) {
      cv::cvtColor(image, rgb, cv::COLOR_GRAY2RGB);
    } else {
      cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB);
    }
    image_ = QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888)
                 .copy();
  }
  update();
}

void ImageView::SetOverlay(const ImageOverlay& overlay, double score_min, double score_max) {
  overlay_ = overlay;
  have_overlay_ = true;
  score_min_ = score_min;
  score_max_ = score_max;
  update();
}

void ImageView::ClearOverlay() {
  overlay_ = ImageOverlay();
  have_overlay_ = false;
  update();
}

void ImageView::SetTitle(const QString& title) {
  title_ = title;
  update();
}

void ImageView::ResetView() {
  zoom_ = 1.0;
  pan_px_ = QPointF();
  update();
}

double ImageView::FitScale() const {
  if (image_.isNull()) return 1.0;
  return std::min(width() / double(image_.width()), height() / double(image_.height()));
}

QPointF ImageView::ToWidget(const QPointF& p) const {
  const double s = FitScale() * zoom_;
  const QSizeF shown(image_.width() * s, image_.height() * s);
  const QPointF origin((width() - shown.width()) / 2.0, (height() - shown.height()) / 2.0);
  return origin + pan_px_ + p * s;
}

void ImageView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(30, 30, 30));
  if (!image_.isNull()) {
    const QPointF top_left = ToWidget(QPointF(0, 0));
    const QPointF bottom_right = ToWidget(QPointF(image_.width(), image_.height()));
    painter.setRenderHint(QPainter::SmoothPixmapTransform, zoom_ < 2.0);
    painter.drawImage(QRectF(top_left, bottom_right), image_);
    painter.save();
    painter.setClipRect(QRectF(top_left, bottom_right));
    if (have_overlay_) DrawOverlay(&painter);
    painter.restore();
  } else {
    painter.setPen(Qt::lightGray);
    painter.drawText(rect(), Qt::AlignCenter, tr("No image"));
  }
  if (!title_.isEmpty()) {
    painter.setPen(Qt::white);
    painter.drawText(rect().adjusted(6, 4, -6, -4), Qt::AlignLeft | Qt::AlignTop, title_);
  }
}

void ImageView::DrawOverlay(QPainter* painter) const {
  painter->setRenderHint(QPainter::Antialiasing, true);
  const double s = FitScale() * zoom_;
  auto at = [this](const Eigen::Vector2d& p) { return ToWidget(QPointF(p.x(), p.y())); };
  // Fovea circle (eq 7's region) about the image centre.
  painter->setPen(QPen(QColor(255, 255, 0, 160), 1.0, Qt::DashLine));
  painter->setBrush(Qt::NoBrush);
  painter->drawEllipse(at(overlay_.fovea_centre_px), overlay_.fovea_radius_px * s,
                       overlay_.fovea_radius_px * s);
  if (overlay_.gaze_line_px.size() >= 2) {
    QPainterPath path(at(overlay_.gaze_line_px.front()));
    for (std::size_t i = 1; i < overlay_.gaze_line_px.size(); ++i)
      path.lineTo(at(overlay_.gaze_line_px[i]));
    painter->setPen(QPen(QColor(0, 255, 255), 1.5));
    painter->drawPath(path);
  }
  // Attention: the particles (yellow) and their centroid (magenta when a person is present).
  painter->setPen(Qt::NoPen);
  painter->setBrush(QColor(255, 230, 0, 150));
  for (const auto& p : overlay_.particles_px) painter->drawEllipse(at(p), 1.2, 1.2);
  if (overlay_.attention_px) {
    painter->setPen(QPen(overlay_.person_present ? QColor(255, 0, 255) : QColor(120, 120, 255), 2));
    painter->setBrush(Qt::NoBrush);
    painter->drawEllipse(at(*overlay_.attention_px), 7.0, 7.0);
    painter->drawText(at(*overlay_.attention_px) + QPointF(9, -9),
                      QString("p_o %1").arg(overlay_.p_o, 0, 'f', 2));
  }
  painter->setPen(Qt::NoPen);
  for (const auto& [px, score] : overlay_.candidates_px) {
    painter->setBrush(ScoreColour(score, score_min_, score_max_));
    painter->drawEllipse(at(px), 2.5, 2.5);
  }
  if (overlay_.face_px) {
    painter->setPen(QPen(QColor(255, 170, 0), 1.5));
    painter->setBrush(Qt::NoBrush);
    const QPointF c = at(*overlay_.face_px);
    painter->drawRect(QRectF(c - QPointF(8, 8), QSizeF(16, 16)));
  }
  // The face tracker's features: crosses coloured by weight (green used by the fit with high
  // correlations, through yellow, to red unused), dashed while the track is not yet confirmed;
  // the pupils as small cyan circles.
  for (const auto& [px, weight] : overlay_.face_features_px) {
    const double w = std::clamp(weight, 0.0, 1.0);
    const QColor colour = w <= 0 ? QColor(255, 40, 40) : QColor::fromHsvF(w / 3.0, 1.0, 1.0);
    painter->setPen(QPen(colour, 1.5, overlay_.face_tracked ? Qt::SolidLine : Qt::DashLine));
    const QPointF c = at(px);
    painter->drawLine(c - QPointF(4, 4), c + QPointF(4, 4));
    painter->drawLine(c - QPointF(4, -4), c + QPointF(4, -4));
  }
  painter->setPen(QPen(QColor(0, 220, 255), 1.2));
  painter->setBrush(Qt::NoBrush);
  for (const auto& p : overlay_.pupils_px) painter->drawEllipse(at(p), 3.0, 3.0);
  for (const auto& p : overlay_.found_px) {
    painter->setPen(QPen(QColor(0, 255, 0), 2.5));
    painter->setBrush(Qt::NoBrush);
    painter->drawEllipse(at(p), 9.0, 9.0);
  }
  if (!overlay_.board_corners_px.empty()) {
    const QColor colour = overlay_.board_found ? QColor(0, 230, 90) : QColor(255, 60, 60);
    QPainterPath path(at(overlay_.board_corners_px.front()));
    for (std::size_t i = 1; i < overlay_.board_corners_px.size(); ++i)
      path.lineTo(at(overlay_.board_corners_px[i]));
    painter->setPen(QPen(QColor(colour.red(), colour.green(), colour.blue(), 110), 1.0));
    painter->setBrush(Qt::NoBrush);
    painter->drawPath(path);
    painter->setPen(QPen(colour, 1.5));
    for (const auto& p : overlay_.board_corners_px) painter->drawEllipse(at(p), 2.5, 2.5);
  }
  if (overlay_.fixation_px) {
    const QPointF c = at(*overlay_.fixation_px);
    painter->setPen(QPen(QColor(255, 60, 60), 1.5));
    painter->drawLine(c - QPointF(7, 0), c + QPointF(7, 0));
    painter->drawLine(c - QPointF(0, 7), c + QPointF(0, 7));
  }
}

void ImageView::wheelEvent(QWheelEvent* event) {
  if (image_.isNull()) return;
  const double factor = std::pow(1.0015, event->angleDelta().y());
  const double new_zoom = std::clamp(zoom_ * factor, 1.0, 16.0);
  // Keep the image point under the cursor where it is.
  const QPointF cursor = event->position();
  const QPointF image_pt = (cursor - ToWidget(QPointF(0, 0))) / (FitScale() * zoom_);
  zoom_ = new_zoom;
  if (zoom_ == 1.0) {
    pan_px_ = QPointF();
  } else {
    pan_px_ += cursor - ToWidget(image_pt);
  }
  update();
  event->accept();
}

void ImageView::mousePressEvent(QMouseEvent* event) { drag_start_ = event->pos(); }

void ImageView::mouseMoveEvent(QMouseEvent* event) {
  if (!(event->buttons() & Qt::LeftButton) || zoom_ == 1.0) return;
  pan_px_ += event->pos() - drag_start_;
  drag_start_ = event->pos();
  update();
}

void ImageView::mouseDoubleClickEvent(QMouseEvent*) { ResetView(); }

}  // namespace ag
