#pragma once
// The Allan deviation of a still recording (signal/noise_figures.h) for one sensor, in
// log-log and the spec's units (deg/h for the gyro, ug for the accelerometer): a curve
// per axis, each point with its 95 % interval as a bar, and the lines its figures were
// read from, in the axis's colour: the -1/2 line through the white density at 1 s, the
// flat floor 0.664 B of the bias instability, the +1/2 line through the rate random
// walk at 3 s; solid where measured, dotted where only an upper bound. The workbench's
// Noise tab shows one for each sensor.

#include <array>
#include <vector>

#include <QPolygonF>
#include <qwt_plot.h>

#include "imucal/signal/noise_figures.h"

class QwtPlotCurve;
class QwtPlotIntervalCurve;

namespace imucal::widgets {

class AllanPlot : public QwtPlot {
  Q_OBJECT

 public:
  /// 0: the gyro (report channels 0-2), 1: the accelerometer (3-5).
  explicit AllanPlot(int sensor, QWidget* parent = nullptr);

  /// Shows the sensor's channels of `report`; an empty report (no samples) clears it.
  void setReport(const NoiseReport& report);

  /// What is drawn for an axis (0-2), in the plot's units: its curve, and each line
  /// the figures were read from (white, floor, random walk; empty where none).
  QPolygonF curve(int axis) const;
  QPolygonF line(int axis, int figure) const;
  /// Whether that line is drawn as a bound (dotted) rather than a measurement.
  bool lineIsBound(int axis, int figure) const;

 private:
  int sensor_;
  std::array<QwtPlotCurve*, 3> curves_{};
  std::array<QwtPlotIntervalCurve*, 3> intervals_{};
  std::array<std::array<QwtPlotCurve*, 3>, 3> lines_{};  ///< [axis][white, floor, walk]
};

}  // namespace imucal::widgets
