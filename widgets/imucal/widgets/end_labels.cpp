#include "imucal/widgets/end_labels.h"

#include <algorithm>
#include <numeric>

#include <QPainter>
#include <qwt_scale_map.h>
#include <qwt_text.h>

namespace imucal::widgets {

namespace {

constexpr double kGap = 5.0;        ///< pixels between a point and its label
constexpr double kRoomShare = 0.07;  ///< of the time since 0, right of the last points

QwtText labelText(const EndLabel& label) {
  QwtText text(label.text);
  text.setColor(label.colour);
  text.setBackgroundBrush(QColor(255, 255, 255, 200));  // readable over the faded curves
  return text;
}

}  // namespace

EndLabels::EndLabels() {
  setZ(30.0);  // over the curves
  setItemAttribute(QwtPlotItem::AutoScale, true);
}

void EndLabels::setLabels(std::vector<EndLabel> labels) {
  labels_ = std::move(labels);
  itemChanged();
}

std::vector<QRectF> EndLabels::placements(const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF& canvasRect,
                                          const QFont& font) const {
  std::vector<QRectF> rects;
  std::vector<double> centres;  // where each label would like its middle (y)
  for (const EndLabel& label : labels_) {
    const QPointF point(xMap.transform(label.point.x()), yMap.transform(label.point.y()));
    const QSizeF size = labelText(label).textSize(font);
    double left = point.x() + kGap;
    if (left + size.width() > canvasRect.right()) left = point.x() - kGap - size.width();  // no room: left of it
    rects.emplace_back(QPointF(left, point.y() - 0.5 * size.height()), size);
    centres.push_back(point.y());
  }
  // Top to bottom, each label at least below the one above it; then, where the last
  // ones ran out of the canvas, back up from its bottom.
  std::vector<std::size_t> order(rects.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return centres[a] < centres[b]; });
  double floor = canvasRect.top();
  for (const std::size_t i : order) {
    rects[i].moveTop(std::max(rects[i].top(), floor));
    floor = rects[i].bottom();
  }
  double ceiling = canvasRect.bottom();
  for (auto i = order.rbegin(); i != order.rend(); ++i) {
    rects[*i].moveBottom(std::min(rects[*i].bottom(), ceiling));
    ceiling = rects[*i].top();
  }
  return rects;
}

void EndLabels::draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                     const QRectF& canvasRect) const {
  const std::vector<QRectF> rects = placements(xMap, yMap, canvasRect, painter->font());
  for (std::size_t i = 0; i < labels_.size(); ++i) {
    const QPointF point(xMap.transform(labels_[i].point.x()), yMap.transform(labels_[i].point.y()));
    const QRectF& rect = rects[i];
    if (point.y() < rect.top() || point.y() > rect.bottom()) {  // moved away: a leader to its point
      painter->setPen(QPen(labels_[i].colour, 1.0));
      const double edge = rect.left() > point.x() ? rect.left() : rect.right();
      painter->drawLine(point, QPointF(edge, rect.center().y()));
    }
    labelText(labels_[i]).draw(painter, rect);
  }
}

QRectF EndLabels::boundingRect() const {
  if (labels_.empty()) return {1.0, 1.0, -2.0, -2.0};  // Qwt's "none"
  QPointF low = labels_.front().point, high = low;
  for (const EndLabel& label : labels_) {
    low = {std::min(low.x(), label.point.x()), std::min(low.y(), label.point.y())};
    high = {std::max(high.x(), label.point.x()), std::max(high.y(), label.point.y())};
  }
  // Room for the labels right of the points, a share of the time since 0.
  high.rx() += kRoomShare * std::max(high.x(), 0.0);
  return {low, high};
}

}  // namespace imucal::widgets
