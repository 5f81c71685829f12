#include "workbench/replay_source.h"

#include <algorithm>

namespace imucal::workbench {

namespace {
constexpr int kTickMs = 20;
constexpr double kMaxBatchTime = 10.0;  ///< at most this much data per tick (s)
}  // namespace

ReplaySource::ReplaySource(SampleBatch samples, double sampleRate, double speed, QString name,
                           QObject* parent)
    : DataSource(parent), samples_(std::move(samples)), sampleRate_(sampleRate), speed_(speed),
      name_(std::move(name)) {
  timer_.setInterval(kTickMs);
  connect(&timer_, &QTimer::timeout, this, &ReplaySource::tick);
}

void ReplaySource::start() {
  clock_.start();
  timer_.start();
}

void ReplaySource::stop() { timer_.stop(); }

QString ReplaySource::description() const { return tr("replay of %1").arg(name_); }

void ReplaySource::tick() {
  const double maxBatch = kMaxBatchTime * sampleRate_;
  if (speed_ > 0.0)
    owed_ = std::min(owed_ + static_cast<double>(clock_.restart()) * 1e-3 * sampleRate_ * speed_, maxBatch);
  else
    owed_ = maxBatch;
  const std::size_t count = std::min(static_cast<std::size_t>(owed_), samples_.size() - next_);
  owed_ -= static_cast<double>(count);
  const auto first = samples_.begin() + static_cast<std::ptrdiff_t>(next_);
  deliver(SampleBatch(first, first + static_cast<std::ptrdiff_t>(count)));
  next_ += count;
  if (next_ >= samples_.size()) {
    timer_.stop();
    emit ended();
  }
}

}  // namespace imucal::workbench
