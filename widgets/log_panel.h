// The log panel: the core logging sink's messages (through the CoreBridge), newest last, with a
// level filter. Keeps the last 5000 lines. GUI thread only.
#pragma once

#include <QComboBox>
#include <QPlainTextEdit>
#include <QWidget>

namespace ag {

class LogPanel : public QWidget {
  Q_OBJECT

 public:
  explicit LogPanel(QWidget* parent = nullptr);
  void Append(int level, const QString& text);
  QString Text() const { return text_->toPlainText(); }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void Retranslate();

  QComboBox* level_;
  QPlainTextEdit* text_;
};

}  // namespace ag
