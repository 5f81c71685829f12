// imucal: the workbench's command line, for production batches (DESIGN.md section 9).
#include <QCoreApplication>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "cli/cli_support.h"
#include "cli/commands.h"

namespace {

const std::vector<imucal::cli::Command>& commands() {
  static const std::vector<imucal::cli::Command> list = {
      {"plan", "plan the rotation sequence that makes all 21 terms (30 with G) observable fastest",
       imucal::cli::runPlan},
      {"analyze", "predict the observability of the 21 terms (30 with G) along any path", imucal::cli::runAnalyze},
      {"simulate", "simulate an IMU along a path: a log and the true error terms",
       imucal::cli::runSimulate},
      {"calibrate", "estimate the 21 error terms (30 with G) with 1-sigma from a calibration log",
       imucal::cli::runCalibrate},
      {"sixpos", "six-position discrete calibration from still poses and known turns",
       imucal::cli::runSixPosition},
      {"multipos", "multi-position calibration from free still poses and the motions between them",
       imucal::cli::runMultiPosition},
      {"compare", "compare a system-level and a discrete calibration term by term (Table 5)",
       imucal::cli::runCompare},
      {"apply", "correct a raw log with a calibration file", imucal::cli::runApply},
      {"export", "write a calibration for Kalibr / OpenVINS, imu_tk, mad-lab-fau/imucal or firmware (C)",
       imucal::cli::runExport},
      {"noise", "the Allan deviation of a still log: white noise, bias instability and random walk per axis",
       imucal::cli::runNoise},
      {"inspect", "read and check an IMU log; list its still periods and gravity",
       imucal::cli::runInspect},
#ifdef IMUCAL_WITH_REPORT
      {"report", "write the PDF report of a calibration", imucal::cli::runReport},
#endif
  };
  return list;
}

void printToolHelp(std::FILE* out) {
  std::fputs(
      "Usage: imucal <command> [options]\n"
      "IMU calibration without a turntable: plan, simulate, calibrate and compare.\n\n"
      "Commands:\n",
      out);
  for (const auto& c : commands()) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
  std::fputs(
      "\n'imucal <command> --help' describes a command.\n"
      "Exit status: 0 done, 1 the job failed, 2 bad input or usage, 3 a calibration written that is\n"
      "not at its fixed point (calibrate).\n",
      out);
#ifndef IMUCAL_WITH_REPORT
  std::fputs("This imucal was built without the GUI libraries (IMUCAL_BUILD_GUI=OFF): no 'report' command.\n", out);
#endif
}

/// QCoreApplication, or for `imucal report` the GUI application it paints with.
std::unique_ptr<QCoreApplication> application(int& argc, char* argv[]) {
#ifdef IMUCAL_WITH_REPORT
  if (argc > 1 && std::strcmp(argv[1], "report") == 0) return imucal::cli::reportApplication(argc, argv);
#endif
  return std::make_unique<QCoreApplication>(argc, argv);
}

}  // namespace

int main(int argc, char* argv[]) {
  const std::unique_ptr<QCoreApplication> app = application(argc, argv);
  QCoreApplication::setApplicationName(QStringLiteral("imucal"));
  QCoreApplication::setApplicationVersion(QStringLiteral(IMUCAL_VERSION));
  QStringList arguments = QCoreApplication::arguments();
  arguments.removeFirst();
  if (arguments.isEmpty()) {
    printToolHelp(stderr);
    return imucal::cli::kBadInput;
  }
  const QString name = arguments.takeFirst();
  if (name == QLatin1String("--help") || name == QLatin1String("-h") ||
      name == QLatin1String("help")) {
    printToolHelp(stdout);
    return imucal::cli::kDone;
  }
  if (name == QLatin1String("--version")) {
    std::printf("imucal %s\n", IMUCAL_VERSION);
    return imucal::cli::kDone;
  }
  for (const auto& c : commands())
    if (name == QLatin1String(c.name)) return c.run(arguments);
  std::fprintf(stderr, "imucal: unknown command '%s'\n\n", name.toLocal8Bit().constData());
  printToolHelp(stderr);
  return imucal::cli::kBadInput;
}
