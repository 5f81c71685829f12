#include "workbench/data_source.h"

namespace imucal::workbench {

void DataSource::requestTurn(const Turn&, double) {}

void DataSource::deliver(const SampleBatch& samples) {
  if (samples.empty()) return;
  counters_.samples += static_cast<long long>(samples.size());
  emit samplesArrived(samples);
  emit countersChanged(counters_);
}

}  // namespace imucal::workbench
