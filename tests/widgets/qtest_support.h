// Shared by the widget tests: a main that sets the OpenGL format VTK needs before the application
// exists and isolates QSettings (QStandardPaths test mode), and synthetic snapshots.
#pragma once

#include <QApplication>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>
#include <QtTest/QtTest>

#include <memory>

#include <opencv2/core.hpp>

#include "core/pipeline/snapshot.h"

#define AG_QTEST_MAIN(TestClass)                                              \
  int main(int argc, char** argv) {                                           \
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat()); \
    QApplication app(argc, argv);                                             \
    QStandardPaths::setTestModeEnabled(true);                                 \
    TestClass test;                                                           \
    return QTest::qExec(&test, argc, argv);                                   \
  }

namespace ag::testing {

// A frame as the engine would publish it: grey images with a white square at (x, y), the given
// state, sigmas and NCC.
inline std::shared_ptr<Snapshot> MakeSnapshot(std::uint64_t frame, double t_s,
                                              BehaviourState state, std::optional<double> zdf,
                                              double sigma_yaw = 2.0, double sigma_pitch = 3.0,
                                              bool steady = false) {
  auto s = std::make_shared<Snapshot>();
  s->frame = frame;
  s->t_s = t_s;
  s->left = cv::Mat(240, 320, CV_8UC3, cv::Scalar(80, 80, 80));
  s->right = cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
  s->left(cv::Rect(100, 100, 20, 20)).setTo(cv::Scalar(255, 255, 255));
  s->state = state;
  s->zdf = zdf;
  s->sigma.t_s = t_s;
  s->sigma.sigma_yaw_deg = sigma_yaw;
  s->sigma.sigma_pitch_deg = sigma_pitch;
  s->sigma.steady = steady;
  return s;
}

}  // namespace ag::testing
