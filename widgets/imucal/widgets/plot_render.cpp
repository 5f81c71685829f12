#include "imucal/widgets/plot_render.h"

#include <qwt_plot.h>
#include <qwt_plot_renderer.h>

namespace imucal::widgets {

void renderPlot(QwtPlot& plot, QPainter* painter, const QRectF& rect) {
  plot.updateLayout();
  QwtPlotRenderer renderer;
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground);
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasBackground);
  renderer.render(&plot, painter, rect);
}

}  // namespace imucal::widgets
