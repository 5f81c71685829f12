#pragma once
// Names at the ends of curves (direct labels instead of a legend): each label right of
// its curve's last point, or left of it where the canvas ends; labels that would run
// into each other are moved apart vertically, with a short leader line to the point.

#include <vector>

#include <QColor>
#include <QFont>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <qwt_plot_item.h>

namespace imucal::widgets {

struct EndLabel {
  QPointF point;  ///< the curve's last point (plot coordinates)
  QString text;
  QColor colour;
};

class EndLabels : public QwtPlotItem {
 public:
  static constexpr int kRtti = QwtPlotItem::Rtti_PlotUserItem + 1;

  EndLabels();

  void setLabels(std::vector<EndLabel> labels);
  const std::vector<EndLabel>& labels() const { return labels_; }

  /// Where each label goes (canvas pixels) when written in `font`, in the order of
  /// labels().
  std::vector<QRectF> placements(const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF& canvasRect,
                                 const QFont& font) const;

  int rtti() const override { return kRtti; }
  void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
            const QRectF& canvasRect) const override;
  /// The points, and room right of them for the labels (a share of the time), so that
  /// autoscaling leaves it.
  QRectF boundingRect() const override;

 private:
  std::vector<EndLabel> labels_;
};

}  // namespace imucal::widgets
