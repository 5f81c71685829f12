#include "imucal/widgets/snapshot_series.h"

#include <algorithm>

#include "imucal/model/error_model.h"

namespace imucal::widgets {

namespace {

/// Qwt's "no bounding rectangle" (negative width and height: autoscaling skips it).
const QRectF kNoData(1.0, 1.0, -2.0, -2.0);

QRectF rectOf(const ValueRange& x, const ValueRange& y, double toSi) {
  if (x.isEmpty() || y.isEmpty()) return kNoData;
  return {QPointF(x.min, y.min / toSi), QPointF(x.max, y.max / toSi)};
}

}  // namespace

Thinning::Thinning(std::size_t count, std::size_t budget) : count_(count), budget_(budget) {
  budget = std::max<std::size_t>(budget, 2);
  while ((count_ + stride_ - 1) / stride_ > budget) stride_ *= 2;
  const std::size_t strided = (count_ + stride_ - 1) / stride_;  // indices 0, s, 2s, ...
  const bool lastIncluded = count_ == 0 || (strided - 1) * stride_ == count_ - 1;
  size_ = strided + (lastIncluded ? 0 : 1);
}

TermCurveSeries::TermCurveSeries(const SnapshotBuffer& buffer, int term, Quantity quantity, const PointBudget& budget)
    : buffer_(buffer),
      term_(term),
      quantity_(quantity),
      budget_(budget),
      toSi_(quantity == Quantity::Estimate ? termDisplayUnit(term).toSi : 1.0) {}

size_t TermCurveSeries::size() const { return thinning_.of(buffer_.size(), budget_.points).size(); }

QPointF TermCurveSeries::sample(size_t i) const {
  const std::size_t k = thinning_.of(buffer_.size(), budget_.points).index(i);
  const double si = quantity_ == Quantity::Estimate ? buffer_.estimate(term_, k) : buffer_.observability(term_, k);
  return {buffer_.time(k), si / toSi_};
}

QRectF TermCurveSeries::boundingRect() const {
  const ValueRange y =
      quantity_ == Quantity::Estimate ? buffer_.estimateRange(term_) : buffer_.observabilityRange(term_);
  return rectOf(buffer_.timeRange(), y, toSi_);
}

TermBandSeries::TermBandSeries(const SnapshotBuffer& buffer, int term, const PointBudget& budget)
    : buffer_(buffer), term_(term), budget_(budget), toSi_(termDisplayUnit(term).toSi) {}

size_t TermBandSeries::size() const { return thinning_.of(buffer_.size(), budget_.points).size(); }

QwtIntervalSample TermBandSeries::sample(size_t i) const {
  const std::size_t k = thinning_.of(buffer_.size(), budget_.points).index(i);
  const double estimate = buffer_.estimate(term_, k), sigma = buffer_.sigma(term_, k);
  return {buffer_.time(k), (estimate - sigma) / toSi_, (estimate + sigma) / toSi_};
}

QRectF TermBandSeries::boundingRect() const {
  // Qwt's convention for interval samples: x holds the interval, y the value (time);
  // a vertical QwtPlotIntervalCurve swaps them back.
  const QRectF rect = rectOf(buffer_.timeRange(), buffer_.bandRange(term_), toSi_);
  return rect.width() < 0.0 ? rect : QRectF(rect.y(), rect.x(), rect.height(), rect.width());
}

}  // namespace imucal::widgets
