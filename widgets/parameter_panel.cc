#include "widgets/parameter_panel.h"

#include <QCoreApplication>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QScrollArea>
#include <QVBoxLayout>

#include "core/pipeline/engine_parameters.h"

namespace ag {

ParameterPanel::ParameterPanel(QSettings* settings, QWidget* parent)
    : QWidget(parent), settings_(settings), search_(new QComboBox(this)),
      search_label_(new QLabel(this)), message_(new QLabel(this)), apply_(new QPushButton(this)),
      defaults_(new QPushButton(this)) {
  auto* form = new QFormLayout;
  search_->addItem(QString(), static_cast<int>(SearchMethod::kFast));
  search_->addItem(QString(), static_cast<int>(SearchMethod::kStepping));
  form->addRow(search_label_, search_);
  std::string group;
  for (const ParameterDescriptor& d : EngineParameters()) {
    if (group != d.group) {
      group = d.group;
      auto* header = new QLabel(this);
      QFont f = header->font();
      f.setBold(true);
      header->setFont(f);
      group_labels_[group] = header;
      form->addRow(header);
    }
    auto* spin = new QDoubleSpinBox(this);
    spin->setRange(d.min, d.max);
    spin->setDecimals(d.decimals);
    spin->setSingleStep((d.max - d.min) / 100.0);
    if (*d.unit) spin->setSuffix(QString(" ") + d.unit);
    auto* label = new QLabel(this);
    editors_[d.key] = spin;
    labels_[d.key] = label;
    form->addRow(label, spin);
  }
  auto* inner = new QWidget;
  inner->setLayout(form);
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(inner);
  scroll->setWidgetResizable(true);
  message_->setWordWrap(true);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(apply_);
  buttons->addWidget(defaults_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(scroll, 1);
  layout->addWidget(message_);
  layout->addLayout(buttons);
  connect(apply_, &QPushButton::clicked, this, [this] { Apply(); });
  connect(defaults_, &QPushButton::clicked, this, [this] { RestoreDefaults(); });
  Load();
  Retranslate();
}

QDoubleSpinBox* ParameterPanel::Editor(const std::string& key) const {
  auto it = editors_.find(key);
  return it == editors_.end() ? nullptr : it->second;
}

void ParameterPanel::SetOptions(const EngineOptions& options) {
  options_ = options;
  for (auto& [key, spin] : editors_) {
    const QSignalBlocker block(spin);
    spin->setValue(GetEngineParameter(options_, key));
  }
  search_->setCurrentIndex(options_.behaviour.search == SearchMethod::kFast ? 0 : 1);
}

QString ParameterPanel::Apply() {
  EngineOptions trial = options_;
  trial.behaviour.search = static_cast<SearchMethod>(search_->currentData().toInt());
  for (const auto& [key, spin] : editors_) {
    std::string error;
    if (!SetEngineParameter(&trial, key, spin->value(), &error)) {
      message_->setStyleSheet("color: #c62828;");
      message_->setText(tr("Not applied: %1").arg(QString::fromStdString(error)));
      return message_->text();
    }
  }
  options_ = trial;
  Save();
  message_->setStyleSheet("color: #2e7d32;");
  message_->setText(tr("Applied; used from the next run."));
  emit optionsApplied(options_);
  return QString();
}

void ParameterPanel::RestoreDefaults() {
  SetOptions(EngineOptions());
  Apply();
}

void ParameterPanel::Load() {
  EngineOptions o;
  if (settings_) {
    for (const ParameterDescriptor& d : EngineParameters()) {
      const QString key = QString("parameters/") + d.key;
      if (!settings_->contains(key)) continue;
      bool ok = false;
      const double v = settings_->value(key).toDouble(&ok);
      // A corrupt or out-of-range saved value is ignored (the default stays), never applied.
      if (ok) SetEngineParameter(&o, d.key, v);
    }
    if (settings_->value("parameters/search").toString() == "stepping")
      o.behaviour.search = SearchMethod::kStepping;
  }
  SetOptions(o);
}

void ParameterPanel::Save() const {
  if (!settings_) return;
  for (const ParameterDescriptor& d : EngineParameters())
    settings_->setValue(QString("parameters/") + d.key, GetEngineParameter(options_, d.key));
  settings_->setValue("parameters/search", SearchMethodName(options_.behaviour.search));
  settings_->sync();
}

void ParameterPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QWidget::changeEvent(event);
}

void ParameterPanel::Retranslate() {
  search_label_->setText(tr("Search method"));
  search_->setItemText(0, tr("fast (score from one stereo pair)"));
  search_->setItemText(1, tr("stepping (the paper's, 7.5 mm steps)"));
  for (const ParameterDescriptor& d : EngineParameters()) {
    labels_[d.key]->setText(QCoreApplication::translate("Parameters", d.label));
    group_labels_[d.group]->setText(QCoreApplication::translate("Parameters", d.group));
  }
  apply_->setText(tr("Apply"));
  defaults_->setText(tr("Restore defaults"));
}

}  // namespace ag
