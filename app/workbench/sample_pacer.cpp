#include "workbench/sample_pacer.h"

#include <algorithm>

namespace imucal::workbench {

std::size_t SamplePacer::due() {
  const double maxBatch = kMaxBatchTime * sampleRate_;
  if (speed_ > 0.0)
    owed_ = std::min(owed_ + static_cast<double>(clock_.restart()) * 1e-3 * sampleRate_ * speed_, maxBatch);
  else
    owed_ = maxBatch;
  const auto count = static_cast<std::size_t>(owed_);
  owed_ -= static_cast<double>(count);
  return count;
}

}  // namespace imucal::workbench
