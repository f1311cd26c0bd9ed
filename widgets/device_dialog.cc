#include "widgets/device_dialog.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QImage>
#include <QMetaObject>
#include <QPixmap>
#include <QPointer>
#include <QVBoxLayout>

#include <opencv2/imgproc.hpp>

namespace ag {

DeviceDialog::DeviceDialog(const QStringList& extra_ports, QWidget* parent)
    : QDialog(parent),
      extra_ports_(extra_ports),
      ports_(new QListWidget(this)),
      cameras_(new QListWidget(this)),
      port_(new QLineEdit(this)),
      baud_(new QComboBox(this)),
      zoom_baud_(new QComboBox(this)),
      ids_(new QLineEdit(QStringLiteral("1,2,3,4"), this)),
      camera_(new QLineEdit(this)),
      refresh_(new QPushButton(tr("Refresh"), this)),
      ping_(new QPushButton(tr("Ping servos"), this)),
      zoom_(new QPushButton(tr("Move zoom"), this)),
      grab_(new QPushButton(tr("Grab frame"), this)),
      result_(new QPlainTextEdit(this)),
      preview_(new QLabel(this)) {
  setWindowTitle(tr("Devices"));
  for (int b : {9600, 57600, 115200, 1000000, 2000000, 3000000, 4000000})
    baud_->addItem(QString::number(b), b);
  baud_->setCurrentIndex(3);
  for (int b : {9600, 19200, 38400}) zoom_baud_->addItem(QString::number(b), b);
  port_->setPlaceholderText(tr("/dev/ttyUSB0, or an emulator's link"));
  camera_->setPlaceholderText(tr("/dev/video0, a device index, or a video file"));
  auto* serial = new QGroupBox(tr("Serial ports (servos, zoom camera)"), this);
  auto* serial_form = new QFormLayout;
  serial_form->addRow(tr("Port"), port_);
  serial_form->addRow(tr("Servo baud rate"), baud_);
  serial_form->addRow(tr("Servo IDs"), ids_);
  serial_form->addRow(tr("Zoom baud rate"), zoom_baud_);
  auto* serial_buttons = new QHBoxLayout;
  serial_buttons->addWidget(ping_);
  serial_buttons->addWidget(zoom_);
  auto* serial_layout = new QVBoxLayout(serial);
  serial_layout->addWidget(ports_);
  serial_layout->addLayout(serial_form);
  serial_layout->addLayout(serial_buttons);
  auto* video = new QGroupBox(tr("Cameras"), this);
  auto* video_layout = new QVBoxLayout(video);
  video_layout->addWidget(cameras_);
  video_layout->addWidget(camera_);
  video_layout->addWidget(grab_);
  preview_->setMinimumSize(160, 120);
  preview_->setAlignment(Qt::AlignCenter);
  video_layout->addWidget(preview_);
  auto* groups = new QHBoxLayout;
  groups->addWidget(serial, 1);
  groups->addWidget(video, 1);
  result_->setReadOnly(true);
  result_->setMaximumBlockCount(500);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(groups);
  layout->addWidget(result_);
  layout->addWidget(refresh_, 0, Qt::AlignRight);
  connect(ports_, &QListWidget::currentTextChanged, port_, &QLineEdit::setText);
  connect(cameras_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
    if (item) camera_->setText(item->data(Qt::UserRole).toString());
  });
  connect(refresh_, &QPushButton::clicked, this, &DeviceDialog::Refresh);
  connect(ping_, &QPushButton::clicked, this, [this] {
    std::vector<int> ids;
    bool valid = true;
    for (const QString& part : ids_->text().split(',', Qt::SkipEmptyParts)) {
      bool ok = false;
      const int id = part.trimmed().toInt(&ok);
      valid &= ok;
      ids.push_back(id);
    }
    if (!valid || ids.empty()) {
      result_->appendPlainText(tr("Servo IDs: a list such as 1,2,3,4"));
      return;
    }
    const std::string port = port_->text().trimmed().toStdString();
    const int baud = baud_->currentData().toInt();
    Run(tr("ping servos %1 on %2 at %3 baud").arg(ids_->text(), port_->text()).arg(baud),
        [port, baud, ids] { return PingServos(port, baud, ids); });
  });
  connect(zoom_, &QPushButton::clicked, this, [this] {
    const std::string port = port_->text().trimmed().toStdString();
    const int baud = zoom_baud_->currentData().toInt();
    Run(tr("move the zoom on %1 at %2 baud").arg(port_->text()).arg(baud),
        [port, baud] { return TestZoom(port, baud); });
  });
  connect(grab_, &QPushButton::clicked, this, [this] {
    const std::string device = camera_->text().trimmed().toStdString();
    Run(tr("grab a frame from %1").arg(camera_->text()),
        [device] { return GrabFrame(device); });
  });
  connect(port_, &QLineEdit::textChanged, this, [this] { UpdateEnabled(); });
  connect(camera_, &QLineEdit::textChanged, this, [this] { UpdateEnabled(); });
  Refresh();
  UpdateEnabled();
  resize(760, 560);
}

DeviceDialog::~DeviceDialog() {
  if (worker_.joinable()) worker_.join();
}

void DeviceDialog::Refresh() {
  std::vector<std::string> extra;
  for (const QString& p : extra_ports_) extra.push_back(p.toStdString());
  ports_->clear();
  for (const std::string& p : ListSerialPorts(extra)) ports_->addItem(QString::fromStdString(p));
  cameras_->clear();
  for (const CameraDeviceInfo& c : ListCameras()) {
    auto* item = new QListWidgetItem(
        QStringLiteral("%1 (%2)").arg(QString::fromStdString(c.path), QString::fromStdString(c.name)));
    item->setData(Qt::UserRole, QString::fromStdString(c.path));
    cameras_->addItem(item);
  }
  result_->appendPlainText(tr("%n serial port(s) and", "", ports_->count()) + " " +
                           tr("%n camera(s) found", "", cameras_->count()));
}

void DeviceDialog::Run(const QString& what, std::function<ProbeResult()> test) {
  if (busy_) return;
  if (worker_.joinable()) worker_.join();
  busy_ = true;
  UpdateEnabled();
  result_->appendPlainText(QStringLiteral("> ") + what);
  QPointer<DeviceDialog> self(this);
  worker_ = std::thread([self, test = std::move(test)] {
    const ProbeResult result = test();
    // The dialog waits for this thread in its destructor; a result posted while it is being
    // destroyed is dropped by Qt with the object's pending events (and the QPointer checks).
    QMetaObject::invokeMethod(
        self.data(),
        [self, result] {
          if (self) self->Finish(result);
        },
        Qt::QueuedConnection);
  });
}

void DeviceDialog::Finish(const ProbeResult& result) {
  busy_ = false;
  const QString message = QString::fromStdString(result.message);
  result_->appendPlainText(message);
  result_->appendPlainText(result.ok ? tr("OK") : tr("FAILED"));
  if (!result.image.empty()) {
    cv::Mat rgb;
    const int channels = result.image.channels();
    cv::cvtColor(result.image, rgb,
                 channels == 1   ? cv::COLOR_GRAY2RGB
                 : channels == 4 ? cv::COLOR_BGRA2RGB
                                 : cv::COLOR_BGR2RGB);
    const QImage image(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step),
                       QImage::Format_RGB888);
    preview_->setPixmap(QPixmap::fromImage(image.copy()).scaled(
        320, 240, Qt::KeepAspectRatio, Qt::SmoothTransformation));
  }
  UpdateEnabled();
  emit testFinished(result.ok, message);
}

void DeviceDialog::UpdateEnabled() {
  const bool port = !port_->text().trimmed().isEmpty();
  ping_->setEnabled(!busy_ && port);
  zoom_->setEnabled(!busy_ && port);
  grab_->setEnabled(!busy_ && !camera_->text().trimmed().isEmpty());
  refresh_->setEnabled(!busy_);
}

}  // namespace ag
