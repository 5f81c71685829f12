#pragma once
#include <QStringList>
#ifdef IMUCAL_WITH_REPORT
#include <QCoreApplication>
#include <memory>
#endif

namespace imucal::cli {

/// `imucal simulate`: a spec and a path in, a log and a truth file out.
int runSimulate(const QStringList& arguments);
/// `imucal plan`: the observability-driven rotation sequence.
int runPlan(const QStringList& arguments);
/// `imucal analyze`: predicted observability of any path.
int runAnalyze(const QStringList& arguments);
/// `imucal calibrate`: the 21 terms with sigma from a log.
int runCalibrate(const QStringList& arguments);
/// `imucal sixpos`: the six-position discrete calibration of a log.
int runSixPosition(const QStringList& arguments);
/// `imucal multipos`: the multi-position (coarse-stage) calibration of a log.
int runMultiPosition(const QStringList& arguments);
/// `imucal compare`: a system-level against a discrete result (paper, Table 5).
int runCompare(const QStringList& arguments);
/// `imucal apply`: a raw log corrected with a calibration file.
int runApply(const QStringList& arguments);
/// `imucal export`: a calibration in the files other software loads.
int runExport(const QStringList& arguments);
/// `imucal noise`: the Allan deviation and noise figures of a still recording.
int runNoise(const QStringList& arguments);
/// `imucal inspect`: reads and checks a log, lists its still periods.
int runInspect(const QStringList& arguments);
#ifdef IMUCAL_WITH_REPORT
/// `imucal report`: the PDF report of a calibration.
int runReport(const QStringList& arguments);
/// The application the report needs (a QApplication, off screen without a display).
std::unique_ptr<QCoreApplication> reportApplication(int& argc, char* argv[]);
#endif

}  // namespace imucal::cli
