#pragma once
// The noise of a calibration log's first still period (filterStartPeriod): where the
// filter starts and the model check reads the noise (still_noise.h), so the one
// stretch of a calibration log whose Allan deviation is of the sensor alone. The
// Noise tab, the report's noise page and `imucal noise --first-still` show it.

#include <vector>

#include "imucal/model/imu_sample.h"
#include "imucal/model/sensor_spec.h"
#include "imucal/signal/noise_figures.h"
#include "imucal/signal/still_detector.h"

namespace imucal {

struct StillPeriodNoise {
  StillPeriod still;
  NoiseReport report;
};

/// Throws CalibrationInputError where the log has no still start (filterStartPeriod).
StillPeriodNoise firstStillNoise(const std::vector<ImuSample>& samples, const SensorSpec& spec);

}  // namespace imucal
