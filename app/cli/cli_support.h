#pragma once
// What every `imucal` command shares: exit codes, option parsing that reports usage
// errors with exit code 2, and the mapping of errors to messages and exit codes
// (DESIGN.md section 9: 0 done, 1 the job failed, 2 bad input or usage).

#include <QCommandLineParser>
#include <QString>
#include <QStringList>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "imucal/io/calibration_file.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/model/error_model.h"
#include "imucal/sim/rotation_sequence.h"
#include "imucal/model/sensor_spec.h"

namespace imucal::cli {

/// 3: `calibrate` wrote a result that is not at its fixed point (README, Command line).
enum ExitCode : int { kDone = 0, kJobFailed = 1, kBadInput = 2, kNotConverged = 3 };

/// A mistake in the command line itself.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One subcommand: its name, a one-line summary and the function that runs it with the
/// arguments after the command name.
struct Command {
  const char* name;
  const char* summary;
  std::function<int(const QStringList& arguments)> run;
};

/// Parses `arguments` (without the command name) with `parser`, which must already
/// hold the command's options; prints the help and returns false for --help; throws
/// UsageError for unknown options, missing values and unexpected positional arguments.
bool parseCommandLine(QCommandLineParser& parser, const QStringList& arguments,
                      const QString& commandLine, const QString& description);

/// The value of a required option; UsageError when it is missing.
std::string requiredValue(const QCommandLineParser& parser, const QString& option);

/// Runs a command body, turning every error into a message on stderr that names the
/// command, and an exit code: bad input or usage 2, anything else 1 (a file that could
/// not be written, io::WriteError: "cannot write R.json: no space left on device").
int runGuarded(const char* command, const std::function<int()>& body);

/// Adds the options that choose a path (--plan, --path, --rotations).
void addPathOptions(QCommandLineParser& parser);
/// The rotation sequence those options name; exactly one of them must be given. Refused
/// (UsageError) beyond the plan limits, or with turns faster than the spec's sample rate
/// can follow (turnSamplingProblems).
RotationSequence pathFromOptions(const QCommandLineParser& parser, const SensorSpec& spec);

/// The value of a required option naming a file to write, checked before any work:
/// UsageError when it is missing or empty, InputError (the path, the option, the reason)
/// when it names a folder or its folder cannot be written in.
std::string outputPath(const QCommandLineParser& parser, const QString& option);

/// An unsigned integer option (--seed); UsageError when it is not one.
std::uint64_t unsignedValue(const QCommandLineParser& parser, const QString& option);
/// A whole number >= 1 (--beam-width); UsageError otherwise.
int positiveValue(const QCommandLineParser& parser, const QString& option);
/// A finite number >= 0, or > 0 when `positive` (--start, --rate-table); UsageError otherwise.
double numberValue(const QCommandLineParser& parser, const QString& option, bool positive);

/// Adds --topic, the sensor_msgs/msg/Imu topic of a ROS 2 bag given as --log.
void addTopicOption(QCommandLineParser& parser);
/// The log at `path`, a CSV log or a ROS 2 bag read from --topic's topic
/// (io::readImuLogFile).
io::ImuLog readLogOption(const QCommandLineParser& parser, const std::string& path, const SensorSpec& spec);

/// A log's warnings on stderr, one "imucal <command>: <path>: warning: ..." line each.
void printLogWarnings(const char* command, const std::string& path, const std::vector<std::string>& warnings);

/// Adds --allow-unobservable, which readCalibrationOption reads.
void addAllowUnobservableOption(QCommandLineParser& parser);
/// The calibration at `path` (io::readCalibrationFile). Terms its log left not
/// observable are refused (InputError naming them) unless --allow-unobservable is given,
/// and then a warning on stderr says they are used.
io::CalibrationFile readCalibrationOption(const QCommandLineParser& parser, const char* command,
                                          const std::string& path);

/// The terms of the --truth file (from `imucal simulate`) when the option is given.
std::optional<TermVector> truthOption(const QCommandLineParser& parser);

}  // namespace imucal::cli
