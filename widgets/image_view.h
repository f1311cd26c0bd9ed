// One camera image with the stereo overlay drawn over it (fovea circle, fixation target, gaze
// line, candidates coloured by score, found objects, face, a calibration board's corners). Mouse
// wheel zooms about the cursor, dragging pans, a double click fits the image again. GUI thread
// only.
#pragma once

#include <QImage>
#include <QPointF>
#include <QWidget>

#include <opencv2/core.hpp>

#include "core/pipeline/overlay.h"

namespace ag {

class ImageView : public QWidget {
  Q_OBJECT

 public:
  explicit ImageView(QWidget* parent = nullptr);

  // `image` BGR 8-bit (it is converted, not kept); an empty image clears the view.
  void SetImage(const cv::Mat& image);
  void SetOverlay(const ImageOverlay& overlay, double score_min, double score_max);
  void ClearOverlay();
  void SetTitle(const QString& title);

  const QImage& Image() const { return image_; }
  const ImageOverlay& Overlay() const { return overlay_; }
  double ViewZoom() const { return zoom_; }
  void ResetView();
  // Widget position of an image pixel at the present zoom and pan.
  QPointF ToWidget(const QPointF& image_px) const;

  QSize sizeHint() const override { return {330, 250}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

 private:
  double FitScale() const;
  void DrawOverlay(class QPainter* painter) const;

  QImage image_;
  ImageOverlay overlay_;
  bool have_overlay_ = false;
  double score_min_ = 0.0, score_max_ = 1.0;
  QString title_;
  double zoom_ = 1.0;  // on top of the fit
  QPointF pan_px_;     // widget px
  QPointF drag_start_;
};

// The colour of a score between lo and hi: blue (low) through green to red (high).
QColor ScoreColour(double score, double lo, double hi);

}  // namespace ag
