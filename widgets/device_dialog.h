// The device dialog (Tools > Devices...): the serial ports and V4L2 cameras found on this machine
// (and the ports of the head file last opened), with a test per device: ping the servos (at a baud
// rate, for a list of IDs), move the zoom of a VISCA camera and back, grab a frame from a camera
// or a video file. Each test runs on a worker thread (core/pipeline/device_probe.h) and its result,
// naming the device and what happened, appears in the dialog; the window stays live meanwhile.
#pragma once

#include <QComboBox>
#include <QDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>

#include <functional>
#include <thread>

#include "core/pipeline/device_probe.h"

namespace ag {

class DeviceDialog : public QDialog {
  Q_OBJECT

 public:
  // `extra_ports`: ports to list even when they are not USB adapters (a head file's, a pty).
  explicit DeviceDialog(const QStringList& extra_ports = {}, QWidget* parent = nullptr);
  ~DeviceDialog() override;  // waits for a test in progress (each is bounded: a few seconds)

  void Refresh();
  QLineEdit* PortEdit() { return port_; }
  QLineEdit* IdsEdit() { return ids_; }
  QComboBox* BaudBox() { return baud_; }
  QComboBox* ZoomBaudBox() { return zoom_baud_; }
  QLineEdit* CameraEdit() { return camera_; }
  QPushButton* PingButton() { return ping_; }
  QPushButton* ZoomButton() { return zoom_; }
  QPushButton* GrabButton() { return grab_; }
  QListWidget* Ports() { return ports_; }
  QListWidget* Cameras() { return cameras_; }
  QString ResultText() const { return result_->toPlainText(); }
  bool Busy() const { return busy_; }

 signals:
  void testFinished(bool ok, const QString& message);

 private:
  void Run(const QString& what, std::function<ProbeResult()> test);
  void Finish(const ProbeResult& result);
  void UpdateEnabled();

  QStringList extra_ports_;
  QListWidget* ports_;
  QListWidget* cameras_;
  QLineEdit* port_;
  QComboBox* baud_;
  QComboBox* zoom_baud_;
  QLineEdit* ids_;
  QLineEdit* camera_;
  QPushButton *refresh_, *ping_, *zoom_, *grab_;
  QPlainTextEdit* result_;
  QLabel* preview_;
  bool busy_ = false;
  std::thread worker_;
};

}  // namespace ag
