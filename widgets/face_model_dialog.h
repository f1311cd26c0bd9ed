// Manual face-model acquisition (issue 7): a frozen stereo frame; the operator clicks the six
// features in the left image (a magnifier follows the cursor; a click near a placed point drags
// it), sees each one's stereo match and correlation in the right image as soon as it is placed,
// and saves the model (core/vision/face_acquisition.h with "manual", face_model.h files).
// GUI thread only.
#pragma once

#include <QDialog>
#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QWidget>

#include <array>
#include <optional>

#include <opencv2/core.hpp>

#include "core/geometry/stereo_cameras.h"
#include "core/vision/face_acquisition.h"

namespace ag {

// One image shown at a fixed scale with numbered points; in picking mode clicks place or drag
// them. GUI thread only.
class FeaturePickView : public QWidget {
  Q_OBJECT

 public:
  FeaturePickView(const cv::Mat& image, bool picking, QWidget* parent = nullptr);
  void SetPoint(int index, std::optional<QPointF> image_px, const QString& label = QString());
  void SetCurrent(int index);
  // Widget position of an image pixel, and back.
  QPointF ToWidget(const QPointF& image_px) const;
  QPointF ToImage(const QPointF& widget_px) const;
  QSize sizeHint() const override;

 signals:
  void pointPlaced(int index, QPointF image_px);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  QImage image_;
  bool picking_;
  double scale_ = 2.0;
  std::array<std::optional<QPointF>, kNumFaceFeatures> points_;
  std::array<QString, kNumFaceFeatures> labels_;
  int current_ = 0;
  int dragging_ = -1;
  std::optional<QPointF> cursor_;  // widget px, for the magnifier
};

class FaceModelDialog : public QDialog {
  Q_OBJECT

 public:
  FaceModelDialog(const cv::Mat& left, const cv::Mat& right, const StereoCameras& cameras,
                  QWidget* parent = nullptr);

  // Places (or moves) a feature and stereo-matches it at once.
  void SetFeature(int feature, const QPointF& left_px);
  const std::optional<StereoFeature>& Match(int feature) const { return matches_[feature]; }
  // Acquires the model from the six points and saves it; false with `error` set when a point is
  // missing, the acquisition fails or the file cannot be written.
  bool SaveTo(const QString& path, QString* error);
  FeaturePickView* LeftView() { return left_view_; }
  int Current() const { return current_; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void Retranslate();
  void Refresh();
  StereoFeature MatchPoint(int feature) const;

  cv::Mat left_, right_, left_grey_, right_grey_;
  StereoCameras cameras_;
  std::array<std::optional<QPointF>, kNumFaceFeatures> points_;
  std::array<std::optional<StereoFeature>, kNumFaceFeatures> matches_;
  int current_ = 0;
  FeaturePickView* left_view_;
  FeaturePickView* right_view_;
  QListWidget* list_;
  QLabel* help_;
  QLabel* status_;
  QPushButton* save_;
  QPushButton* close_;
};

}  // namespace ag
