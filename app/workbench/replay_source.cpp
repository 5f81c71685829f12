#include "workbench/replay_source.h"

#include <algorithm>

namespace imucal::workbench {

ReplaySource::ReplaySource(SampleBatch samples, double sampleRate, double speed, QString name,
                           QObject* parent)
    : DataSource(parent), samples_(std::move(samples)), name_(std::move(name)), pacer_(sampleRate, speed) {
  timer_.setInterval(SamplePacer::kTickMs);
  connect(&timer_, &QTimer::timeout, this, &ReplaySource::tick);
}

void ReplaySource::start() {
  pacer_.start();
  timer_.start();
}

void ReplaySource::stop() { timer_.stop(); }

QString ReplaySource::description() const { return tr("replay of %1").arg(name_); }

void ReplaySource::tick() {
  const std::size_t count = std::min(pacer_.due(), samples_.size() - next_);
  const auto first = samples_.begin() + static_cast<std::ptrdiff_t>(next_);
  deliver(SampleBatch(first, first + static_cast<std::ptrdiff_t>(count)));
  next_ += count;
  if (next_ >= samples_.size()) {
    timer_.stop();
    emit ended();
  }
}

}  // namespace imucal::workbench
