// The parameters panel, generated from the engine's parameter descriptors (core/pipeline/
// engine_parameters.h): one spin box per parameter with its range, unit and decimals, grouped,
// plus the search method. Apply validates the whole set (a value out of range or inconsistent
// with the others is refused with the reason), saves it with QSettings, and emits optionsApplied;
// the options take effect when the next run starts. GUI thread only.
#pragma once

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QWidget>

#include <map>
#include <string>

#include "core/pipeline/engine.h"

namespace ag {

class ParameterPanel : public QWidget {
  Q_OBJECT

 public:
  // `settings` not owned; nullptr: no persistence.
  explicit ParameterPanel(QSettings* settings, QWidget* parent = nullptr);

  EngineOptions Options() const { return options_; }
  void SetOptions(const EngineOptions& options);  // shows them (no save, no signal)
  // Validates the editor's values; on success stores, saves and emits. Returns the error if any.
  QString Apply();
  void RestoreDefaults();
  QDoubleSpinBox* Editor(const std::string& key) const;
  QComboBox* SearchBox() const { return search_; }

 signals:
  void optionsApplied(const ag::EngineOptions& options);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void Load();
  void Save() const;
  void Retranslate();

  QSettings* settings_;
  EngineOptions options_;
  QComboBox* search_;
  QLabel* search_label_;
  std::map<std::string, QDoubleSpinBox*> editors_;
  std::map<std::string, QLabel*> labels_;
  std::map<std::string, QLabel*> group_labels_;
  QLabel* message_;
  QPushButton* apply_;
  QPushButton* defaults_;
};

}  // namespace ag
