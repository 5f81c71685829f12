#include "imucal/widgets/snapshot_buffer.h"

#include <algorithm>

namespace imucal::widgets {

void ValueRange::include(double value) {
  min = std::min(min, value);
  max = std::max(max, value);
}

SnapshotBuffer::SnapshotBuffer(QObject* parent) : QObject(parent) {}

void SnapshotBuffer::append(const CalibrationSnapshot& snapshot) {
  store(snapshot);
  emit appended();
}

void SnapshotBuffer::append(const std::vector<CalibrationSnapshot>& snapshots) {
  for (const CalibrationSnapshot& snapshot : snapshots) store(snapshot);
  emit appended();
}

void SnapshotBuffer::clear() {
  time_.clear();
  for (Columns* columns : {&estimate_, &sigma_, &observability_})
    for (std::vector<double>& column : *columns) column.clear();
  for (Ranges* ranges : {&estimateRange_, &bandRange_, &observabilityRange_}) ranges->fill(ValueRange());
  emit appended();
}

ValueRange SnapshotBuffer::timeRange() const {
  if (time_.empty()) return {};
  return {time_.front(), time_.back()};
}

void SnapshotBuffer::store(const CalibrationSnapshot& snapshot) {
  time_.push_back(snapshot.t);
  for (int k = 0; k < kTermCount; ++k) {
    const double estimate = snapshot.estimate(k), sigma = snapshot.sigma(k);
    estimate_[k].push_back(estimate);
    sigma_[k].push_back(sigma);
    observability_[k].push_back(snapshot.observability(k));
    estimateRange_[k].include(estimate);
    bandRange_[k].include(estimate - sigma);
    bandRange_[k].include(estimate + sigma);
    observabilityRange_[k].include(snapshot.observability(k));
  }
}

}  // namespace imucal::widgets
