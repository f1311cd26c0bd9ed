#include "widgets/log_panel.h"

#include <QDateTime>
#include <QEvent>
#include <QVBoxLayout>

namespace ag {

LogPanel::LogPanel(QWidget* parent)
    : QWidget(parent), level_(new QComboBox(this)), text_(new QPlainTextEdit(this)) {
  for (int i = 0; i < 4; ++i) level_->addItem(QString(), i);
  level_->setCurrentIndex(1);
  text_->setReadOnly(true);
  text_->setMaximumBlockCount(5000);
  text_->setFont(QFont("monospace"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(level_);
  layout->addWidget(text_, 1);
  Retranslate();
}

void LogPanel::Append(int level, const QString& text) {
  if (level < level_->currentData().toInt()) return;
  static const char* kTags[] = {"D", "I", "W", "E"};
  const QString line = QString("%1 %2 %3")
                           .arg(QTime::currentTime().toString("HH:mm:ss.zzz"))
                           .arg(kTags[std::clamp(level, 0, 3)], text);
  text_->appendPlainText(line);
}

void LogPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QWidget::changeEvent(event);
}

void LogPanel::Retranslate() {
  level_->setItemText(0, tr("Debug and above"));
  level_->setItemText(1, tr("Info and above"));
  level_->setItemText(2, tr("Warnings and errors"));
  level_->setItemText(3, tr("Errors only"));
}

}  // namespace ag
