#pragma once
// The per-term table of `imucal plan` and `imucal analyze`: each term's predicted
// observability and 1-sigma beside its target (plan_target.h), in display units.

#include "imucal/model/sensor_spec.h"

namespace imucal::cli {

/// Prints the table (the terms with a prior) and the verdict line; returns the number
/// of terms below target.
int printTermTable(const SensorSpec& spec, const TermVector& observability, const TermVector& sigma);

}  // namespace imucal::cli
