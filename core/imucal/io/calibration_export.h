#pragma once
// A calibration in the files other software loads (`imucal export`, the workbench's
// Export menu). Ours (io/compensation_json.h), SI:
//     f = (I + dKa)^-1 (f~ - Ba),   w = (I + dKg)^-1 (w~ - Bg - G f)
// and theirs, with the exact transforms (README, "Exports"):
//
//  * kalibr: the imu chain yaml that Kalibr writes and OpenVINS reads (imu0: noise
//    densities, random walks, rostopic, update_rate; model "kalibr" with Tw,
//    R_IMUtoGYRO, Ta, R_IMUtoACC, Tg), which OpenVINS applies as
//    a = R_IMUtoACC' Ta^-1 (a_m - b_a) and w = R_IMUtoGYRO' Tw^-1 (w_m - b_g - Tg a), its
//    "kalibr" model taking Tw^-1 and Ta^-1 lower triangular: Ta = I + dKa (lower
//    triangular already), R_IMUtoACC = I; (I + dKg)^-1 = Q L (Q a rotation, L lower
//    triangular with a positive diagonal), Tw = L^-1, R_IMUtoGYRO = Q'; Tg = G. OpenVINS
//    estimates the biases online: Bg and Ba go in keys of their own
//    (imucal_gyroscope_bias, imucal_accelerometer_bias) that it does not read. The noise
//    is the spec's: ARW and VRW are the densities, and a Gauss-Markov bias of
//    instability s and correlation time T the random walk s sqrt(2 / T) that drives it.
//  * imutk: imu_tk's two calibration files (CalibratedTriad: 9 numbers of the
//    misalignment T by rows, 9 of the scale K by rows, 3 of the bias B), X' = T K (X - B),
//    T with a unit diagonal, K diagonal: K = diag(M), T = M K^-1 for M = (I + dKa)^-1
//    and (I + dKg)^-1, B = Ba, Bg. imu_tk's model has no G: refused where G is not 0.
//  * imucal-json: mad-lab-fau/imucal's FerrarisCalibrationInfo (format 2.0.0),
//    a = R_a^-1 K_a^-1 (a_raw - b_a), g = R_g^-1 K_g^-1 (g_raw - K_ga a - b_g), in m/s^2
//    and deg/s: K_a R_a = I + dKa with K_a the rows' norms (R_a's rows unit vectors, the
//    axes' directions), K_g R_g = I + dKg likewise, b_a = Ba, b_g = Bg, K_ga = G (deg/s
//    per m/s^2).
//  * c-header: the two matrices and biases as C arrays of double (17 digits, exact) and
//    a function that applies them, for firmware.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "imucal/model/error_model.h"
#include "imucal/model/sensor_spec.h"

namespace imucal::io {

enum class ExportFormat { Kalibr, ImuTk, ImucalJson, CHeader };

/// The formats by their command-line names, in the order the help lists them.
struct ExportFormatName {
  ExportFormat format;
  std::string_view name;  ///< "kalibr"
};
const std::vector<ExportFormatName>& exportFormats();
std::optional<ExportFormat> exportFormatByName(std::string_view name);

/// The noise of a Kalibr imu yaml, in Kalibr's units (SI per sqrt(Hz)), one number per
/// sensor; `notes` comments on where they came from.
struct KalibrNoise {
  double gyroNoiseDensity = 0.0;   ///< rad/s/sqrt(Hz)
  double gyroRandomWalk = 0.0;     ///< rad/s^2/sqrt(Hz)
  double accelNoiseDensity = 0.0;  ///< m/s^2/sqrt(Hz)
  double accelRandomWalk = 0.0;    ///< m/s^3/sqrt(Hz)
  double updateRate = 0.0;         ///< Hz: the recording's sample rate
  std::vector<std::string> notes;  ///< written as comments above the values
};

/// The spec's noise and sample rate in Kalibr's terms (the header's comment); a random walk the spec
/// does not give (no bias instability or correlation time) is 0, and a note says so.
KalibrNoise kalibrNoiseOf(const SensorSpec& spec);

/// Kalibr's own imu.yaml, the noise alone (what `kalibr_calibrate_imu_camera --imu`
/// reads: flat keys, plain YAML), for `imucal noise --kalibr`.
std::string kalibrNoiseYaml(const KalibrNoise& noise, const std::string& topic, const std::string& source);

/// What an export says besides the terms.
struct ExportContext {
  std::string source;  ///< the calibration file's name, for the comments
  std::string topic = "/imu0";
  KalibrNoise noise;
};

/// One file to write.
struct ExportedFile {
  std::string path;
  std::string bytes;
};

/// The files of `format` for `terms`: one at `outPath`, but for imutk two, the
/// accelerometer's and the gyro's, named after it (imu.calib: imu_acc.calib and
/// imu_gyro.calib). Throws std::invalid_argument where the format cannot hold the terms
/// (G in imutk), saying why.
std::vector<ExportedFile> exportCalibration(ExportFormat format, const ErrorTerms& terms, const ExportContext& context,
                                            const std::string& outPath);

/// Writes those files, each atomically (atomic_file.h); returns their paths. Throws
/// InputError naming `context.source` where the format cannot hold the terms.
std::vector<std::string> writeExportedCalibration(ExportFormat format, const ErrorTerms& terms,
                                                  const ExportContext& context, const std::string& outPath);

}  // namespace imucal::io
