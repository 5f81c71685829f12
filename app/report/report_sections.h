#pragma once
// The sections of the report, each painted into the flow of a ReportCanvas in this
// order (DESIGN.md section 10). Each starts on a new page except the first.

#include "report/report_canvas.h"
#include "report/report_input.h"

namespace imucal::report {

/// The report's title: the input's, or "IMU calibration report".
QString reportTitle(const ReportInput& input);

/// Sensor, site, date, sources, the overall verdict and the spec.
void paintTitlePage(ReportCanvas& canvas, const ReportInput& input);
/// The plan: a summary, then a cube picture per step, kPlanStepsPerPage to a page.
void paintPlanPages(ReportCanvas& canvas, const ReportInput& input);
/// The result table in display units and the observability plot.
void paintResultPage(ReportCanvas& canvas, const ReportInput& input);
/// The estimate plots of the six groups (paper Figs. 5-8), two to a page.
void paintEstimatePages(ReportCanvas& canvas, const ReportInput& input);
/// The comparison with the discrete calibration (paper Table 5); only with one.
void paintComparisonPage(ReportCanvas& canvas, const ReportInput& input);
/// The Allan deviation of the still recording and its noise figures; only with one.
void paintNoisePage(ReportCanvas& canvas, const ReportInput& input);
/// The assumptions of the run and everything it flagged.
void paintNotesPages(ReportCanvas& canvas, const ReportInput& input);

/// The warnings the report adds to the filter's, each where the notes pages print it
/// (empty where there is none); page 1 counts them with the filter's.
struct ReportWarnings {
  QString turning;        ///< no noise inflation while turning
  QString turns;          ///< turns seen against planned
  QString notObservable;  ///< terms the log leaves at their prior
  int count() const { return int(!turning.isEmpty()) + int(!turns.isEmpty()) + int(!notObservable.isEmpty()); }
};
ReportWarnings reportWarnings(const ReportInput& input);

/// Cube pictures per plan page: kPlanColumns across, kPlanRows down.
inline constexpr int kPlanColumns = 3;
inline constexpr int kPlanRows = 4;
inline constexpr int kPlanStepsPerPage = kPlanColumns * kPlanRows;

}  // namespace imucal::report
