#include "imucal/widgets/presets.h"

#include <QDir>
#include <QFile>
#include <QtGlobal>
#include <algorithm>

#include "imucal/io/input_error.h"
#include "imucal/io/sensor_spec_json.h"

// Q_INIT_RESOURCE may not stand inside a namespace; it keeps the resource of the static
// imucal_resources library from being dropped by the linker.
static void initPresetResources() { Q_INIT_RESOURCE(presets); }

namespace imucal::widgets {

namespace {
/// The preset a new session starts from (paper Table 1), first in the list.
const QLatin1String kDefaultPreset("mems-paper-table1.json");
}  // namespace

std::vector<Preset> builtInPresets() {
  initPresetResources();
  std::vector<Preset> presets;
  const QDir folder(QStringLiteral(":/presets"));
  for (const QString& fileName : folder.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
    const QString path = folder.filePath(fileName);
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
      qWarning("cannot open the preset %s", qPrintable(path));
      continue;
    }
    try {
      presets.push_back({path, io::parseSensorSpec(file.readAll(), path.toStdString())});
    } catch (const io::InputError& error) {
      qWarning("%s", error.what());
    }
  }
  std::stable_partition(presets.begin(), presets.end(),
                        [](const Preset& p) { return p.resourcePath.endsWith(kDefaultPreset); });
  return presets;
}

SensorSpec defaultPresetSpec() {
  for (const Preset& preset : builtInPresets())
    if (preset.resourcePath.endsWith(kDefaultPreset)) return preset.spec;
  return SensorSpec::defaults();  // the same numbers (sensor_spec.h), should the resource be missing
}

}  // namespace imucal::widgets
