#pragma once
// A plot painted into a report or a picture rather than a window: laid out first (a
// plot never shown has no layout yet), without its window's backgrounds.

#include <QRectF>

class QPainter;
class QwtPlot;

namespace imucal::widgets {

void renderPlot(QwtPlot& plot, QPainter* painter, const QRectF& rect);

}  // namespace imucal::widgets
