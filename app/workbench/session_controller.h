#pragma once
// Wires one calibration session together: data source -> session (guidance) -> session
// folder (raw samples) -> filter thread -> snapshots and results. The main window and
// the headless run both drive a session through this class; it holds no widget.

#include <QObject>
#include <QString>
#include <QTimer>
#include <deque>
#include <memory>
#include <optional>

#include "imucal/plan/log_path.h"
#include "imucal/plan/path_planner.h"
#include "workbench/data_source.h"
#include "workbench/filter_worker.h"
#include "workbench/session.h"
#include "workbench/session_folder.h"

namespace imucal::workbench {

/// What the status bar shows.
struct SessionStatus {
  QString source;          ///< the source's description; empty when none
  double sampleRate = 0.0; ///< measured over the last second of samples (Hz)
  SourceCounters counters;
  FilterHealth health;
  bool filterRunning = false;
};

QString sampleRateText(const SessionStatus& status);  ///< "100.0 Hz"
QString lostText(const SessionStatus& status);        ///< "lost 12 samples (7 garbled lines)"
QString healthText(const SessionStatus& status);      ///< "filter running", "filter: <warning>"
/// What the plots show at the end: the pass, the fixed point, an inflation.
QString finalStageText(const CalibrationStages& stages);

class SessionController : public QObject {
  Q_OBJECT

 public:
  explicit SessionController(QObject* parent = nullptr);
  ~SessionController() override;

  Session& session() { return session_; }
  const Session& session() const { return session_; }

  /// Where new session folders go (a time-stamped folder per run).
  void setSessionRoot(const QString& root) { sessionRoot_ = root; }
  /// The next session's folder exactly (headless --out); cleared when used.
  void setNextSessionFolder(const QString& folder) { nextFolder_ = folder; }

  /// Stops any session and starts over with `spec` (state SetUp).
  void newSession(const SensorSpec& spec);
  /// Plans for the spec; false, with the reasons through problem(), when it cannot.
  bool plan();
  /// Starts the planned session on `source` (ownership taken). `truth`: the simulated
  /// unit's, written to the folder. `record`: write a session folder. False and
  /// problem() when the folder cannot be written.
  bool start(std::unique_ptr<DataSource> source, const std::optional<ErrorTerms>& truth, bool record = true);
  /// Starts the simulated unit (seed, speed; 0 = as fast as possible).
  bool startSimulated(std::uint64_t seed, double speed);
  /// Replays recorded samples at `speed` as a log is replayed (DESIGN.md section 13,
  /// rule 3): no plan; the session follows the log's own path (log_path.h), whose
  /// analysis is the prediction. `name` for the status bar; `record`: write a session
  /// folder; `truth`: the unit's, when known. False, and problem(), when the log has no
  /// still period to start from.
  bool startReplay(SampleBatch samples, double sampleRate, double speed, const QString& name, bool record = true,
                   const std::optional<TermVector>& truth = std::nullopt);
  /// Opens a saved session folder and replays it at `speed` (nothing is written).
  bool openSaved(const QString& folder, double speed);
  /// The analysis of the log's path the session follows, if it follows one.
  const std::optional<LogPathAnalysis>& logAnalysis() const { return logAnalysis_; }
  /// The samples of the last session so far (a replay's log, a recording's samples), to
  /// calibrate again with another spec (recalibrate).
  const SampleBatch& samples() const { return samples_; }
  /// Replays the last session's samples with `spec` as fast as possible, writing
  /// nothing: "calibrate again with this change". False when there are none.
  bool recalibrate(const SensorSpec& spec);
  /// Ends the session at once; the filter's work is dropped (a new session, quitting).
  void stop();
  /// Ends a running session early (the operator's Stop, a lost port, a failed live
  /// filter, SIGINT headless): the filter finishes on the samples so far, and its result,
  /// marked partial (resultIsPartial), goes to result-partial.json in the folder; the
  /// session stays Stopped.
  void stopWithPartialResult();
  /// The result is that of a session stopped early (or that comes of one being stopped).
  bool resultIsPartial() const { return partial_; }
  /// A file of the session folder could not be written (problem() said which).
  bool folderFailed() const { return folderFailed_; }

  /// When the sessions started from now on re-plan (session.h); a replay only follows
  /// its log's turns where they leave the plan (DataSource::isLive). None by default. The plan starts from the live filter's
  /// covariance where the session asked for it (planPathFrom), and a new plan is written
  /// to the folder's plan.json.
  void setReplanPolicy(const ReplanPolicy& policy) { replanPolicy_ = policy; }
  /// How plans are made (path_planner.h): defaultPlanOptions() unless set; re-planning
  /// uses them too.
  void setPlanOptions(const PlanOptions& options) { planOptions_ = options; }
  const PlanOptions& planOptions() const { return planOptions_; }
  /// The operator's answer to the extra turns offered (SessionState::ExtraTurnsOffered).
  void acceptExtraTurns();
  void declineExtraTurns();

  const SessionStatus& status() const { return status_; }
  /// Every snapshot of this session so far.
  const SnapshotBatch& snapshots() const { return snapshots_; }
  /// The final calibration (unit_calibration.h); its run's history is what the plots
  /// show once it is there.
  const std::optional<UnitCalibration>& result() const { return result_; }
  /// The true terms when known (simulated unit, or a saved folder with truth.json).
  const std::optional<TermVector>& truth() const { return truth_; }
  /// The folder of the running or last session (a replayed one's too); empty when none.
  QString folder() const { return folderPath_; }
  /// This session is being written to its folder (not a replay of a saved one).
  bool recording() const { return writer_ != nullptr; }

 signals:
  void sessionReset();
  void snapshotsArrived(const imucal::workbench::SnapshotBatch& snapshots);
  void statusChanged(const imucal::workbench::SessionStatus& status);
  void resultReady(const imucal::UnitCalibration& calibration);
  /// What the snapshots are from now on (the live filter on the prior or on the coarse
  /// terms, the final pass); the ones before are void when it changes during a run.
  void stageChanged(const QString& stage);
  /// Something went wrong that the user must see (status bar, message area).
  void problem(const QString& message);
  /// The session ended without a result: the filter could not run on its samples.
  void noResult();

 private:
  void onSamples(const SampleBatch& samples);
  void onReplanNeeded(const ReplanRequest& request);
  void onCovariance(const LiveCovariance& covariance);
  /// The samples held for the session go to the folder and the filter (the session ends).
  void releaseHeld();
  void onDataComplete();
  void onFilterFinished(const UnitCalibration& calibration);
  void onFilterFailed(const QString& reason);
  void onSourceFailed(const QString& reason);
  void flushFolder();
  void measureRate(const SampleBatch& samples);
  void endSource();

  Session session_;
  QString sessionRoot_;
  QString nextFolder_;
  QString folderPath_;
  std::unique_ptr<DataSource> source_;
  std::unique_ptr<FilterThread> filter_;
  std::unique_ptr<SessionFolderWriter> writer_;
  QTimer flushTimer_;
  SessionStatus status_;
  std::deque<double> recentTimes_;
  SnapshotBatch snapshots_;
  double snapshotWritten_ = -1.0;  ///< t of the snapshot last written to the folder
  std::optional<UnitCalibration> result_;
  bool partial_ = false;  ///< the filter finishes, or finished, a session stopped early
  bool folderFailed_ = false;
  std::optional<TermVector> truth_;
  ReplanPolicy replanPolicy_;
  PlanOptions planOptions_ = defaultPlanOptions();
  std::optional<LogPathAnalysis> logAnalysis_;
  SampleBatch samples_;  ///< every sample the session took
  double sampleRate_ = 0.0;  ///< of the samples (the source's nominal rate)
  SampleBatch held_;  ///< samples the session could not take before its plan came
};

}  // namespace imucal::workbench

Q_DECLARE_METATYPE(imucal::workbench::SessionStatus)
