#pragma once
// The workbench without a window (no display, scripts, CI): the simulated default
// session planned, run and calibrated, writing the session folder with its PDF report
// (report.pdf).
//
//   imucal-workbench --headless --out DIR [--spec S.json] [--seed N] [--speed X] [--replan-each-step]
//
// It re-plans as the window does, and makes the extra turns the end proposes.

#include <QStringList>

namespace imucal::workbench {

/// Runs the headless session in the running QCoreApplication; returns the exit status
/// (0 done, 1 the session failed, 2 bad usage or input).
int runHeadless(const QStringList& arguments);

}  // namespace imucal::workbench
