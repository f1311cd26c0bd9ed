// The engine's tunable parameters, declared once: a descriptor per field (key, label, unit,
// range, and how to reach the field) drives the GUI's parameter editor, its QSettings and JSON
// persistence and validation. Labels are English source texts marked for translation with
// AG_TR_NOOP (lupdate is told it is QT_TRANSLATE_NOOP), translated by the GUI in context
// "Parameters". No Qt here.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/pipeline/engine.h"

// Marks a translatable source text in core/ without Qt: expands to the text.
#define AG_TR_NOOP(context, text) text

namespace ag {

struct ParameterDescriptor {
  const char* key;    // stable, dotted: "behaviour.steady.window_s"; used in settings files
  const char* group;  // translatable group title
  const char* label;  // translatable label
  const char* unit;   // "s", "deg", "m", "px", "" (shown as is)
  double min, max;    // the valid range (inclusive)
  int decimals;       // shown in the editor
  std::function<double&(EngineOptions&)> field;
};

// Every descriptor, in display order.
const std::vector<ParameterDescriptor>& EngineParameters();
const ParameterDescriptor* FindEngineParameter(const std::string& key);

// Sets one parameter; false (options unchanged) when the key is unknown, the value is not finite
// or outside the range, or the options then fail EngineOptions::Check().
bool SetEngineParameter(EngineOptions* options, const std::string& key, double value,
                        std::string* error = nullptr);
double GetEngineParameter(const EngineOptions& options, const std::string& key);

}  // namespace ag
