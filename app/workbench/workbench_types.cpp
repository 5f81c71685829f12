#include "workbench/workbench_types.h"

namespace imucal::workbench {

void registerWorkbenchTypes() {
  qRegisterMetaType<SampleBatch>();
  qRegisterMetaType<SnapshotBatch>();
  qRegisterMetaType<SourceCounters>();
  qRegisterMetaType<FilterHealth>();
  qRegisterMetaType<UnitCalibration>();
  qRegisterMetaType<Turn>();
  qRegisterMetaType<LiveCovariance>();
}

}  // namespace imucal::workbench
