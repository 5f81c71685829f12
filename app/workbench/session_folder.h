#pragma once
// The session folder (DESIGN.md section 10): one per run, holding
//   spec.json      the sensor spec
//   plan.json      the plan followed
//   truth.json     the true error terms (simulated unit only)
//   imu.csv        the raw samples, appended as they arrive, flushed at least every second
//   snapshot.json  the latest estimates whose samples are all in imu.csv (rewritten atomically)
//   result.json    the calibration result, on finish
//   result-partial.json  instead, for a session stopped early: the result on its samples
//   report.pdf     the PDF report of the result (partial or not)
//   session.lock   while a session writes the folder (QLockFile: a second one is refused)
// A folder opens again and replays through the same session and filter code; after a
// crash, a last line cut short is left out. A new session in a folder first removes
// what an earlier one left there, so that no result stands beside another run's log.

#include <QLockFile>
#include <QString>
#include <memory>
#include <optional>

#include "imucal/filter/calibration_filter.h"
#include "imucal/model/error_model.h"
#include "imucal/plan/path_planner.h"
#include "workbench/log_stream_writer.h"
#include "workbench/workbench_types.h"

namespace imucal::workbench {

namespace session_files {
inline const char* const kSpec = "spec.json";
inline const char* const kPlan = "plan.json";
inline const char* const kTruth = "truth.json";
inline const char* const kLog = "imu.csv";
inline const char* const kSnapshot = "snapshot.json";
inline const char* const kResult = "result.json";
inline const char* const kPartialResult = "result-partial.json";
inline const char* const kReport = "report.pdf";
inline const char* const kLock = "session.lock";
}  // namespace session_files

/// The path of one of the files above in `folder`.
QString sessionFile(const QString& folder, const char* name);

struct SavedSession {
  SensorSpec spec;
  Plan plan;
  SampleBatch samples;
  double sampleRate = 0.0;
  std::optional<TermVector> truth;
  bool cutShort = false;  ///< the last line of imu.csv was incomplete and left out
};

/// Reads a session folder. Throws io::InputError (file, line, reason) when a file is
/// missing or malformed.
SavedSession openSessionFolder(const QString& folder);

/// Writes a session folder as the session runs.
class SessionFolderWriter {
 public:
  /// Creates the folder, locks it, removes an earlier session's files and writes
  /// spec.json, plan.json (and truth.json) and the head of imu.csv. Throws io::InputError
  /// when another session holds the folder, io::WriteError when it cannot write.
  SessionFolderWriter(const QString& folder, const SensorSpec& spec, const Plan& plan,
                      const std::optional<ErrorTerms>& truth);

  void append(const SampleBatch& samples) { log_->append(samples); }
  void flush() { log_->flush(); }
  double flushedUntil() const { return log_->flushedUntil(); }
  /// Rewrites plan.json: the plan changed as the session ran (re-planning).
  void writePlan(const Plan& plan);
  /// Rewrites snapshot.json with `snapshot` (its t_s beside the terms).
  void writeSnapshot(const CalibrationSnapshot& snapshot);
  /// Writes result.json, or result-partial.json when `partial`. Throws io::WriteError.
  void writeResult(const UnitCalibration& calibration, const SensorSpec& spec, bool partial);

 private:
  QString folder_;
  QLockFile lock_;  ///< held while the writer lives
  std::unique_ptr<LogStreamWriter> log_;
};

}  // namespace imucal::workbench
