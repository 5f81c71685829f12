#pragma once
// Where the samples come from (DESIGN.md section 10): the simulated IMU, a replayed log
// or a serial stream, behind one small interface: samples out in batches, counters and
// faults out, and the turn the session asks for in (only the simulated unit acts on it).

#include <QObject>
#include <QString>

#include "imucal/sim/rotation_sequence.h"
#include "workbench/workbench_types.h"

namespace imucal::workbench {

class DataSource : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;

  /// Starts delivering samples; failed() when it cannot.
  virtual void start() = 0;
  virtual void stop() = 0;
  /// The session asks the operator for a turn after its sample at `afterTime`. Real
  /// units ignore it; a source that makes the turn (makesRequestedTurns) starts it at
  /// the next sample and voids the samples it delivered after `afterTime`.
  virtual void requestTurn(const Turn& turn, double afterTime);
  virtual bool makesRequestedTurns() const { return false; }
  /// The samples are made now (a unit, the simulated one), so they can follow a plan
  /// made as the session goes; a replayed log cannot.
  virtual bool isLive() const { return true; }
  /// What the source is, for the status bar ("simulated IMU, 50x", "/dev/ttyUSB0").
  virtual QString description() const = 0;

 signals:
  void samplesArrived(const imucal::workbench::SampleBatch& samples);
  void countersChanged(const imucal::workbench::SourceCounters& counters);
  /// The source cannot go on (port gone, file unreadable); the reason for the user.
  void failed(const QString& reason);
  /// Something the user should know that does not stop the source (a bad header line).
  void warning(const QString& message);
  /// No more samples will come (a replayed log ended).
  void ended();

 protected:
  /// Counts the batch and emits it with the counters.
  void deliver(const SampleBatch& samples);
  SourceCounters counters_;
};

}  // namespace imucal::workbench
