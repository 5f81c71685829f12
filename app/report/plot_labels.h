#pragma once
// Labels the report adds to the convergence plots so that they read in grey print:
// the term's name at the end of each estimate curve (the curves of a group differ by
// colour only), and rotation numbers thinned out where the markers stand too close.

#include "imucal/calibration_filter.h"
#include "imucal/widgets/estimate_plot.h"

namespace imucal::report {

/// Names each term at the end of its curve, the labels moved apart where the curves end
/// close together.
void labelCurveEnds(widgets::EstimatePlot& plot, const CalibrationRun& run);

/// Keeps the numbers of at most `maxLabels` rotation markers (every k-th).
void thinRotationLabels(widgets::ConvergencePlot& plot, int maxLabels);

}  // namespace imucal::report
