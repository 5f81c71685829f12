#pragma once
// Qwt's view of a SnapshotBuffer: series adapters that read the buffer by index (no
// copy of a whole series per frame), in display units, converted here at the edge. A
// long series is thinned to the plot's point budget: every stride-th sample, the
// stride a power of two so that the points kept stay the same while the series grows
// (no shimmer), and always the last sample. Axis ranges come from the buffer's running
// ranges, not from a pass over the samples.

#include <cstddef>

#include <qwt_samples.h>
#include <qwt_series_data.h>

#include "imucal/widgets/snapshot_buffer.h"

namespace imucal::widgets {

/// How many points one curve draws at most; its plot sets it from the canvas width.
struct PointBudget {
  std::size_t points = 2000;
};

/// Which samples of a series of `count` a curve draws under `budget`.
class Thinning {
 public:
  Thinning(std::size_t count, std::size_t budget);
  std::size_t size() const { return size_; }
  /// The buffer index of the i-th point drawn.
  std::size_t index(std::size_t i) const { return i + 1 < size_ ? i * stride_ : count_ - 1; }
  std::size_t stride() const { return stride_; }
  /// Whether this is the thinning of `count` samples under `budget`.
  bool isFor(std::size_t count, std::size_t budget) const { return count == count_ && budget == budget_; }

 private:
  std::size_t count_, budget_, stride_ = 1, size_ = 0;
};

/// The thinning of a growing buffer under a budget, worked out again only when either
/// changed: the adapters ask for it once per sample, and it divides.
class ThinningCache {
 public:
  const Thinning& of(std::size_t count, std::size_t budget) const {
    if (!thinning_.isFor(count, budget)) thinning_ = Thinning(count, budget);
    return thinning_;
  }

 private:
  mutable Thinning thinning_{0, 0};
};

/// A term's estimate (display unit) or observability degree against time (s).
class TermCurveSeries : public QwtSeriesData<QPointF> {
 public:
  enum class Quantity { Estimate, Observability };
  TermCurveSeries(const SnapshotBuffer& buffer, int term, Quantity quantity, const PointBudget& budget);

  size_t size() const override;
  QPointF sample(size_t i) const override;
  QRectF boundingRect() const override;

 private:
  const SnapshotBuffer& buffer_;
  int term_;
  Quantity quantity_;
  const PointBudget& budget_;
  ThinningCache thinning_;
  /// Display value = SI / toSi_ (termDisplayUnit; 1 for the dimensionless degree): the
  /// plain quotient. units::fromSi's shortest-decimal search is for numbers people read
  /// back (tables, files); a plotted point does not need it and is drawn many times.
  double toSi_;
};

/// A term's estimate -/+ 1 sigma (display unit) against time (s).
class TermBandSeries : public QwtSeriesData<QwtIntervalSample> {
 public:
  TermBandSeries(const SnapshotBuffer& buffer, int term, const PointBudget& budget);

  size_t size() const override;
  QwtIntervalSample sample(size_t i) const override;
  QRectF boundingRect() const override;

 private:
  const SnapshotBuffer& buffer_;
  int term_;
  const PointBudget& budget_;
  ThinningCache thinning_;
  double toSi_;
};

}  // namespace imucal::widgets
