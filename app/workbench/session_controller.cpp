#include "workbench/session_controller.h"

#include <QDateTime>
#include <QDir>
#include <QStandardPaths>
#include <algorithm>

#include "imucal/io/atomic_file.h"
#include "imucal/io/calibration_result_json.h"
#include "imucal/io/input_error.h"
#include "workbench/replay_source.h"
#include "workbench/simulated_source.h"

namespace imucal::workbench {

namespace {
constexpr int kFlushIntervalMs = 500;  ///< imu.csv reaches the disk at least this often
constexpr double kRateWindow = 1.0;    ///< s of samples the rate is measured over
}  // namespace

QString sampleRateText(const SessionStatus& status) {
  return SessionController::tr("%1 Hz").arg(status.sampleRate, 0, 'f', 1);
}

QString lostText(const SessionStatus& status) {
  const SourceCounters& c = status.counters;
  QString text = SessionController::tr("lost %1 samples (%2 garbled lines)").arg(c.samplesLost).arg(c.garbledLines);
  if (c.segments > 0) text = SessionController::tr("%1; %n new segments", nullptr, int(c.segments)).arg(text);
  if (c.stalledFor > 0.0)
    text = SessionController::tr("%1; no samples for %2 s").arg(text).arg(c.stalledFor, 0, 'f', 0);
  return text;
}

QString healthText(const SessionStatus& status) {
  if (!status.filterRunning && status.health.phase != CalibrationFilter::Phase::Failed)
    return SessionController::tr("filter idle");
  switch (status.health.phase) {
    case CalibrationFilter::Phase::WaitingForStill: return SessionController::tr("filter waiting for the still start");
    case CalibrationFilter::Phase::Failed:
      return SessionController::tr("filter failed: %1").arg(status.health.lastMessage);
    case CalibrationFilter::Phase::Running: break;
  }
  if (status.health.warnings > 0)
    return SessionController::tr("filter running, %1 warnings: %2")
        .arg(status.health.warnings)
        .arg(status.health.lastMessage);
  return SessionController::tr("filter healthy");
}

QString finalStageText(const CalibrationStages& stages) {
  QString text = stages.converged
                     ? SessionController::tr("final: pass %1 of %1, at the fixed point (last change %2 sigma)")
                           .arg(stages.passes)
                           .arg(stages.lastChange, 0, 'f', 2)
                     : SessionController::tr("final: pass %1, no fixed point (last change %2 sigma)")
                           .arg(stages.passes)
                           .arg(stages.lastChange, 0, 'f', 2);
  if (stages.mismatch())
    text += SessionController::tr("; model mismatch: sigmas inflated by %1").arg(stages.inflation, 0, 'f', 2);
  return text;
}

SessionController::SessionController(QObject* parent) : QObject(parent) {
  registerWorkbenchTypes();
  qRegisterMetaType<SessionStatus>();
  sessionRoot_ = QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
                     .filePath(QStringLiteral("sessions"));
  flushTimer_.setInterval(kFlushIntervalMs);
  connect(&flushTimer_, &QTimer::timeout, this, &SessionController::flushFolder);
  connect(&session_, &Session::replanNeeded, this, &SessionController::onReplanNeeded);
  // A simulated unit waits while the operator answers the offer (it would make data as
  // fast as it goes meanwhile).
  connect(&session_, &Session::stateChanged, this, [this](SessionState state) {
    if (state == SessionState::ExtraTurnsOffered && session_.replanPolicy().askBeforeExtraTurns && source_ &&
        source_->makesRequestedTurns())
      source_->stop();
  });
  connect(&session_, &Session::planChanged, this, [this]() {
    if (!writer_) return;
    try {
      writer_->writePlan(*session_.plan());
    } catch (const std::runtime_error& error) {  // io::WriteError
      folderFailed_ = true;
      emit problem(tr("cannot write the session folder: %1").arg(QString::fromStdString(error.what())));
    }
  });
}

SessionController::~SessionController() { stop(); }

void SessionController::newSession(const SensorSpec& spec) {
  stop();
  filter_.reset();
  source_.reset();
  writer_.reset();
  folderPath_.clear();
  snapshots_.clear();
  result_.reset();
  partial_ = false;
  truth_.reset();
  logAnalysis_.reset();
  samples_.clear();
  sampleRate_ = 0.0;
  held_.clear();
  snapshotWritten_ = -1.0;
  folderFailed_ = false;
  recentTimes_.clear();
  status_ = SessionStatus{};
  session_.setSpec(spec);
  emit sessionReset();
  emit stageChanged(tr("live, on the spec's prior"));
  emit statusChanged(status_);
}

bool SessionController::plan() {
  try {
    const Plan plan = planPath(session_.spec(), planOptions_);
    session_.setPlan(plan);
    const std::string shortfall = planShortfall(plan, session_.spec());
    if (!shortfall.empty()) emit problem(tr("Plan failed: %1.").arg(QString::fromStdString(shortfall)));
    return true;
  } catch (const PlanError& error) {
    emit problem(tr("cannot plan: %1").arg(QString::fromStdString(error.what())));
    return false;
  }
}

bool SessionController::startSimulated(std::uint64_t seed, double speed) {
  auto source = std::make_unique<SimulatedSource>(session_.spec(), seed, speed);
  const ErrorTerms truth = source->truth();
  return start(std::move(source), truth);
}

bool SessionController::start(std::unique_ptr<DataSource> source, const std::optional<ErrorTerms>& truth,
                              bool record) {
  if (!session_.plan()) {
    emit problem(tr("plan the session before starting it"));
    return false;
  }
  const SensorSpec spec = session_.spec();
  const Plan plan = *session_.plan();
  const std::optional<LogPath> path = session_.logPath();
  const std::optional<LogPathAnalysis> analysis = logAnalysis_;
  const SampleBatch replayed = path ? samples_ : SampleBatch();
  const double replayedRate = sampleRate_;
  newSession(spec);
  if (path) {
    logAnalysis_ = analysis;  // before the session's Planned: the window shows the prediction then
    session_.followLog(*path, plan);
  } else {
    session_.setPlan(plan);
  }
  samples_ = replayed;  // a replay's whole log; a live source's samples as they come
  sampleRate_ = path ? replayedRate : 0.0;
  if (truth) truth_ = truth->toVector();
  if (record) {
    folderPath_ = !nextFolder_.isEmpty()
                      ? nextFolder_
                      : QDir(sessionRoot_).filePath(
                            QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz")));
    nextFolder_.clear();
    try {
      writer_ = std::make_unique<SessionFolderWriter>(folderPath_, spec, plan, truth);
    } catch (const std::runtime_error& error) {  // io::InputError (in use), io::WriteError
      folderFailed_ = dynamic_cast<const io::WriteError*>(&error) != nullptr;
      emit problem(tr("cannot write the session folder: %1").arg(QString::fromStdString(error.what())));
      folderPath_.clear();
      return false;
    }
  }
  source_ = std::move(source);
  filter_ = std::make_unique<FilterThread>(spec);
  connect(filter_.get(), &FilterThread::snapshotsReady, this, [this](const SnapshotBatch& batch) {
    snapshots_.insert(snapshots_.end(), batch.begin(), batch.end());
    // The live attitude is compensated with the latest estimate, of the raw unit.
    if (!batch.empty()) session_.setEstimate(ErrorTerms::fromVector(batch.back().estimate));
    emit snapshotsArrived(batch);
  });
  connect(filter_.get(), &FilterThread::stageChanged, this, [this](const QString& stage) {
    snapshots_.clear();
    snapshotWritten_ = -1.0;
    emit stageChanged(stage);
  });
  connect(filter_.get(), &FilterThread::healthChanged, this, [this](const FilterHealth& health) {
    status_.health = health;
    emit statusChanged(status_);
    // A unit turned by an operator: a failed live filter stops the guidance at once.
    if (health.phase == CalibrationFilter::Phase::Failed && session_.isRunning() && source_ && source_->isLive()) {
      emit problem(tr("the live filter failed: %1. The session stops: its samples are kept, and the result on "
                      "them is partial")
                       .arg(health.lastMessage));
      stopWithPartialResult();
    }
  });
  connect(filter_.get(), &FilterThread::covarianceReady, this, &SessionController::onCovariance);
  connect(filter_.get(), &FilterThread::finished, this, &SessionController::onFilterFinished);
  connect(filter_.get(), &FilterThread::failed, this, &SessionController::onFilterFailed);
  connect(source_.get(), &DataSource::samplesArrived, this, &SessionController::onSamples);
  connect(source_.get(), &DataSource::countersChanged, this, [this](const SourceCounters& counters) {
    status_.counters = counters;
    emit statusChanged(status_);  // also while no sample comes (every line rejected, a stall)
  });
  connect(source_.get(), &DataSource::failed, this, &SessionController::onSourceFailed);
  connect(source_.get(), &DataSource::warning, this, &SessionController::problem);
  connect(source_.get(), &DataSource::ended, this, [this]() {
    if (!session_.isRunning()) return;
    // A log's end is the session's; a plan's data ended early.
    if (!session_.logPath())
      emit problem(tr("the data ended before the session was complete: results up to the last sample"));
    onDataComplete();
  });
  connect(&session_, &Session::turnRequested, source_.get(), [this](const Turn& turn) {
    source_->requestTurn(turn, session_.time());
    if (source_->makesRequestedTurns()) held_.clear();  // void: the source makes the turn after session_.time()
  });
  session_.setSourceMakesTurns(source_->makesRequestedTurns());
  // A replay follows the log's turns where they leave the plan, and asks for no more.
  ReplanPolicy replay;
  replay.wrongFace = replanPolicy_.wrongFace;
  session_.setReplanPolicy(source_->isLive() ? replanPolicy_ : replay);
  status_.source = source_->description();
  status_.filterRunning = true;
  session_.start();
  source_->start();
  if (writer_) flushTimer_.start();
  emit statusChanged(status_);
  return true;
}

bool SessionController::startReplay(SampleBatch samples, double sampleRate, double speed, const QString& name,
                                    bool record, const std::optional<TermVector>& truth) {
  const SensorSpec spec = session_.spec();
  LogPath path;
  try {
    path = logPath(samples, spec);
  } catch (const CalibrationInputError& error) {
    emit problem(tr("cannot replay %1: %2").arg(name, QString::fromStdString(error.what())));
    return false;
  }
  const LogPathAnalysis analysis = analyzeLogPath(path, spec);
  const Plan plan = planOfLogPath(path, analysis, spec);
  newSession(spec);
  logAnalysis_ = analysis;
  session_.followLog(path, plan);
  samples_ = samples;
  sampleRate_ = sampleRate;
  const std::optional<ErrorTerms> terms = truth ? std::optional<ErrorTerms>(ErrorTerms::fromVector(*truth)) : std::nullopt;
  return start(std::make_unique<ReplaySource>(std::move(samples), sampleRate, speed, name), terms, record);
}

bool SessionController::recalibrate(const SensorSpec& spec) {
  if (samples_.size() < 2 || session_.isRunning()) return false;
  const double rate =
      sampleRate_ > 0.0 ? sampleRate_
                        : static_cast<double>(samples_.size() - 1) / (samples_.back().t - samples_.front().t);
  const std::optional<TermVector> truth = truth_;
  const QString name = tr("the last session's samples");
  SampleBatch samples = samples_;
  newSession(spec);
  return startReplay(std::move(samples), rate, 0.0, name, false, truth);
}

bool SessionController::openSaved(const QString& folder, double speed) {
  SavedSession saved;
  try {
    saved = openSessionFolder(folder);
  } catch (const io::InputError& error) {
    emit problem(tr("cannot open the session: %1").arg(QString::fromStdString(error.what())));
    return false;
  }
  newSession(saved.spec);
  if (saved.cutShort) emit problem(tr("the session's last line was cut short (a crash?) and is left out"));
  if (!startReplay(std::move(saved.samples), saved.sampleRate, speed, QDir(folder).dirName(), false, saved.truth))
    return false;
  folderPath_ = folder;
  return true;
}

void SessionController::onSamples(const SampleBatch& batch) {
  if (!session_.isRunning()) return;
  if (session_.waitsForPlan()) {  // given to the session once its plan came
    held_.insert(held_.end(), batch.begin(), batch.end());
    return;
  }
  // The session first: the samples after the end of its data, or after a turn the
  // source then makes, are not part of the session.
  const std::size_t used = session_.process(batch);
  const SampleBatch samples = used == batch.size() ? batch : SampleBatch(batch.begin(), batch.begin() + long(used));
  if (session_.waitsForPlan()) held_.assign(batch.begin() + long(used), batch.end());
  if (!session_.logPath()) samples_.insert(samples_.end(), samples.begin(), samples.end());
  if (writer_) writer_->append(samples);
  if (filter_) filter_->push(samples);
  measureRate(samples);
  if (session_.state() == SessionState::Finishing) onDataComplete();
  emit statusChanged(status_);
}

void SessionController::acceptExtraTurns() {
  if (session_.state() != SessionState::ExtraTurnsOffered) return;
  session_.acceptExtraTurns();  // the turn asked for first, where the source stopped
  if (source_ && source_->makesRequestedTurns()) source_->start();
}

void SessionController::declineExtraTurns() {
  session_.declineExtraTurns();
  if (session_.state() == SessionState::Finishing) onDataComplete();
}

void SessionController::onReplanNeeded(const ReplanRequest& request) {
  if (!filter_) {
    session_.replanFailed();
    return;
  }
  filter_->requestCovariance(request.at);
}

void SessionController::onCovariance(const LiveCovariance& covariance) {
  if (!session_.pendingReplan() || !session_.isRunning()) return;
  const ReplanRequest request = *session_.pendingReplan();
  if (!covariance.valid) {
    emit problem(tr("cannot plan from here: the filter does not run; the session goes on with the plan so far"));
    session_.replanFailed();
  } else {
    PlanStart start;
    start.state.P = covariance.P;
    start.attitude = request.attitude;
    start.time = covariance.t - session_.startTime();
    start.stillLeft = std::max(0.0, request.stillUntil - covariance.t);
    start.steps = request.made;
    // The turns made another way have no prediction: the filter's degree after them.
    const TermVector reached = CovarianceAnalysis(session_.spec()).observability(start.state);
    for (PlannedStep& step : start.steps)
      if (step.observability == TermVector::Ones()) step.observability = reached;
    try {
      PlanOptions options = planOptions_;
      options.settle = session_.extraStepTime();  // the steps take as long as those so far
      const Plan plan = planPathFrom(session_.spec(), start, options);
      session_.replan(plan);
    } catch (const PlanError& error) {
      emit problem(tr("cannot plan from here: %1").arg(QString::fromStdString(error.what())));
      session_.replanFailed();
    }
  }
  if (session_.state() == SessionState::Finishing) {
    held_.clear();
    onDataComplete();
    return;
  }
  SampleBatch held;
  held.swap(held_);
  if (!held.empty()) onSamples(held);
}

void SessionController::measureRate(const SampleBatch& samples) {
  for (const ImuSample& s : samples) recentTimes_.push_back(s.t);
  while (recentTimes_.size() > 2 && recentTimes_.front() < recentTimes_.back() - kRateWindow)
    recentTimes_.pop_front();
  if (recentTimes_.size() >= 2)
    status_.sampleRate =
        static_cast<double>(recentTimes_.size() - 1) / (recentTimes_.back() - recentTimes_.front());
}

void SessionController::endSource() {
  if (source_) {
    source_->stop();
    disconnect(source_.get(), nullptr, this, nullptr);
  }
}

void SessionController::releaseHeld() {
  if (held_.empty()) return;
  if (!session_.logPath()) samples_.insert(samples_.end(), held_.begin(), held_.end());
  if (writer_) writer_->append(held_);
  if (filter_) filter_->push(held_);
  held_.clear();
}

void SessionController::onDataComplete() {
  endSource();
  releaseHeld();
  session_.markFinishing();
  flushFolder();
  if (filter_) filter_->finish();
}

void SessionController::onFilterFinished(const UnitCalibration& calibration) {
  result_ = calibration;
  snapshots_ = calibration.run.history;
  status_.filterRunning = false;
  flushTimer_.stop();
  if (writer_) {
    try {
      writer_->flush();
      writer_->writeResult(calibration, session_.spec(), partial_);
    } catch (const std::runtime_error& error) {  // io::WriteError
      folderFailed_ = true;
      emit problem(tr("cannot write the result: %1").arg(QString::fromStdString(error.what())));
    }
  }
  const std::vector<int> unobservable =
      io::notObservableTerms(calibration.run.final.observability, session_.spec().termCount());
  if (!unobservable.empty())
    emit problem(tr("not observable in this session: %1 (their estimates stay near the prior, and 'imucal apply' "
                    "refuses them without --allow-unobservable)")
                     .arg(QString::fromStdString(io::termNameList(unobservable))));
  if (logAnalysis_ && session_.logPath() && !partial_) {
    // The log's prediction with the model its calibration ran with (the options the log
    // decided, UnitCalibration::spec), so that the predicted sigma is the filter's.
    logAnalysis_ = analyzeLogPath(*session_.logPath(), calibration.spec);
    session_.repredictLog(planOfLogPath(*session_.logPath(), *logAnalysis_, calibration.spec));
  }
  if (!partial_) session_.markResults();
  emit statusChanged(status_);
  emit stageChanged(finalStageText(stagesOf(calibration)));
  emit resultReady(calibration);
}

void SessionController::onFilterFailed(const QString& reason) {
  status_.filterRunning = false;
  flushTimer_.stop();
  if (partial_)
    emit problem(tr("stopped early, without a partial result: %1").arg(reason));
  else
    emit problem(tr("the filter did not run: %1").arg(reason));
  session_.stop();
  emit statusChanged(status_);
  emit noResult();
}

void SessionController::onSourceFailed(const QString& reason) {
  if (session_.isRunning() && filter_ && status_.counters.samples > 0) {
    // A lost port: the samples so far are in the folder; the result on them, as Stop gives.
    emit problem(tr("%1. The session stops: its samples are kept, and the result on them is partial").arg(reason));
    stopWithPartialResult();
    return;
  }
  emit problem(reason);
  stop();
}

void SessionController::stop() {
  endSource();
  releaseHeld();
  if (session_.isRunning() || session_.state() == SessionState::Finishing) session_.stop();
  flushFolder();
  flushTimer_.stop();
  if (filter_) {
    disconnect(filter_.get(), nullptr, this, nullptr);
    filter_.reset();
  }
  if (status_.filterRunning) {
    status_.filterRunning = false;
    emit statusChanged(status_);
  }
}

void SessionController::stopWithPartialResult() {
  if (!session_.isRunning() || !filter_) {
    stop();
    return;
  }
  partial_ = true;  // before the state changes: a result follows
  endSource();
  releaseHeld();
  session_.stop();
  flushFolder();
  filter_->finish();  // onFilterFinished or onFilterFailed follows
}

void SessionController::flushFolder() {
  if (!writer_) return;
  try {
    writer_->flush();
    // The latest snapshot whose samples are all on the disk: replaying the folder
    // reaches it again.
    const double onDisk = writer_->flushedUntil();
    const auto past = std::upper_bound(snapshots_.begin(), snapshots_.end(), onDisk,
                                       [](double t, const CalibrationSnapshot& s) { return t < s.t; });
    if (past != snapshots_.begin() && std::prev(past)->t > snapshotWritten_) {
      writer_->writeSnapshot(*std::prev(past));
      snapshotWritten_ = std::prev(past)->t;
    }
  } catch (const std::runtime_error& error) {  // io::WriteError
    folderFailed_ = true;
    emit problem(tr("cannot write the session folder: %1").arg(QString::fromStdString(error.what())));
    writer_.reset();
  }
}

}  // namespace imucal::workbench
