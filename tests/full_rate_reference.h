#pragma once
// The calibration with every zero-motion update made, the reference that the still
// updates spanning several base intervals (filter.still_update_span) are held to:
// issue 28 bounds their difference by 0.1 of every sigma in the estimates and 0.1 % of
// every sigma.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "imucal/calibration/unit_calibration.h"

namespace imucal::testing {

struct FullRateDifference {
  double estimate = 0.0;  ///< largest |estimate - reference| / reference sigma
  double sigma = 0.0;     ///< largest |sigma / reference sigma - 1|, each without its inflation
  std::string estimateTerm, sigmaTerm;
  int passes = 0, referencePasses = 0;
};

inline SensorSpec fullRateSpec(SensorSpec spec) {
  spec.filter.stillUpdateSpan = 1;
  return spec;
}

inline FullRateDifference differenceFromFullRate(const UnitCalibration& c, const UnitCalibration& reference) {
  FullRateDifference d;
  d.passes = static_cast<int>(c.passes.size());
  d.referencePasses = static_cast<int>(reference.passes.size());
  const int terms = static_cast<int>(reference.run.final.sigma.size());
  for (int i = 0; i < terms; ++i) {
    const double sigma = reference.run.final.sigma(i);
    if (!(sigma > 0.0)) continue;  // a term the model does not hold
    const double e = std::abs(c.run.final.estimate(i) - reference.run.final.estimate(i)) / sigma;
    const double s = std::abs((c.run.final.sigma(i) / c.check.inflation) / (sigma / reference.check.inflation) - 1.0);
    const std::string name(kTermNames[static_cast<std::size_t>(i)]);
    if (e > d.estimate) {
      d.estimate = e;
      d.estimateTerm = name;
    }
    if (s > d.sigma) {
      d.sigma = s;
      d.sigmaTerm = name;
    }
  }
  return d;
}

/// `samples` calibrated with `spec` as it is and at full rate.
inline FullRateDifference differenceFromFullRate(const std::vector<ImuSample>& samples, const SensorSpec& spec) {
  return differenceFromFullRate(calibrateUnit(samples, spec), calibrateUnit(samples, fullRateSpec(spec)));
}

}  // namespace imucal::testing
