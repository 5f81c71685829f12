#include "imucal/model/sensor_spec.h"

#include <cmath>

#include "imucal/model/earth.h"
#include "imucal/model/units.h"

namespace imucal {

SensorSpec SensorSpec::defaults() {
  using namespace units;
  SensorSpec s;
  s.name = "MEMS simulation (paper Table 1)";
  s.gyro.bias = 20.0 * kDegPerHour;
  s.gyro.scale = 2000.0 * kPpm;
  s.gyro.nonorth = 500.0 * kArcsec;
  s.gyro.arw = 0.25 * kDegPerSqrtHour;
  s.accel.bias = 2.0 * kMilliG;
  s.accel.scale = 2000.0 * kPpm;
  s.accel.nonorth = 500.0 * kArcsec;
  s.accel.vrw = 100.0 * kMicroGPerSqrtHz;
  s.sampleRate = 100.0;
  s.site.latitude = 40.0 * kDeg;
  s.site.height = 50.0;
  s.site.heading = 0.0;
  s.filter.attitudeSigma = Eigen::Vector3d::Constant(5.0 * kArcmin);
  s.plan.rotationRate = 3.0 * kDeg;
  s.plan.rotationAngle = 90.0 * kDeg;
  return s;
}

double SensorSpec::gravity() const {
  return site.gravity > 0.0 ? site.gravity : earth::normalGravity(site.latitude, site.height);
}

TermVector TermGroupValues::perTerm() const {
  TermVector values;
  for (int i = 0; i < kTermCount; ++i) {
    switch (termKind(i)) {
      case TermKind::GyroBias: values(i) = gyroBias; break;
      case TermKind::AccelBias: values(i) = accelBias; break;
      case TermKind::ScaleFactor: values(i) = i < 15 ? gyroScale : accelScale; break;
      case TermKind::NonOrthogonality: values(i) = i < 15 ? gyroNonorth : accelNonorth; break;
      case TermKind::GSensitivity: values(i) = gSensitivity; break;
    }
  }
  return values;
}

TermVector SensorSpec::termPriorSigma() const {
  return TermGroupValues{gyro.bias,  gyro.scale,   gyro.nonorth,     accel.bias,
                         accel.scale, accel.nonorth, gyro.gSensitivity}
      .perTerm();
}

ErrorTerms SensorSpec::termsAtSpecMagnitude() const {
  return ErrorTerms::fromVector(termPriorSigma());
}

namespace {

void requireAtLeast(std::vector<SpecProblem>& problems, const char* key, double value,
                    double minimum, const char* what) {
  if (!std::isfinite(value) || value < minimum) problems.push_back({key, what});
}

void requirePositive(std::vector<SpecProblem>& problems, const char* key, double value) {
  if (!std::isfinite(value) || value <= 0.0) problems.push_back({key, "must be greater than 0"});
}

}  // namespace

std::vector<SpecProblem> validateSpec(const SensorSpec& s) {
  std::vector<SpecProblem> p;
  const char* nonNegative = "must not be negative";
  requireAtLeast(p, "gyro.bias_deg_h", s.gyro.bias, 0.0, nonNegative);
  requireAtLeast(p, "gyro.scale_ppm", s.gyro.scale, 0.0, nonNegative);
  requireAtLeast(p, "gyro.nonorth_arcsec", s.gyro.nonorth, 0.0, nonNegative);
  requireAtLeast(p, "gyro.arw_deg_sqrt_h", s.gyro.arw, 0.0, nonNegative);
  requireAtLeast(p, "gyro.bias_instability_deg_h", s.gyro.biasInstability, 0.0, nonNegative);
  requirePositive(p, "gyro.bias_correlation_s", s.gyro.biasCorrelationTime);
  requireAtLeast(p, "gyro.quantization_deg_s", s.gyro.quantization, 0.0, nonNegative);
  requireAtLeast(p, "gyro.range_deg_s", s.gyro.range, 0.0, nonNegative);
  requireAtLeast(p, "gyro.g_sensitivity_deg_s_g", s.gyro.gSensitivity, 0.0, nonNegative);
  requireAtLeast(p, "accel.bias_mg", s.accel.bias, 0.0, nonNegative);
  requireAtLeast(p, "accel.scale_ppm", s.accel.scale, 0.0, nonNegative);
  requireAtLeast(p, "accel.nonorth_arcsec", s.accel.nonorth, 0.0, nonNegative);
  requireAtLeast(p, "accel.vrw_ug_sqrt_hz", s.accel.vrw, 0.0, nonNegative);
  requireAtLeast(p, "accel.bias_instability_ug", s.accel.biasInstability, 0.0, nonNegative);
  requirePositive(p, "accel.bias_correlation_s", s.accel.biasCorrelationTime);
  requireAtLeast(p, "accel.quantization_mg", s.accel.quantization, 0.0, nonNegative);
  requireAtLeast(p, "accel.range_g", s.accel.range, 0.0, nonNegative);
  requirePositive(p, "sample_rate_hz", s.sampleRate);
  // At a pole the navigation frame's east and north, and the filter's tan(latitude), are
  // not defined (at 90 the filter diverged at once; at 89.999 it calibrates).
  if (!(std::abs(s.site.latitude) <= 89.99 * units::kDeg))
    p.push_back({"site.latitude_deg", "must lie between -89.99 and 89.99 (at a pole north is not defined)"});
  if (!(std::abs(s.site.height) <= 1e5))
    p.push_back({"site.height_m", "must lie between -100000 and 100000"});
  if (!std::isfinite(s.site.heading)) p.push_back({"site.heading_deg", "must be a number"});
  for (int i = 0; i < 3; ++i)
    requireAtLeast(p, "filter.attitude_sigma_arcmin", s.filter.attitudeSigma(i), 0.0, nonNegative);
  requirePositive(p, "filter.zupt_sigma_m_s", s.filter.zuptSigma);
  requirePositive(p, "filter.position_sigma_m", s.filter.positionSigma);
  requireAtLeast(p, "filter.turning_sigma_factor", s.filter.turningSigmaFactor, 1.0,
                 "must be at least 1");
  requireAtLeast(p, "filter.turn_span_rate_deg_s", s.filter.turnSpanRate, 0.0, nonNegative);
  requirePositive(p, "filter.update_rate_hz", s.filter.updateRate);
  requireAtLeast(p, "filter.start_still_s", s.filter.startStill, 2.0,
                 "must be at least 2 (the still detector needs 1.8 s to decide)");
  if (s.log.preambleLines < 0) p.push_back({"log.preamble_lines", nonNegative});
  if (s.filter.maxPasses < 1 || s.filter.maxPasses > 20)
    p.push_back({"filter.max_passes", "must lie between 1 and 20"});
  if (s.filter.stillUpdateSpan < 1 || s.filter.stillUpdateSpan > 20)
    p.push_back({"filter.still_update_span", "must lie between 1 and 20"});
  requireAtLeast(p, "plan.rotation_rate_deg_s", s.plan.rotationRate, 0.0, nonNegative);
  requireAtLeast(p, "plan.rotation_angle_deg", s.plan.rotationAngle, 0.0, nonNegative);
  requireAtLeast(p, "plan.dwell_s", s.plan.dwell, 0.0, nonNegative);
  requireAtLeast(p, "plan.initial_still_s", s.plan.initialStill, 0.0, nonNegative);
  requireAtLeast(p, "plan.final_still_s", s.plan.finalStill, 0.0, nonNegative);
  requireAtLeast(p, "plan.target_observability", s.plan.targetObservability, 0.0, nonNegative);
  const TermGroupValues& target = s.plan.targetSigma;
  requireAtLeast(p, "plan.target_sigma.gyro_bias_deg_h", target.gyroBias, 0.0, nonNegative);
  requireAtLeast(p, "plan.target_sigma.gyro_scale_ppm", target.gyroScale, 0.0, nonNegative);
  requireAtLeast(p, "plan.target_sigma.gyro_nonorth_arcsec", target.gyroNonorth, 0.0, nonNegative);
  requireAtLeast(p, "plan.target_sigma.accel_bias_ug", target.accelBias, 0.0, nonNegative);
  requireAtLeast(p, "plan.target_sigma.accel_scale_ppm", target.accelScale, 0.0, nonNegative);
  requireAtLeast(p, "plan.target_sigma.accel_nonorth_arcsec", target.accelNonorth, 0.0, nonNegative);
  if (s.plan.maxRotations < 0) p.push_back({"plan.max_rotations", nonNegative});
  requireAtLeast(p, "hand_motion.axis_error_deg", s.handMotion.axisError, 0.0, nonNegative);
  if (!(s.handMotion.rateUnevenness >= 0.0 && s.handMotion.rateUnevenness <= 0.9))
    p.push_back({"hand_motion.rate_unevenness", "must lie between 0 and 0.9"});
  if (!s.handMotion.leverArm.allFinite() || s.handMotion.leverArm.norm() > 1.0)
    p.push_back({"hand_motion.lever_arm_m", "must be finite and shorter than 1 m"});
  requireAtLeast(p, "hand_motion.carry_m", s.handMotion.carry, 0.0, nonNegative);
  requireAtLeast(p, "hand_motion.hold_rate_deg_s", s.handMotion.holdRate, 0.0, nonNegative);
  requireAtLeast(p, "filter.turn_closure_deg", s.filter.turnClosure, 0.0, nonNegative);
  requireAtLeast(p, "site.gravity_m_s2", s.site.gravity, 0.0, nonNegative);
  requireAtLeast(p, "simulation.g_sensitivity_deg_s_g", s.simulation.gSensitivity, 0.0, nonNegative);
  requireAtLeast(p, "simulation.hold_rate_deg_s", s.simulation.holdRate, 0.0, nonNegative);
  requireAtLeast(p, "simulation.turn_closure_deg", s.simulation.turnClosure, 0.0, nonNegative);
  requirePositive(p, "simulation.noise_factor", s.simulation.noiseFactor);
  requireAtLeast(p, "simulation.warm_up_drift_deg_h", s.simulation.warmUpDrift, 0.0, nonNegative);
  requirePositive(p, "simulation.warm_up_time_s", s.simulation.warmUpTime);
  requireAtLeast(p, "simulation.gyro_random_walk_deg_h_sqrt_h", s.simulation.gyroRandomWalk, 0.0, nonNegative);
  requireAtLeast(p, "simulation.accel_random_walk_ug_sqrt_s", s.simulation.accelRandomWalk, 0.0, nonNegative);
  return p;
}

}  // namespace imucal
