#pragma once
// The calibration in a worker thread (DESIGN.md section 2: the GUI never calls the
// filter). FilterThread lives in the GUI thread and hands sample batches to a
// FilterWorker in its own QThread through queued signals; the worker publishes the new
// snapshots of the live filter's history and its health at about 10 Hz (wall clock).
//
// Live: the filter starts where the final calibration and `imucal calibrate` do, at the
// first still period of filter.start_still_s (filterStartIndex, tried every
// kStartTryInterval of samples until the log has one), and runs on the spec's prior;
// where the spec needs the coarse stage
// (DESIGN.md section 12), the worker tries it every kCoarseTryInterval of samples, and
// once the poses determine every accelerometer term it starts the live filter over on
// the samples compensated with the coarse terms (the snapshots are then terms of the
// raw unit composed with them) and says so (stageChanged). At the end: the whole
// calibration of unit_calibration.h on every sample, whose last pass is the result.
// The decisions follow sample times, not batches, so a replay decides the same.

#include <QElapsedTimer>
#include <QObject>
#include <QThread>
#include <memory>
#include <optional>
#include <vector>

#include "imucal/calibration/unit_calibration.h"
#include "workbench/workbench_types.h"

namespace imucal::workbench {

/// Lives in the worker thread; only FilterThread talks to it.
class FilterWorker : public QObject {
  Q_OBJECT

 public:
  /// Seconds of samples between tries of the coarse stage.
  static constexpr double kCoarseTryInterval = 5.0;
  /// Seconds of samples between looks for the still period the filter starts from.
  static constexpr double kStartTryInterval = 1.0;

  explicit FilterWorker(const SensorSpec& spec);

  void push(const imucal::workbench::SampleBatch& samples);
  /// Asks for the live filter's covariance at its first update at or after sample time
  /// `t` (covarianceReady), which the samples pushed after this call reach: it depends
  /// on the samples only, not on how they were batched. When the live filter starts
  /// over on the coarse terms meanwhile, the answer is its covariance after all the
  /// samples so far.
  void requestCovariance(double t);
  /// Ends the run and emits finished() (or failed() when the filter cannot start).
  void finish();

 signals:
  void snapshotsReady(const imucal::workbench::SnapshotBatch& snapshots);
  /// The live filter started over: the snapshots published so far are void; `stage`
  /// says what the new ones are.
  void stageChanged(const QString& stage);
  void healthChanged(const imucal::workbench::FilterHealth& health);
  void covarianceReady(const imucal::workbench::LiveCovariance& covariance);
  void finished(const imucal::UnitCalibration& calibration);
  void failed(const QString& reason);

 private:
  /// Answers the covariance request once the live filter has reached it.
  void answerCovariance();

  void pushLive(const ImuSample& raw);
  /// Starts the live filter at the first still period long enough, once there is one.
  void tryStart();
  /// The live filter from the start on the samples so far, on `prior` (none: the spec's).
  void startLive(const std::optional<TermPrior>& prior);
  void tryCoarseStage();
  void publish();

  SensorSpec spec_;
  std::vector<ImuSample> samples_;  ///< every raw sample, for the coarse stage and the passes
  std::unique_ptr<CalibrationFilter> filter_;  ///< null until the start is found
  std::size_t start_ = 0;   ///< the index of the first sample the live filter takes
  double nextStartTry_ = 0.0;
  ErrorTerms point_;  ///< what the live filter's samples are compensated with
  SampleCompensation compensation_{ErrorTerms{}};
  bool onCoarseTerms_ = false;
  double nextCoarseTry_ = 0.0;
  std::size_t published_ = 0;  ///< history entries sent so far
  std::size_t eventsSeen_ = 0;
  FilterHealth health_;
  std::optional<double> covarianceWanted_;  ///< sample time of the covariance asked for
  QElapsedTimer sincePublish_;
  bool done_ = false;
};

class FilterThread : public QObject {
  Q_OBJECT

 public:
  /// Starts the thread with a worker for `spec`.
  explicit FilterThread(const SensorSpec& spec, QObject* parent = nullptr);
  /// Stops the thread (what is still queued is dropped) and waits for it.
  ~FilterThread() override;

  void push(const SampleBatch& samples) { emit pushRequested(samples); }
  void requestCovariance(double t) { emit covarianceRequested(t); }
  void finish() { emit finishRequested(); }

 signals:
  void snapshotsReady(const imucal::workbench::SnapshotBatch& snapshots);
  void stageChanged(const QString& stage);
  void healthChanged(const imucal::workbench::FilterHealth& health);
  void covarianceReady(const imucal::workbench::LiveCovariance& covariance);
  void finished(const imucal::UnitCalibration& calibration);
  void failed(const QString& reason);
  // To the worker (queued).
  void pushRequested(const imucal::workbench::SampleBatch& samples);
  void covarianceRequested(double t);
  void finishRequested();

 private:
  QThread thread_;
  FilterWorker* worker_;
};

}  // namespace imucal::workbench
