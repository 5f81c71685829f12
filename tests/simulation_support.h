#pragma once
// Shared by the tests that simulate a session: a preset, and the simulated IMU along a
// path with given true errors.

#include <cstdint>
#include <string>
#include <vector>

#include "imucal/sim/imu_simulator.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/sim/trajectory.h"

namespace imucal::testing {

/// A preset of resources/presets by file name.
inline SensorSpec presetSpec(const std::string& file) {
  return io::readSensorSpec(IMUCAL_SOURCE_DIR "/resources/presets/" + file);
}

/// The IMU along `path` (hand motion from the spec), every random stream from `seed`;
/// `noise` false: no white noise, drift or quantization.
inline std::vector<ImuSample> simulateSession(const SensorSpec& spec, const RotationSequence& path,
                                              const ErrorTerms& truth, std::uint64_t seed, bool noise = true) {
  SimulationOptions options;
  options.seed = seed;
  options.whiteNoise = options.biasDrift = options.quantization = noise;
  return ImuSimulator(buildTrajectory(path, spec, seed), spec, truth, options).remaining();
}

/// The samples compensated with `terms`: what `imucal apply` writes.
inline std::vector<ImuSample> compensated(std::vector<ImuSample> samples, const ErrorTerms& terms) {
  const SampleCompensation compensate(terms);
  for (ImuSample& s : samples) s = compensate(s);
  return samples;
}

}  // namespace imucal::testing
