#pragma once
// The sensor spec (DESIGN.md section 9) in SI units. The JSON form, with a display
// unit in every key, is read and written by imucal/io/sensor_spec_json.h; the defaults
// here are the documented defaults of missing keys (paper, Table 1), but for those of
// DESIGN.md section 13: a spec file without them is a hand session whose model options
// are "auto", where defaults() is the paper's simulation (a fixed centre, options off).

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "imucal/model/error_model.h"

namespace imucal {

/// How the spec sets a model option that a datasheet does not give (DESIGN.md section
/// 13): "auto" (the default of a spec file) lets the log decide before the filter runs
/// (calibration/model_options.h), "off" leaves the effect out of the model, a number
/// sets it. The option's value in force sits beside its setting: the spec's number, what
/// the log decided, or 0 (off, or auto before a log decided it). Only Auto changes what
/// is used: Off and Value both take the value in force as it is.
enum class OptionSetting { Auto, Off, Value };

struct GyroSpec {
  double bias = 0.0;             ///< turn-on bias 1-sigma (rad/s)
  double scale = 0.0;            ///< scale-factor error 1-sigma (ratio)
  double nonorth = 0.0;          ///< non-orthogonality 1-sigma (rad)
  double arw = 0.0;              ///< angular random walk (rad/sqrt(s))
  double biasInstability = 0.0;  ///< Gauss-Markov bias 1-sigma (rad/s); 0: none
  double biasCorrelationTime = 100.0;  ///< its correlation time (s)
  double quantization = 0.0;     ///< output resolution (rad/s); 0: none
  double range = 0.0;            ///< full scale (rad/s); 0: not known
  /// g-sensitivity 1-sigma, each of the nine entries of G (rad/s per m/s^2), in force;
  /// 0: the model has no G (21 terms, README "Gyro g-sensitivity").
  double gSensitivity = 0.0;
  OptionSetting gSensitivitySetting = OptionSetting::Off;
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
  /// Local gravity (m/s^2) where the user knows it; 0: the normal gravity formula,
  /// whose error the model check allows for (kNormalGravityError).
  double gravity = 0.0;
};

/// What the normal gravity formula may miss of a site's gravity (1-sigma, m/s^2): local
/// anomalies of about 50 mGal, up to a few hundred in mountains.
inline constexpr double kNormalGravityError = 5e-4;

struct FilterSpec {
  Eigen::Vector3d attitudeSigma = Eigen::Vector3d::Zero();  ///< initial phi 1-sigma E, N, U (rad)
  double zuptSigma = 0.01;          ///< zero-velocity measurement sigma (m/s)
  double positionSigma = 0.01;      ///< zero-position-change sigma (m)
  double turningSigmaFactor = 1.0;  ///< measurement sigma multiplier while turning
  /// A turn, a motion whose rate reaches turningRateThreshold, spans every sample about
  /// it above this rate (rad/s; TurnDetector); 0: half the threshold, unless
  /// calibrateUnit sizes it from the log's held poses (turnSpanFromHolds).
  double turnSpanRate = 0.0;
  double updateRate = 100.0;        ///< zero-velocity updates per second (at most the sample rate)
  /// While the unit is still, one update spans this many of updateRate's intervals, made
  /// once at their mean time with their information (CalibrationFilter::
  /// closeBaseInterval); 1: every one. Within 0.1 sigma and 0.1 % of 1 (docs/profile.md).
  int stillUpdateSpan = 3;
  double startStill = 10.0;         ///< still time the filter starts from (s), DESIGN.md section 5
  /// Filter passes at most when re-linearizing to a fixed point (DESIGN.md section 12.2).
  int maxPasses = 5;
  /// Turn closure (turn_closure.h), in force: the attitude 1-sigma per axis (rad) that a
  /// motion leaves for each sqrt(g s) of specific force beyond gravity it holds; 0: none.
  double turnClosure = 0.0;
  OptionSetting turnClosureSetting = OptionSetting::Off;
  /// Auto: the ARW and VRW in force are the first still period's where they differ from
  /// the spec's beyond what its length can tell (model_options.h); Off: the spec's.
  OptionSetting noiseSetting = OptionSetting::Off;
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

/// How the unit is turned: by hand (the default of a spec file) or about a fixed centre.
/// The simulator makes the hand's motion from axisError .. carry; the filter models a
/// carry and the rotation during holds.
struct HandMotionSpec {
  double axisError = 0.0;       ///< 1-sigma tilt of the rotation axis (rad)
  double rateUnevenness = 0.0;  ///< relative rate modulation amplitude, in [0, 0.9]
  Eigen::Vector3d leverArm = Eigen::Vector3d::Zero();  ///< sensor from the rotation centre, body (m)
  /// The unit is carried while it turns: each turn moves it by up to this far (m),
  /// horizontally; the filter then holds position only within a still period
  /// (README "A unit carried between poses"). 0: it turns in place.
  double carry = 0.0;
  /// The unit turns about a fixed centre (a turntable, a gimbal): a spec file that says
  /// so has no carry. A spec file without the key is a hand session, carried by
  /// kHandCarry unless carry_m says (the spec reader sets carry; carried() reads it).
  bool fixedCentre = true;
  /// The hand's rotation rate while it holds the unit still, RMS per axis (rad/s), in
  /// force (model_options.h, model_check.h); 0: the unit rests.
  double holdRate = 0.0;
  OptionSetting holdRateSetting = OptionSetting::Off;
};

/// How far a hand carries the unit while it turns, where the spec does not say (m).
inline constexpr double kHandCarry = 0.3;

/// What the simulated unit does beyond the spec's model (DESIGN.md section 13 rule 2):
/// the effects that the spec leaves to the log ("auto") or out ("off"), at these sizes.
/// Each 0 takes the spec's value in force (the simulator makes what the model holds).
struct SimulationSpec {
  double gSensitivity = 0.0;   ///< 1-sigma of each G entry (rad/s per m/s^2)
  double holdRate = 0.0;       ///< the hand's rate during a hold, RMS per axis (rad/s)
  double turnClosure = 0.0;    ///< as FilterSpec::turnClosure (rad per sqrt(g s))
  double noiseFactor = 1.0;    ///< the unit's white noise over the spec's ARW and VRW
  double warmUpDrift = 0.0;    ///< gyro bias change over the warm-up, 1-sigma per axis (rad/s)
  double warmUpTime = 300.0;   ///< its time constant (s): the bias is b + d exp(-t / tau)
  /// A hand's bad moments, each in the middle of the still after that turn (1: the
  /// first; 0: none): a knock, a drop of a few centimetres, a brief grip during the hold
  /// and a double turn (their sizes: trajectory.h, BadMoment).
  struct BadMomentTurns {
    int knock = 0;
    int drop = 0;
    int grip = 0;
    int doubleTurn = 0;
  } badMoments;
  /// A random walk of the bias, K per axis (rad/s per sqrt(s), m/s^2 per sqrt(s)): the
  /// Allan deviation's +1/2 line K sqrt(tau / 3) (noise_figures.h); 0: none.
  double gyroRandomWalk = 0.0;
  double accelRandomWalk = 0.0;
};

/// The log's own column names mapped to the canonical ones (`gx_deg_s`, `sample`, ...),
/// for logs written by other software.
using ColumnMap = std::vector<std::pair<std::string, std::string>>;

/// How a log written by other software differs from the canonical form (imu_log_csv.h).
struct LogFormatSpec {
  ColumnMap columns;          ///< log.columns
  int preambleLines = 0;      ///< log.preamble_lines: lines before the header that are no `#` comments
  bool timeFromRows = false;  ///< log.time "rows": no time column; row k at k / sample_rate_hz
  /// log.header: the column names of a log that has no header line, comma-separated as
  /// a header would give them ("ax_counts,ay_counts,az_counts,gx_counts,gy_counts,gz_counts");
  /// empty: the log's first line that is no comment is its header.
  std::string header;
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
  SimulationSpec simulation;

  /// The spec of DESIGN.md section 9 (paper, Table 1) as the paper simulates it: turned
  /// about a fixed centre, every model option off.
  static SensorSpec defaults();

  /// Whether the model has the gyro's g-sensitivity (gyro.g_sensitivity_deg_s_g > 0).
  bool hasGSensitivity() const { return gyro.gSensitivity > 0.0; }
  /// The number of terms of the model: 21, or 30 with g-sensitivity.
  int termCount() const { return imucal::termCount(hasGSensitivity()); }
  /// Whether the unit is carried between poses (hand_motion.carry_m > 0).
  bool carried() const { return handMotion.carry > 0.0; }
  /// The site's gravity: site.gravity_m_s2, or the normal gravity formula's.
  double gravity() const;
  /// What the simulator makes of each effect: the simulation section's size, or where
  /// that is 0 the value in force of the model's option.
  double simulatedGSensitivity() const { return simulation.gSensitivity > 0.0 ? simulation.gSensitivity : gyro.gSensitivity; }
  double simulatedHoldRate() const { return simulation.holdRate > 0.0 ? simulation.holdRate : handMotion.holdRate; }
  double simulatedTurnClosure() const {
    return simulation.turnClosure > 0.0 ? simulation.turnClosure : filter.turnClosure;
  }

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
