#include "workbench/headless_run.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QSocketNotifier>
#include <csignal>
#include <cstdio>
#include <unistd.h>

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


/// SIGINT and SIGTERM in the event loop: the handler only writes the signal's number
/// to a pipe, which a notifier reads. After the first, the default action is back, so a
/// second signal ends the program at once.
class TerminationSignals {
 public:
  explicit TerminationSignals(std::function<void(int)> received) : received_(std::move(received)) {
    if (::pipe(pipe_) != 0) return;
    writeEnd = pipe_[1];
    notifier_ = std::make_unique<QSocketNotifier>(pipe_[0], QSocketNotifier::Read);
    QObject::connect(notifier_.get(), &QSocketNotifier::activated, [this]() {
      char number = 0;
      if (::read(pipe_[0], &number, 1) != 1) return;
      restoreDefaults();
      received_(number);
    });
    std::signal(SIGINT, &TerminationSignals::handle);
    std::signal(SIGTERM, &TerminationSignals::handle);
  }
  ~TerminationSignals() {
    restoreDefaults();
    writeEnd = -1;
    notifier_.reset();
    for (int fd : pipe_)
      if (fd >= 0) ::close(fd);
  }
  TerminationSignals(const TerminationSignals&) = delete;
  TerminationSignals& operator=(const TerminationSignals&) = delete;

 private:
  static void restoreDefaults() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
  }
  static void handle(int number) {
    const char byte = static_cast<char>(number);
    if (writeEnd >= 0 && ::write(writeEnd, &byte, 1) < 0) return;  // nothing else is safe here
  }

  static inline volatile std::sig_atomic_t writeEnd = -1;
  int pipe_[2] = {-1, -1};
  std::unique_ptr<QSocketNotifier> notifier_;
  std::function<void(int)> received_;
};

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
  if (!parser.isSet(QStringLiteral("out")) || parser.value(QStringLiteral("out")).isEmpty() || !seedOk || !speedOk ||
      speed < 0.0) {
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
  int stoppedBy = 0;  // the signal that stopped the session, if one did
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
    // Any file of the folder that could not be written fails the run, as a stop does.
    status = run.failed || controller.folderFailed() ? 1 : 0;
    if (status == 0) {
      const QString report = sessionFile(controller.folder(), session_files::kReport);
      try {
        const int pages = writeFolderReport(controller);
        printLine(QCoreApplication::translate("headless", "report: %1 (%2 pages)").arg(report).arg(pages));
      } catch (const std::runtime_error& error) {  // io::WriteError
        printLine(QString::fromStdString(error.what()));
        status = 1;
      }
    }
    if (controller.resultIsPartial()) {
      printLine(QCoreApplication::translate("headless", "partial result: %1")
                    .arg(sessionFile(controller.folder(), session_files::kPartialResult)));
      if (status == 0) status = stoppedBy > 0 ? 128 + stoppedBy : 1;
    }
    if (status == 0 && !calibration.converged) status = 3;  // as imucal calibrate's (README)
    printLine(QCoreApplication::translate("headless", "session folder: %1").arg(controller.folder()));
    QCoreApplication::exit(status);
  });
  // Stopped without a result to come, or a stop's result that cannot be made.
  QObject::connect(&controller.session(), &Session::stateChanged, [&](SessionState state) {
    if (state == SessionState::Stopped && !controller.resultIsPartial()) QCoreApplication::exit(1);
  });
  QObject::connect(&controller, &SessionController::noResult, []() { QCoreApplication::exit(1); });
  // SIGINT and SIGTERM stop the session as Stop does: its samples and the partial result stay.
  const TerminationSignals terminations([&](int number) {
    stoppedBy = number;
    if (controller.session().isRunning()) {
      printLine(QCoreApplication::translate("headless", "stopped by signal %1: the result on the samples so far "
                                                        "follows (a second signal ends at once)")
                    .arg(number));
      controller.stopWithPartialResult();
    } else if (controller.session().state() != SessionState::Finishing) {
      QCoreApplication::exit(128 + number);
    }  // else the whole result is on its way
  });

  controller.newSession(spec);
  if (!controller.plan()) return 2;
  controller.setNextSessionFolder(QDir(parser.value(QStringLiteral("out"))).absolutePath());
  if (!controller.startSimulated(seed, speed)) return controller.folderFailed() ? 1 : 2;
  printLine(QCoreApplication::translate("headless", "session folder: %1").arg(controller.folder()));
  return QCoreApplication::exec();
}

}  // namespace imucal::workbench
