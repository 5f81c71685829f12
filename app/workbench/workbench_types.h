#pragma once
// Values that cross threads or signals in the workbench, registered with Qt's meta-type
// system so that queued connections can carry them.

#include <QMetaType>
#include <QString>
#include <vector>

#include "imucal/filter/calibration_filter.h"
#include "imucal/calibration/unit_calibration.h"
#include "imucal/model/imu_sample.h"
#include "imucal/sim/rotation_sequence.h"

namespace imucal::workbench {

using SampleBatch = std::vector<ImuSample>;
using SnapshotBatch = std::vector<CalibrationSnapshot>;

/// What a data source counts: lines it could not read, samples missing from the
/// stream (gaps in the time stamps, garbled lines included), the new segments of a
/// stream (log_line_parser.h) and how long no sample came.
struct SourceCounters {
  long long samples = 0;       ///< samples delivered
  long long garbledLines = 0;  ///< lines that did not read as a sample
  long long samplesLost = 0;   ///< samples missing from the time series
  long long segments = 0;      ///< segments begun after the first (a new header, a clock reset)
  double stalledFor = 0.0;     ///< s without a sample while the source runs; 0 while they come
};

/// How the filter is doing, for the status bar.
struct FilterHealth {
  CalibrationFilter::Phase phase = CalibrationFilter::Phase::WaitingForStill;
  int warnings = 0;
  QString lastMessage;  ///< the latest warning or error, empty when none
  std::vector<FilterEvent> events;  ///< its warnings and errors so far, for the Findings tab
};

/// The live filter's covariance of every state at sample time t, for a plan from there
/// (FilterWorker::requestCovariance); not valid when the filter does not run.
struct LiveCovariance {
  double t = 0.0;
  StateMatrix P = StateMatrix::Zero();
  bool valid = false;
};

/// Registers the types above for queued connections; call once before any thread starts.
void registerWorkbenchTypes();

}  // namespace imucal::workbench

Q_DECLARE_METATYPE(imucal::workbench::SampleBatch)
Q_DECLARE_METATYPE(imucal::workbench::SnapshotBatch)
Q_DECLARE_METATYPE(imucal::workbench::SourceCounters)
Q_DECLARE_METATYPE(imucal::workbench::FilterHealth)
Q_DECLARE_METATYPE(imucal::UnitCalibration)
Q_DECLARE_METATYPE(imucal::Turn)
Q_DECLARE_METATYPE(imucal::workbench::LiveCovariance)
