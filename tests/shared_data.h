#pragma once
// The real recordings the tests read live in ../shared/data beside the checkout
// (IMUCAL_SHARED_DATA_DIR), not in the repository (README, "Real recordings"). A test
// function that reads one starts with IMUCAL_REQUIRE_SHARED_DATA("folder"): without that
// folder it is skipped with a message naming it, which .ci/run and tools/quickstart.sh
// look for ("shared data missing"); with it, it runs.

#include <QDir>
#include <QFileInfo>
#include <QTest>

#include "imucal/model/sensor_spec.h"
#include "imucal/model/units.h"

#define IMUCAL_REQUIRE_SHARED_DATA(folder)                                                                  \
  do {                                                                                                     \
    const QString imucalSharedFolder = QDir::cleanPath(QStringLiteral(IMUCAL_SHARED_DATA_DIR "/" folder)); \
    if (!QFileInfo(imucalSharedFolder).isDir())                                                            \
      QSKIP(qPrintable(QStringLiteral("shared data missing: ") + imucalSharedFolder));                     \
  } while (false)

namespace imucal::testing {

/// A real session's spec with both options of the real-unit model (README "Gyro
/// g-sensitivity and a unit carried between poses"): G 0.1 deg/s/g, carried 0.3 m.
inline SensorSpec withRealUnitModel(SensorSpec spec) {
  spec.gyro.gSensitivitySetting = OptionSetting::Value;
  spec.gyro.gSensitivity = 0.1 * units::kDegPerSecond / units::kG;
  spec.handMotion.carry = 0.3;
  return spec;
}

}  // namespace imucal::testing
