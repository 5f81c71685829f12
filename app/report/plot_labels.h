#pragma once
// The term's name at the end of each estimate curve of the report. The curves of a
// group differ by dash pattern as well as colour, but in grey print a name where the
// curve settles reads faster than matching one of six dash patterns in the legend.

#include "imucal/filter/calibration_filter.h"
#include "imucal/widgets/estimate_plot.h"

namespace imucal::report {

/// Names each term at the end of its curve, the labels moved apart where the curves end
/// close together.
void labelCurveEnds(widgets::EstimatePlot& plot, const CalibrationRun& run);

}  // namespace imucal::report
