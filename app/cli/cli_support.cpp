#include "cli/cli_support.h"

#include <QFileInfo>
#include <QTemporaryFile>
#include <cmath>
#include <cstdio>
#include <new>

#include "imucal/io/atomic_file.h"
#include "imucal/io/calibration_result_json.h"
#include "imucal/io/input_error.h"
#include "imucal/io/imu_log_file.h"
#include "imucal/io/input_limits.h"
#include "imucal/io/plan_json.h"
#include "imucal/io/terms_json.h"
#include "imucal/plan/path_planner.h"

namespace imucal::cli {

bool parseCommandLine(QCommandLineParser& parser, const QStringList& arguments,
                      const QString& commandLine, const QString& description) {
  const QCommandLineOption help(QStringList{QStringLiteral("h"), QStringLiteral("help")},
                                QStringLiteral("Show this help."));
  parser.addOption(help);
  parser.setApplicationDescription(description);
  QStringList withProgram = arguments;
  withProgram.prepend(commandLine);
  if (!parser.parse(withProgram)) throw UsageError(parser.errorText().toStdString());
  if (parser.isSet(help)) {
    // Qt's first line names the executable's path; ours names the command.
    QString text = parser.helpText();
    text.replace(0, text.indexOf(QLatin1Char('\n')), QStringLiteral("Usage: ") + commandLine + QStringLiteral(" [options]"));
    std::fputs(text.toUtf8().constData(), stdout);
    return false;
  }
  if (!parser.positionalArguments().isEmpty())
    throw UsageError("unexpected argument '" + parser.positionalArguments().first().toStdString() +
                     "'");
  return true;
}

std::string requiredValue(const QCommandLineParser& parser, const QString& option) {
  if (!parser.isSet(option)) throw UsageError("missing --" + option.toStdString());
  return parser.value(option).toStdString();
}

std::string outputPath(const QCommandLineParser& parser, const QString& option) {
  const std::string path = requiredValue(parser, option);
  const std::string field = "--" + option.toStdString();
  if (path.empty()) throw UsageError(field + ": the file name is empty");
  const QFileInfo file(QString::fromStdString(path));
  if (file.isDir() || path.back() == '/') throw io::InputError(path, 0, field, "is a folder, not a file");
  const QString folder = file.absolutePath();
  if (!QFileInfo(folder).isDir())
    throw io::InputError(path, 0, field, "the folder '" + folder.toStdString() + "' does not exist");
  // Only writing tells (permissions, a read-only file system, a full disk); the probe
  // is removed when it goes out of scope.
  QTemporaryFile probe(folder + QStringLiteral("/.imucal-write-check-XXXXXX"));
  if (!probe.open())
    throw io::InputError(path, 0, field,
                         "cannot write in the folder '" + folder.toStdString() + "': " + probe.errorString().toStdString());
  return path;
}

std::uint64_t unsignedValue(const QCommandLineParser& parser, const QString& option) {
  bool ok = false;
  const qulonglong value = parser.value(option).toULongLong(&ok);
  if (!ok)
    throw UsageError("--" + option.toStdString() + " must be a whole number >= 0, not '" +
                     parser.value(option).toStdString() + "'");
  return value;
}

int positiveValue(const QCommandLineParser& parser, const QString& option) {
  bool ok = false;
  const int value = parser.value(option).toInt(&ok);
  if (!ok || value < 1)
    throw UsageError("--" + option.toStdString() + " must be a whole number >= 1, not '" +
                     parser.value(option).toStdString() + "'");
  return value;
}

double numberValue(const QCommandLineParser& parser, const QString& option, bool positive) {
  bool ok = false;
  const double value = parser.value(option).toDouble(&ok);
  if (!ok || !std::isfinite(value) || value < 0.0 || (positive && value == 0.0))
    throw UsageError("--" + option.toStdString() + " must be a number " + (positive ? "> 0" : ">= 0") +
                     ", not '" + parser.value(option).toStdString() + "'");
  return value;
}

void addTopicOption(QCommandLineParser& parser) {
  parser.addOption({QStringLiteral("topic"),
                    QStringLiteral("The sensor_msgs/msg/Imu topic of a ROS 2 bag given as --log (needed where the "
                                   "bag has more than one)."),
                    QStringLiteral("TOPIC")});
}

io::ImuLog readLogOption(const QCommandLineParser& parser, const std::string& path, const SensorSpec& spec) {
  return io::readImuLogFile(path, spec, parser.value(QStringLiteral("topic")).toStdString());
}

void printLogWarnings(const char* command, const std::string& path, const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings)
    std::fprintf(stderr, "imucal %s: %s: warning: %s\n", command, path.c_str(), w.c_str());
}

int runGuarded(const char* command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "imucal %s: %s\nTry 'imucal %s --help'.\n", command, e.what(), command);
    return kBadInput;
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "imucal %s: %s\n", command, e.what());
    return kBadInput;
  } catch (const PathError& e) {
    std::fprintf(stderr, "imucal %s: %s\n", command, e.what());
    return kBadInput;
  } catch (const io::WriteError& e) {  // a full disk: the job failed, the input was good
    std::fprintf(stderr, "imucal %s: %s\n", command, e.what());
    return kJobFailed;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "imucal %s: failed: out of memory\n", command);
    return kJobFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imucal %s: failed: %s\n", command, e.what());
    return kJobFailed;
  }
}

void addPathOptions(QCommandLineParser& parser) {
  parser.addOption({QStringLiteral("plan"), QStringLiteral("A plan file made by 'imucal plan'."),
                    QStringLiteral("P.json")});
  parser.addOption({QStringLiteral("path"),
                    QStringLiteral("A named reference path: classic-19-position."),
                    QStringLiteral("NAME")});
  parser.addOption({QStringLiteral("rotations"),
                    QStringLiteral("Turns about body axes, e.g. \"+x,+x,-y,+z\", at the spec's "
                                   "angle, rate and dwell."),
                    QStringLiteral("LIST")});
}

RotationSequence pathFromOptions(const QCommandLineParser& parser, const SensorSpec& spec) {
  const int given = int(parser.isSet(QStringLiteral("plan"))) +
                    int(parser.isSet(QStringLiteral("path"))) +
                    int(parser.isSet(QStringLiteral("rotations")));
  if (given != 1) throw UsageError("give exactly one of --plan, --path and --rotations");
  const bool file = parser.isSet(QStringLiteral("plan")), named = parser.isSet(QStringLiteral("path"));
  const std::string option = file ? "--plan: " : named ? "--path: " : "--rotations: ";
  RotationSequence path;
  if (file) {
    path = io::readPlanFile(parser.value(QStringLiteral("plan")).toStdString(), spec);  // checks its size
  } else {
    path = named ? namedPath(parser.value(QStringLiteral("path")).toStdString(), spec)
                 : rotationsPath(parser.value(QStringLiteral("rotations")).toStdString(), spec);
    if (path.turns.size() > io::limits::kPlanSteps) throw UsageError(option + io::limits::tooManySteps(path.turns.size()));
    if (path.totalTime() > io::limits::kPlanSeconds) throw UsageError(option + io::limits::planTooLong(path.totalTime()));
  }
  // Turns the samples cannot follow would be simulated and analysed as if they could.
  const std::vector<std::string> aliased = turnSamplingProblems(path, spec);
  if (!aliased.empty()) throw UsageError(option + aliased.front());
  return path;
}

std::optional<TermVector> truthOption(const QCommandLineParser& parser) {
  if (!parser.isSet(QStringLiteral("truth"))) return std::nullopt;
  return io::readTermsFile(parser.value(QStringLiteral("truth")).toStdString()).value;
}

void addAllowUnobservableOption(QCommandLineParser& parser) {
  parser.addOption({QStringLiteral("allow-unobservable"),
                    QStringLiteral("Use also the terms the calibration's log left not observable (their "
                                   "estimates are the prior's guess).")});
}

io::CalibrationFile readCalibrationOption(const QCommandLineParser& parser, const char* command,
                                          const std::string& path) {
  io::CalibrationFile cal = io::readCalibrationFile(path);
  if (cal.notObservable.empty()) return cal;
  const std::string names = io::termNameList(cal.notObservable);
  if (!parser.isSet(QStringLiteral("allow-unobservable")))
    throw io::InputError(path, 0, "status.not_observable",
                         names + ": not observable in the log of this calibration, so their estimates are not "
                                 "measurements; calibrate with a log that turns the unit, or give "
                                 "--allow-unobservable to use them anyway");
  std::fprintf(stderr, "imucal %s: %s: warning: using terms that are not observable (%s)\n", command, path.c_str(),
               names.c_str());
  return cal;
}

}  // namespace imucal::cli
