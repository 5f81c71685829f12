#include "workbench/session_folder.h"

#include <QDir>
#include <QFile>
#include <QJsonObject>
#include <QTemporaryDir>

#include "imucal/io/atomic_file.h"
#include "imucal/io/calibration_result_json.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/input_error.h"
#include "imucal/io/plan_json.h"
#include "imucal/io/plan_steps_reader.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/io/terms_json.h"

namespace imucal::workbench {

QString sessionFile(const QString& folder, const char* name) {
  return QDir(folder).filePath(QString::fromLatin1(name));
}

SavedSession openSessionFolder(const QString& folder) {
  SavedSession saved;
  saved.spec = io::readSensorSpec(sessionFile(folder, session_files::kSpec).toStdString());
  saved.plan = io::readPlanSteps(sessionFile(folder, session_files::kPlan).toStdString(), saved.spec).plan;
  const QString truthPath = sessionFile(folder, session_files::kTruth);
  if (QFile::exists(truthPath)) saved.truth = io::readTermsFile(truthPath.toStdString()).value;

  // A crash may have cut the last line short: read the complete lines only.
  const QString logPath = sessionFile(folder, session_files::kLog);
  QFile log(logPath);
  if (!log.open(QIODevice::ReadOnly))
    throw io::InputError(logPath.toStdString(), 0, "", log.errorString().toStdString());
  const QByteArray bytes = log.readAll();
  io::ImuLog read;
  if (bytes.endsWith('\n')) {
    read = io::readImuLog(logPath.toStdString(), saved.spec);
  } else {
    saved.cutShort = true;
    QTemporaryDir scratch;
    const QString complete = scratch.filePath(QStringLiteral("imu.csv"));
    QFile copy(complete);
    if (!copy.open(QIODevice::WriteOnly) || copy.write(bytes.left(bytes.lastIndexOf('\n') + 1)) < 0)
      throw io::InputError(logPath.toStdString(), 0, "", "cannot copy its complete lines: " +
                                                            copy.errorString().toStdString());
    copy.close();
    try {
      read = io::readImuLog(complete.toStdString(), saved.spec);
    } catch (const io::InputError& error) {  // name the session's file, not the copy
      throw io::InputError(logPath.toStdString(), error.line(), error.field(), error.reason());
    }
  }
  saved.samples = std::move(read.samples);
  saved.sampleRate = read.sampleRate > 0.0 ? read.sampleRate : saved.spec.sampleRate;
  return saved;
}

SessionFolderWriter::SessionFolderWriter(const QString& folder, const SensorSpec& spec, const Plan& plan,
                                         const std::optional<ErrorTerms>& truth)
    : folder_(folder), lock_(sessionFile(folder, session_files::kLock)) {
  if (folder.isEmpty()) throw io::InputError("", 0, "", "the session folder's name is empty");
  if (!QDir().mkpath(folder))
    throw io::WriteError(folder.toStdString(), "cannot create the session folder");
  // One session a folder: a lock left by a process that died is taken over.
  lock_.setStaleLockTime(0);
  if (!lock_.tryLock()) {
    qint64 pid = 0;
    QString host, application;
    lock_.getLockInfo(&pid, &host, &application);
    throw io::InputError(folder.toStdString(), 0, "",
                         lock_.error() == QLockFile::LockFailedError
                             ? "another session writes this folder (process " + std::to_string(pid) + " on " +
                                   host.toStdString() + "): choose another folder"
                             : "cannot lock the session folder (" + std::string(session_files::kLock) + ")");
  }
  // Nothing of an earlier session may stay beside this one's log.
  for (const char* old : {session_files::kSnapshot, session_files::kResult, session_files::kPartialResult,
                          session_files::kReport, session_files::kTruth, session_files::kLog}) {
    QFile file(sessionFile(folder, old));
    if (file.exists() && !file.remove())
      throw io::WriteError(file.fileName().toStdString(),
                           "cannot remove the earlier session's file: " + file.errorString().toStdString());
  }
  io::writeSensorSpec(sessionFile(folder, session_files::kSpec).toStdString(), spec);
  writePlan(plan);
  if (truth) {
    io::TermsFile file;
    file.value = truth->toVector();
    file.extra.insert(QStringLiteral("generator"), QStringLiteral("imucal-workbench simulated IMU"));
    io::writeTermsFile(sessionFile(folder, session_files::kTruth).toStdString(), file);
  }
  log_ = std::make_unique<LogStreamWriter>(sessionFile(folder, session_files::kLog),
                                           std::vector<std::string>{"imucal-workbench session: " + spec.name});
}

void SessionFolderWriter::writePlan(const Plan& plan) {
  io::writePlanFile(sessionFile(folder_, session_files::kPlan).toStdString(), plan, "workbench");
}

void SessionFolderWriter::writeSnapshot(const CalibrationSnapshot& snapshot) {
  io::TermsFile file;
  file.value = snapshot.estimate;
  file.sigma = snapshot.sigma;
  file.extra.insert(QStringLiteral("t_s"), snapshot.t);
  io::writeTermsFile(sessionFile(folder_, session_files::kSnapshot).toStdString(), file);
}

void SessionFolderWriter::writeResult(const UnitCalibration& calibration, const SensorSpec& spec, bool partial) {
  const char* name = partial ? session_files::kPartialResult : session_files::kResult;
  io::writeCalibrationResult(sessionFile(folder_, name).toStdString(), calibration, spec,
                             sessionFile(folder_, session_files::kLog).toStdString());
}

}  // namespace imucal::workbench
