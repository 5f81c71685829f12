#include "workbench/headless_run.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <cstdio>

#include "imucal/io/input_error.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/model/units.h"
#include "imucal/widgets/presets.h"
#include "workbench/session_controller.h"
#include "workbench/session_report.h"

namespace imucal::workbench {

namespace {

void printLine(const QString& text) {
  std::printf("%s\n", text.toLocal8Bit().constData());
  std::fflush(stdout);
}

void printResult(const CalibrationRun& run, const std::optional<TermVector>& truth) {
  std::printf("\n  term       estimate    1-sigma  unit");
  if (truth) std::printf("          truth  err/sig");
  std::printf("\n");
  for (int i = 0; i < termCountOf(run.final.sigma); ++i) {
    const units::Unit& unit = termDisplayUnit(i);
    std::printf("  %-5s %12.3f %10.3f  %-7s", std::string(kTermNames[i]).c_str(),
                units::fromSi(run.final.estimate(i), unit), units::fromSi(run.final.sigma(i), unit),
                std::string(unit.symbol).c_str());
    if (truth)
      std::printf(" %12.3f %+8.2f", units::fromSi((*truth)(i), unit),
                  (run.final.estimate(i) - (*truth)(i)) / run.final.sigma(i));
    std::printf("\n");
  }
  std::fflush(stdout);
}


}  // namespace

int runHeadless(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(QCoreApplication::translate(
      "headless", "The guided IMU calibration workbench. Without options it opens its window; with "
                  "--headless it runs the simulated calibration session without a window and writes the "
                  "session folder with its PDF report."));
  parser.addHelpOption();
  parser.addOption({QStringLiteral("headless"), QCoreApplication::translate("headless", "Run without a window.")});
  parser.addOption({QStringLiteral("out"), QCoreApplication::translate("headless", "The session folder to write."),
                    QStringLiteral("DIR")});
  parser.addOption({QStringLiteral("spec"),
                    QCoreApplication::translate("headless", "Sensor spec (JSON); default the paper's Table 1 preset."),
                    QStringLiteral("S.json")});
  parser.addOption({QStringLiteral("seed"), QCoreApplication::translate("headless", "Seed of the simulated unit."),
                    QStringLiteral("N"), QStringLiteral("1")});
  parser.addOption({QStringLiteral("speed"),
                    QCoreApplication::translate("headless", "Times real time; 0: as fast as possible."),
                    QStringLiteral("X"), QStringLiteral("0")});
  parser.addOption({QStringLiteral("replan-each-step"),
                    QCoreApplication::translate("headless", "Plan again from the filter's covariance after every step.")});
  if (!parser.parse(arguments)) {
    printLine(parser.errorText());
    return 2;
  }
  if (parser.isSet(QStringLiteral("help"))) {
    printLine(parser.helpText());
    return 0;
  }
  bool seedOk = false, speedOk = false;
  const qulonglong seed = parser.value(QStringLiteral("seed")).toULongLong(&seedOk);
  const double speed = parser.value(QStringLiteral("speed")).toDouble(&speedOk);
  if (!parser.isSet(QStringLiteral("out")) || !seedOk || !speedOk || speed < 0.0) {
    printLine(QCoreApplication::translate("headless", "usage: imucal-workbench --headless --out DIR "
                                                      "[--spec S.json] [--seed N] [--speed X] [--replan-each-step]"));
    return 2;
  }
  SensorSpec spec = widgets::defaultPresetSpec();
  if (parser.isSet(QStringLiteral("spec"))) {
    try {
      spec = io::readSensorSpec(parser.value(QStringLiteral("spec")).toStdString());
    } catch (const io::InputError& error) {
      printLine(QString::fromStdString(error.what()));
      return 2;
    }
  }

  SessionController controller;
  // No operator to ask: the extra turns the end proposes are made.
  ReplanPolicy replan;
  replan.wrongFace = true;
  replan.afterEachStep = parser.isSet(QStringLiteral("replan-each-step"));
  replan.extraTurns = true;
  replan.askBeforeExtraTurns = false;
  controller.setReplanPolicy(replan);
  int status = 0;
  QObject::connect(&controller, &SessionController::problem, [](const QString& message) { printLine(message); });
  QString lastInstruction;
  int lastStep = -1;
  QObject::connect(&controller.session(), &Session::guidanceChanged, [&](const Guidance& g) {
    // One line per change of what to do (not per second of a countdown).
    const QString what = stateName(g.state);
    if (what == lastInstruction && g.step == lastStep) return;
    lastInstruction = what;
    lastStep = g.step;
    printLine(QCoreApplication::translate("headless", "step %1 of %2: %3 (%4 %)")
                  .arg(g.step)
                  .arg(g.stepCount)
                  .arg(g.instruction)
                  .arg(g.progress * 100.0, 0, 'f', 0));
  });
  QObject::connect(&controller, &SessionController::stageChanged, [](const QString& stage) { printLine(stage); });
  QObject::connect(&controller, &SessionController::resultReady, [&](const UnitCalibration& calibration) {
    const CalibrationRun& run = calibration.run;
    for (const FilterEvent& e : run.events)
      if (e.severity != FilterEvent::Severity::Info) printLine(QString::fromStdString(e.message));
    printResult(run, controller.truth());
    status = run.failed ? 1 : 0;
    if (!run.failed) {
      const QString report = sessionFile(controller.folder(), session_files::kReport);
      try {
        const int pages = writeFolderReport(controller);
        printLine(QCoreApplication::translate("headless", "report: %1 (%2 pages)").arg(report).arg(pages));
      } catch (const io::InputError& error) {
        printLine(QString::fromStdString(error.what()));
        status = 1;
      }
    }
    printLine(QCoreApplication::translate("headless", "session folder: %1").arg(controller.folder()));
    QCoreApplication::exit(status);
  });
  QObject::connect(&controller.session(), &Session::stateChanged, [&](SessionState state) {
    if (state == SessionState::Stopped) QCoreApplication::exit(1);
  });

  controller.newSession(spec);
  if (!controller.plan()) return 2;
  controller.setNextSessionFolder(QDir(parser.value(QStringLiteral("out"))).absolutePath());
  if (!controller.startSimulated(seed, speed)) return 1;
  printLine(QCoreApplication::translate("headless", "session folder: %1").arg(controller.folder()));
  return QCoreApplication::exec();
}

}  // namespace imucal::workbench
