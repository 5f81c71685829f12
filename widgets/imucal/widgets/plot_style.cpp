#include "imucal/widgets/plot_style.h"

#include <array>

#include <QVector>

namespace imucal::widgets {

QColor seriesColour(int k) {
  static const std::array<QColor, 6> colours = {QColor(0, 114, 178),  QColor(213, 94, 0),   QColor(0, 158, 115),
                                                QColor(204, 121, 167), QColor(230, 159, 0), QColor(86, 180, 233)};
  return colours[static_cast<std::size_t>(k) % colours.size()];
}

QPen seriesPen(int colour, int dash, double width) {
  QPen pen(seriesColour(colour), width);
  // Dash patterns in units of the pen width: dash, gap, ...
  static const std::array<QVector<qreal>, 5> patterns = {
      QVector<qreal>{6, 3}, QVector<qreal>{1.5, 2.5}, QVector<qreal>{6, 2.5, 1.5, 2.5},
      QVector<qreal>{6, 2.5, 1.5, 2.5, 1.5, 2.5}, QVector<qreal>{12, 4}};
  if (dash > 0) pen.setDashPattern(patterns[static_cast<std::size_t>(dash - 1) % patterns.size()]);
  return pen;
}

QPen emphasisedPen(int slot) { return seriesPen(slot, 0, 2.2); }

QPen fadedPen() { return QPen(QColor(190, 190, 190), 1.0); }

QPen predictedPen(const QPen& achieved) {
  QPen pen(achieved.color(), 0.6 * achieved.widthF());
  pen.setDashPattern({5, 3});
  return pen;
}

}  // namespace imucal::widgets
