#include "imucal/calibration/first_still_noise.h"

#include "imucal/calibration/unit_calibration.h"

namespace imucal {

StillPeriodNoise firstStillNoise(const std::vector<ImuSample>& samples, const SensorSpec& spec) {
  StillPeriodNoise out;
  out.still = filterStartPeriod(samples, spec);
  out.report = noiseOfSamples(samples, out.still.first, out.still.last + 1);
  return out;
}

}  // namespace imucal
