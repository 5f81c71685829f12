#pragma once
// The sensor spec presets built into the program (resources/presets, embedded under
// :/presets by the imucal::resources library).

#include <QString>
#include <vector>

#include "imucal/model/sensor_spec.h"

namespace imucal::widgets {

struct Preset {
  QString resourcePath;  ///< ":/presets/mems-paper-table1.json"
  SensorSpec spec;       ///< its name is the preset's display name
};

/// Every built-in preset: the default (defaultPresetSpec) first, the others by file name.
/// A preset that does not read is left out with a warning (it is a defect of the build,
/// not of the user's input).
std::vector<Preset> builtInPresets();

/// The workbench's default: the paper's Table 1 simulation preset.
SensorSpec defaultPresetSpec();

}  // namespace imucal::widgets
