#include "workbench/filter_worker.h"

#include <algorithm>

namespace imucal::workbench {

namespace {
constexpr qint64 kPublishIntervalMs = 100;  // about 10 Hz, the plots' replot rate

/// Whether the coarse stage determined every accelerometer term: only then is it a
/// better linearization point than the prior for the whole session.
bool accelerometerDetermined(const MultiPositionResult& coarse) {
  const MultiPositionOptions options;
  for (int i = 0; i < kBaseTermCount; ++i) {
    const TermKind kind = termKind(i);
    const bool accel = kind == TermKind::AccelBias || i >= 15;
    if (accel && coarse.determination(i) < options.determinedFactor) return false;
  }
  return true;
}
}  // namespace

FilterWorker::FilterWorker(const SensorSpec& spec) : spec_(spec), nextCoarseTry_(kCoarseTryInterval) {
  sincePublish_.start();
}

void FilterWorker::push(const SampleBatch& samples) {
  if (done_) return;
  for (const ImuSample& s : samples) {
    samples_.push_back(s);
    if (filter_)
      pushLive(s);
    else if (s.t - samples_.front().t >= nextStartTry_)
      tryStart();
    answerCovariance();
    if (filter_ && !onCoarseTerms_ && coarseStageNeeded(spec_) && s.t - samples_.front().t >= nextCoarseTry_)
      tryCoarseStage();
  }
  if (sincePublish_.elapsed() >= kPublishIntervalMs) publish();
}

void FilterWorker::pushLive(const ImuSample& raw) { filter_->push(compensation_(raw)); }

void FilterWorker::tryStart() {
  nextStartTry_ += kStartTryInterval;
  try {
    start_ = filterStartIndex(samples_, spec_);
  } catch (const CalibrationInputError&) {
    return;  // no still period long enough yet
  }
  startLive(std::nullopt);
}

void FilterWorker::startLive(const std::optional<TermPrior>& prior) {
  filter_ = std::make_unique<CalibrationFilter>(spec_, CalibrationFilter::Covariance::Structured, prior);
  for (std::size_t k = start_; k < samples_.size(); ++k) pushLive(samples_[k]);
}

void FilterWorker::requestCovariance(double t) {
  covarianceWanted_ = t;
  answerCovariance();
}

void FilterWorker::answerCovariance() {
  if (!covarianceWanted_) return;
  const bool running = filter_ && filter_->phase() == CalibrationFilter::Phase::Running;
  if (running && filter_->covarianceTime() < *covarianceWanted_ - 1e-9) return;
  // A failed or never started filter answers at once, not valid.
  if (running)
    emit covarianceReady({filter_->covarianceTime(), filter_->covariance(), true});
  else
    emit covarianceReady({*covarianceWanted_, StateMatrix::Zero(), false});
  covarianceWanted_.reset();
}

void FilterWorker::tryCoarseStage() {
  nextCoarseTry_ += kCoarseTryInterval;
  MultiPositionResult coarse;
  try {
    coarse = multiPositionCalibration(samples_, spec_);
  } catch (const MultiPositionError&) {
    return;  // too few poses yet
  }
  if (!accelerometerDetermined(coarse)) return;
  onCoarseTerms_ = true;
  point_ = coarse.errorTerms();
  compensation_ = SampleCompensation(point_, spec_.gyro.range);
  startLive(residualPrior(unitPrior(spec_, &coarse), point_));
  published_ = 0;
  eventsSeen_ = 0;
  health_ = FilterHealth{};
  emit stageChanged(tr("live, on the coarse terms from %n still poses", nullptr, static_cast<int>(coarse.poses.size())));
}

void FilterWorker::publish() {
  sincePublish_.restart();
  if (!filter_) return;  // waiting for the still period to start from
  const auto& history = filter_->history();
  if (history.size() > published_) {
    SnapshotBatch batch(history.begin() + static_cast<std::ptrdiff_t>(published_), history.end());
    if (onCoarseTerms_) {
      const TermMatrix J = composeJacobian(point_);
      for (CalibrationSnapshot& s : batch) composeSnapshot(s, point_, J);
    }
    emit snapshotsReady(batch);
    published_ = history.size();
  }
  const auto& events = filter_->events();
  FilterHealth health = health_;
  health.phase = filter_->phase();
  for (; eventsSeen_ < events.size(); ++eventsSeen_) {
    const FilterEvent& e = events[eventsSeen_];
    if (e.severity == FilterEvent::Severity::Info) continue;
    if (e.severity == FilterEvent::Severity::Warning) ++health.warnings;
    health.lastMessage = QString::fromStdString(e.message);
    health.events.push_back(e);
  }
  if (health.phase != health_.phase || health.warnings != health_.warnings ||
      health.lastMessage != health_.lastMessage) {
    health_ = health;
    emit healthChanged(health_);
  }
}

void FilterWorker::finish() {
  if (done_) return;
  done_ = true;
  publish();
  UnitCalibration calibration;
  try {
    calibration = calibrateUnit(samples_, spec_);
  } catch (const CalibrationInputError& error) {
    emit failed(QString::fromStdString(error.what()));
    return;
  }
  emit finished(calibration);
}

FilterThread::FilterThread(const SensorSpec& spec, QObject* parent)
    : QObject(parent), worker_(new FilterWorker(spec)) {
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(this, &FilterThread::pushRequested, worker_, &FilterWorker::push, Qt::QueuedConnection);
  connect(this, &FilterThread::finishRequested, worker_, &FilterWorker::finish, Qt::QueuedConnection);
  connect(this, &FilterThread::covarianceRequested, worker_, &FilterWorker::requestCovariance, Qt::QueuedConnection);
  connect(worker_, &FilterWorker::covarianceReady, this, &FilterThread::covarianceReady, Qt::QueuedConnection);
  connect(worker_, &FilterWorker::snapshotsReady, this, &FilterThread::snapshotsReady, Qt::QueuedConnection);
  connect(worker_, &FilterWorker::stageChanged, this, &FilterThread::stageChanged, Qt::QueuedConnection);
  connect(worker_, &FilterWorker::healthChanged, this, &FilterThread::healthChanged, Qt::QueuedConnection);
  connect(worker_, &FilterWorker::finished, this, &FilterThread::finished, Qt::QueuedConnection);
  connect(worker_, &FilterWorker::failed, this, &FilterThread::failed, Qt::QueuedConnection);
  thread_.start();
}

FilterThread::~FilterThread() {
  thread_.requestInterruption();
  thread_.quit();
  thread_.wait();
}

}  // namespace imucal::workbench
