#pragma once
// What a calibration report shows (DESIGN.md section 10), all in memory, so that the
// workbench exports a report of the session it holds and `imucal report` one of files.

#include <optional>
#include <string>
#include <vector>

#include <QDateTime>
#include <QLocale>
#include <QString>

#include "imucal/calibration/unit_calibration.h"
#include "imucal/discrete/comparison.h"
#include "imucal/io/noise_json.h"
#include "imucal/plan/log_path.h"
#include "imucal/plan/path_planner.h"
#include "imucal/model/sensor_spec.h"

namespace imucal::report {

/// A discrete (six-position) or multi-position calibration of the same unit, for the
/// comparison in the layout of the paper's Table 5; in the system-level frame
/// (comparison.h).
struct DiscreteInput {
  TermEstimates terms;
  std::vector<std::string> notes;  ///< what the calibration skipped and why
};

struct ReportInput {
  SensorSpec spec;
  /// The plan the operator followed: each step's turn, start, face down after it and
  /// predicted observability (`planPredicted` false: the plan holds no prediction).
  Plan plan;
  bool planPredicted = true;
  /// A recorded log's own path, when the run followed no plan (a replay, DESIGN.md
  /// section 13): `plan` is then that path (planOfLogPath) and the plan pages show it
  /// as the path made.
  std::optional<LogPath> logPath;
  CalibrationRun run;
  /// What the stages did: coarse stage, passes, model mismatch and sigma inflation.
  CalibrationStages stages;
  std::optional<DiscreteInput> discrete;
  std::optional<DiscreteInput> multiPosition;  ///< `imucal multipos`, a third column
  std::optional<TermVector> truth;  ///< the true terms of a simulation (SI)
  /// The noise page: the Allan deviation of the log's first still period (the
  /// workbench's), or of a file of `imucal noise`; its source says which.
  std::optional<NoiseReport> noise;
  io::NoiseSource noiseOf;
  QDateTime date;                   ///< when the calibration was made
  QString title;                    ///< empty: "IMU calibration report"
  /// Where the inputs came from (file names, or a session name); empty ones are left out.
  QString specSource, planSource, resultSource, logSource, discreteSource, multiPositionSource, noiseSource;
  QLocale locale;                   ///< how numbers and the date are written
};

}  // namespace imucal::report
