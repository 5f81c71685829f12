#pragma once
// How many samples a source owes at each tick of its timer: `sampleRate` times `speed`
// per second of wall clock (speed 0: a full batch per tick, as fast as the batches go),
// at most kMaxBatchTime of data per tick. For the simulated and the replayed source.

#include <QElapsedTimer>
#include <cstddef>

namespace imucal::workbench {

class SamplePacer {
 public:
  /// The interval of the sources' timers (ms).
  static constexpr int kTickMs = 20;
  /// At most this much data per tick (s).
  static constexpr double kMaxBatchTime = 10.0;

  SamplePacer(double sampleRate, double speed) : sampleRate_(sampleRate), speed_(speed) {}

  /// Starts the wall clock the samples are owed against.
  void start() { clock_.start(); }
  /// The whole samples due since the last call; the fraction left is owed to the next.
  std::size_t due();

 private:
  double sampleRate_;
  double speed_;
  double owed_ = 0.0;  ///< samples due but not yet produced
  QElapsedTimer clock_;
};

}  // namespace imucal::workbench
