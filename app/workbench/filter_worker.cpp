#include "workbench/filter_worker.h"

namespace imucal::workbench {

namespace {
constexpr qint64 kPublishIntervalMs = 100;  // about 10 Hz, the plots' replot rate
}

FilterWorker::FilterWorker(const SensorSpec& spec) : filter_(spec) { sincePublish_.start(); }

void FilterWorker::push(const SampleBatch& samples) {
  if (done_) return;
  for (const ImuSample& s : samples) filter_.push(s);
  if (sincePublish_.elapsed() >= kPublishIntervalMs) publish();
}

void FilterWorker::publish() {
  sincePublish_.restart();
  const auto& history = filter_.history();
  if (history.size() > published_) {
    emit snapshotsReady(SnapshotBatch(history.begin() + static_cast<std::ptrdiff_t>(published_), history.end()));
    published_ = history.size();
  }
  const auto& events = filter_.events();
  FilterHealth health = health_;
  health.phase = filter_.phase();
  for (; eventsSeen_ < events.size(); ++eventsSeen_) {
    const FilterEvent& e = events[eventsSeen_];
    if (e.severity == FilterEvent::Severity::Info) continue;
    if (e.severity == FilterEvent::Severity::Warning) ++health.warnings;
    health.lastMessage = QString::fromStdString(e.message);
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
  CalibrationRun run;
  try {
    run = finishRun(filter_);
  } catch (const CalibrationInputError& error) {
    publish();
    emit failed(QString::fromStdString(error.what()));
    return;
  }
  publish();  // the snapshot that finishing recorded
  emit finished(run);
}

FilterThread::FilterThread(const SensorSpec& spec, QObject* parent)
    : QObject(parent), worker_(new FilterWorker(spec)) {
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(this, &FilterThread::pushRequested, worker_, &FilterWorker::push, Qt::QueuedConnection);
  connect(this, &FilterThread::finishRequested, worker_, &FilterWorker::finish, Qt::QueuedConnection);
  connect(worker_, &FilterWorker::snapshotsReady, this, &FilterThread::snapshotsReady, Qt::QueuedConnection);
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
