#pragma once
// The sensor spec (DESIGN.md section 9) in SI units. The JSON form, with a display
// unit in every key, is read and written by imucal/io/sensor_spec_json.h; the defaults
// here are the documented defaults of missing keys (paper, Table 1).

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "imucal/model/error_model.h"

namespace imucal {

struct GyroSpec {
  double bias = 0.0;             ///< turn-on bias 1-sigma (rad/s)
  double scale = 0.0;            ///< scale-factor error 1-sigma (ratio)
  double nonorth = 0.0;          ///< non-orthogonality 1-sigma (rad)
  double arw = 0.0;              ///< angular random walk (rad/sqrt(s))
  double biasInstability = 0.0;  ///< Gauss-Markov bias 1-sigma (rad/s); 0: none
  double biasCorrelationTime = 100.0;  ///< its correlation time (s)
  double quantization = 0.0;     ///< output resolution (rad/s); 0: none
  double range = 0.0;            ///< full scale (rad/s); 0: not known
  /// g-sensitivity 1-sigma, each of the nine entries of G (rad/s per m/s^2); 0: the
  /// model has no G (21 terms, README "Gyro g-sensitivity").
  double gSensitivity = 0.0;
};

struct AccelSpec {
  double bias = 0.0;             ///< m/s^2
  double scale = 0.0;            ///< ratio
  double nonorth = 0.0;          ///< rad
  double vrw = 0.0;              ///< velocity random walk (m/s^2/sqrt(Hz))
  double biasInstability = 0.0;  ///< m/s^2
  double biasCorrelationTime = 100.0;  ///< s
  double quantization = 0.0;     ///< m/s^2
  double range = 0.0;            ///< m/s^2
};

struct SiteSpec {
  double latitude = 0.0;  ///< rad
  double height = 0.0;    ///< m
  double heading = 0.0;   ///< azimuth of body x at the start, North to East (rad)
};

struct FilterSpec {
  Eigen::Vector3d attitudeSigma = Eigen::Vector3d::Zero();  ///< initial phi 1-sigma E, N, U (rad)
  double zuptSigma = 0.01;          ///< zero-velocity measurement sigma (m/s)
  double positionSigma = 0.01;      ///< zero-position-change sigma (m)
  double turningSigmaFactor = 1.0;  ///< measurement sigma multiplier while turning
  double updateRate = 100.0;        ///< zero-velocity updates per second (at most the sample rate)
  double startStill = 10.0;         ///< still time the filter starts from (s), DESIGN.md section 5
  /// Filter passes at most when re-linearizing to a fixed point (DESIGN.md section 12.2).
  int maxPasses = 5;
};

/// One value per group of terms (the six groups of the prior and of plan.target_sigma).
struct TermGroupValues {
  double gyroBias = 0.0;     ///< rad/s
  double gyroScale = 0.0;    ///< ratio
  double gyroNonorth = 0.0;  ///< rad
  double accelBias = 0.0;    ///< m/s^2
  double accelScale = 0.0;   ///< ratio
  double accelNonorth = 0.0; ///< rad
  double gSensitivity = 0.0; ///< rad/s per m/s^2 (no plan.target_sigma group: 0 there)

  /// The group's value for each of the terms, in state order.
  TermVector perTerm() const;
};

struct PlanSpec {
  double rotationRate = 0.0;      ///< rad/s
  double rotationAngle = 0.0;     ///< rad
  double dwell = 0.0;             ///< still time after each turn (s)
  double initialStill = 60.0;     ///< s
  double finalStill = 60.0;       ///< s
  double targetObservability = 10.0;  ///< 0: none (then targetSigma sets the targets)
  /// The 1-sigma each group should reach (SI); 0: no target for that group.
  TermGroupValues targetSigma;
  int maxRotations = 50;
};

/// Raw counts in a log: value_SI = (counts - offset) * scale, per axis.
struct RawCountsSpec {
  Eigen::Vector3d gyroScale = Eigen::Vector3d::Zero();   ///< rad/s per count; 0: not given
  Eigen::Vector3d gyroOffset = Eigen::Vector3d::Zero();  ///< counts
  Eigen::Vector3d accelScale = Eigen::Vector3d::Zero();  ///< m/s^2 per count; 0: not given
  Eigen::Vector3d accelOffset = Eigen::Vector3d::Zero(); ///< counts
};

/// How a hand rotation differs from a turntable's, for the simulator.
struct HandMotionSpec {
  double axisError = 0.0;       ///< 1-sigma tilt of the rotation axis (rad)
  double rateUnevenness = 0.0;  ///< relative rate modulation amplitude, in [0, 0.9]
  Eigen::Vector3d leverArm = Eigen::Vector3d::Zero();  ///< sensor from the rotation centre, body (m)
  /// The unit is carried while it turns: each turn moves it by up to this far (m),
  /// horizontally; the filter then holds position only within a still period
  /// (README "A unit carried between poses"). 0: it turns in place.
  double carry = 0.0;
};

/// The log's own column names mapped to the canonical ones (`gx_deg_s`, `sample`, ...),
/// for logs written by other software.
using ColumnMap = std::vector<std::pair<std::string, std::string>>;

/// How a log written by other software differs from the canonical form (imu_log_csv.h).
struct LogFormatSpec {
  ColumnMap columns;          ///< log.columns
  int preambleLines = 0;      ///< log.preamble_lines: lines before the header that are no `#` comments
  bool timeFromRows = false;  ///< log.time "rows": no time column; row k at k / sample_rate_hz
};

struct SensorSpec {
  std::string name;
  GyroSpec gyro;
  AccelSpec accel;
  double sampleRate = 100.0;  ///< Hz
  SiteSpec site;
  FilterSpec filter;
  PlanSpec plan;
  RawCountsSpec raw;
  HandMotionSpec handMotion;
  LogFormatSpec log;

  /// The spec of DESIGN.md section 9 (paper, Table 1), also the defaults of missing keys.
  static SensorSpec defaults();

  /// Whether the model has the gyro's g-sensitivity (gyro.g_sensitivity_deg_s_g > 0).
  bool hasGSensitivity() const { return gyro.gSensitivity > 0.0; }
  /// The number of terms of the model: 21, or 30 with g-sensitivity.
  int termCount() const { return imucal::termCount(hasGSensitivity()); }
  /// Whether the unit is carried between poses (hand_motion.carry_m > 0).
  bool carried() const { return handMotion.carry > 0.0; }

  /// Prior 1-sigma of the terms in state order: the spec values (0 for G without
  /// g-sensitivity).
  TermVector termPriorSigma() const;
  /// All terms at their spec magnitude with a positive sign (the paper's Table 2 truth).
  ErrorTerms termsAtSpecMagnitude() const;
};

/// One thing wrong with a spec: the JSON key path ("gyro.arw_deg_sqrt_h") and why.
struct SpecProblem {
  std::string key;
  std::string reason;
};

/// Checks ranges and consistency; an empty list means the spec is usable.
std::vector<SpecProblem> validateSpec(const SensorSpec& spec);

}  // namespace imucal
