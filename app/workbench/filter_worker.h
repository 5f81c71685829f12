#pragma once
// The calibration filter in a worker thread (DESIGN.md section 2: the GUI never calls
// the filter). FilterThread lives in the GUI thread and hands sample batches to a
// FilterWorker in its own QThread through queued signals; the worker publishes the new
// snapshots of the filter's history and its health at about 10 Hz (wall clock), and the
// whole run when asked to finish.

#include <QElapsedTimer>
#include <QObject>
#include <QThread>
#include <memory>

#include "imucal/calibration_filter.h"
#include "workbench/workbench_types.h"

namespace imucal::workbench {

/// Lives in the worker thread; only FilterThread talks to it.
class FilterWorker : public QObject {
  Q_OBJECT

 public:
  explicit FilterWorker(const SensorSpec& spec);

  void push(const imucal::workbench::SampleBatch& samples);
  /// Ends the run and emits finished() (or failed() when the filter never started).
  void finish();

 signals:
  void snapshotsReady(const imucal::workbench::SnapshotBatch& snapshots);
  void healthChanged(const imucal::workbench::FilterHealth& health);
  void finished(const imucal::CalibrationRun& run);
  void failed(const QString& reason);

 private:
  void publish();

  CalibrationFilter filter_;
  std::size_t published_ = 0;  ///< history entries sent so far
  std::size_t eventsSeen_ = 0;
  FilterHealth health_;
  QElapsedTimer sincePublish_;
  bool done_ = false;
};

class FilterThread : public QObject {
  Q_OBJECT

 public:
  /// Starts the thread with a filter for `spec`.
  explicit FilterThread(const SensorSpec& spec, QObject* parent = nullptr);
  /// Stops the thread (what is still queued is dropped) and waits for it.
  ~FilterThread() override;

  void push(const SampleBatch& samples) { emit pushRequested(samples); }
  void finish() { emit finishRequested(); }

 signals:
  void snapshotsReady(const imucal::workbench::SnapshotBatch& snapshots);
  void healthChanged(const imucal::workbench::FilterHealth& health);
  void finished(const imucal::CalibrationRun& run);
  void failed(const QString& reason);
  // To the worker (queued).
  void pushRequested(const imucal::workbench::SampleBatch& samples);
  void finishRequested();

 private:
  QThread thread_;
  FilterWorker* worker_;
};

}  // namespace imucal::workbench
