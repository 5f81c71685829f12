#pragma once
// The noise file of `imucal noise` (DESIGN.md section 13):
//   {"generator": "imucal noise", "log": ..., "spec": name, "samples": n, "duration_s": T,
//    "sample_rate_hz": r, "gaps": k,
//    "gyro":  {"x": {"arw_deg_sqrt_h": F, "bias_instability_deg_h": F,
//                    "random_walk_deg_h_sqrt_h": F,
//                    "allan_deviation": {"tau_s": [...], "deg_h": [...], "lower": [...], "upper": [...]}},
//              "y": ..., "z": ...},
//    "accel": {"x": {"vrw_ug_sqrt_hz": F, "bias_instability_ug": F, "random_walk_ug_sqrt_s": F,
//                    "allan_deviation": {"tau_s": [...], "ug": [...], ...}}, ...},
//    "spec_noise": {"gyro": {"arw_deg_sqrt_h": a, "bias_instability_deg_h": b, "bias_correlation_s": T},
//              "accel": {"vrw_ug_sqrt_hz": v, "bias_instability_ug": b, "bias_correlation_s": T}},
//    "kalibr": {"gyroscope_noise_density": ..., "gyroscope_random_walk": ...,
//               "accelerometer_noise_density": ..., "accelerometer_random_walk": ...}}
// with each figure F = {"value": v, "lower": l, "upper": u, "status": "measured" |
// "upper_bound" | "not_available", "tau_s": [from, to]}. The "spec_noise" block holds the
// spec's own keys, ready to merge into a spec: the white densities as RMS over the axes
// (as the model check reads them), and where every axis shows a floor, the Gauss-Markov
// bias whose Allan deviation peaks at the floor's height and tau (noise_figures.h). The
// "kalibr" block is what `imucal export --format kalibr --noise N.json` takes.

#include <QByteArray>
#include <optional>
#include <string>

#include "imucal/io/calibration_export.h"
#include "imucal/signal/noise_figures.h"

namespace imucal::io {

/// Where the noise came from, for the file.
struct NoiseSource {
  std::string log;
  std::string spec;
  /// The first still period where the noise is of it alone (s from the log's start).
  std::optional<std::pair<double, double>> stillPeriod;
};

QByteArray noiseReportJson(const NoiseReport& report, const NoiseSource& source);

/// A sensor's figures in the user's units (the spec's): the keys above and SI per unit.
struct NoiseDisplayUnits {
  const char* name;            ///< "gyro", "accel"
  const char* whiteKey;        ///< "arw_deg_sqrt_h"
  const char* instabilityKey;  ///< "bias_instability_deg_h"
  const char* walkKey;         ///< "random_walk_deg_h_sqrt_h"
  const char* adevKey;         ///< "deg_h": the Allan deviation's
  double adev, white, instability, walk;
};
/// Of sensor 0 (gyro) or 1 (accelerometer).
const NoiseDisplayUnits& noiseDisplayUnits(int sensor);

/// Kalibr's four numbers: RMS over the axes of the white densities and random walks (a
/// random walk that is only bounded counts with its bound, and the notes say so).
KalibrNoise kalibrNoiseOf(const NoiseReport& report);

/// A noise file read back whole, for the report's noise page (`imucal report --noise`).
struct NoiseFile {
  NoiseReport report;
  NoiseSource source;
};
/// Throws InputError (file, line, key, reason) for a missing or mistyped key, a
/// number that is not finite or negative, an unknown status, and curves whose arrays
/// differ in length.
NoiseFile readNoiseFile(const std::string& path);

/// The "kalibr" block of a noise file. Throws InputError (file, line, key, reason).
KalibrNoise readKalibrNoise(const std::string& path);

}  // namespace imucal::io
