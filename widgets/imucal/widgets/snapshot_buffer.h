#pragma once
// The filter's snapshots for the plots: an append-only store in SI, by column (time,
// and estimate, sigma and observability of each term), with the range of each column
// kept as it grows, so that plots read samples by index and find their axis ranges
// without a pass over the data. Lives in the GUI thread: the session hands snapshots
// over to it (a queued signal) and appends them here.

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include <QObject>

#include "imucal/filter/calibration_filter.h"

namespace imucal::widgets {

/// The smallest and largest of the values seen; empty (min > max) before the first.
struct ValueRange {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  bool isEmpty() const { return min > max; }
  void include(double value);
};

class SnapshotBuffer : public QObject {
  Q_OBJECT

 public:
  explicit SnapshotBuffer(QObject* parent = nullptr);

  /// Appends a snapshot (times increasing) and emits appended().
  void append(const CalibrationSnapshot& snapshot);
  /// Appends a batch, emitting appended() once.
  void append(const std::vector<CalibrationSnapshot>& snapshots);
  /// Forgets everything (a new session) and emits appended().
  void clear();

  std::size_t size() const { return time_.size(); }
  double time(std::size_t i) const { return time_[i]; }
  double estimate(int term, std::size_t i) const { return estimate_[term][i]; }
  double sigma(int term, std::size_t i) const { return sigma_[term][i]; }
  double observability(int term, std::size_t i) const { return observability_[term][i]; }

  ValueRange timeRange() const;
  ValueRange estimateRange(int term) const { return estimateRange_[term]; }
  /// The range of estimate -/+ sigma.
  ValueRange bandRange(int term) const { return bandRange_[term]; }
  ValueRange observabilityRange(int term) const { return observabilityRange_[term]; }

 signals:
  void appended();

 private:
  void store(const CalibrationSnapshot& snapshot);

  using Columns = std::array<std::vector<double>, kTermCount>;
  using Ranges = std::array<ValueRange, kTermCount>;
  std::vector<double> time_;
  Columns estimate_, sigma_, observability_;
  Ranges estimateRange_, bandRange_, observabilityRange_;
};

}  // namespace imucal::widgets
