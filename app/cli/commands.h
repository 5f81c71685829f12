#pragma once
#include <QStringList>

namespace imucal::cli {

/// `imucal simulate`: a spec and a path in, a log and a truth file out.
int runSimulate(const QStringList& arguments);
/// `imucal plan`: the observability-driven rotation sequence.
int runPlan(const QStringList& arguments);
/// `imucal analyze`: predicted observability of any path.
int runAnalyze(const QStringList& arguments);
/// `imucal calibrate`: the 21 terms with sigma from a log.
int runCalibrate(const QStringList& arguments);
/// `imucal inspect`: reads and checks a log, lists its still periods.
int runInspect(const QStringList& arguments);

}  // namespace imucal::cli
