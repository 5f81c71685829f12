#include "imucal/io/spec_limits.h"

#include <array>
#include <utility>

#include "imucal/io/input_limits.h"

namespace imucal::io {

namespace {

struct KeyLimit {
  std::string_view key;
  SpecLimit limit;
};

// Wide enough for any real unit, from navigation grade to the cheapest MEMS read with
// datasheet factors; narrow enough that no product of two of them overflows.
constexpr std::array kLimits = {
    KeyLimit{"gyro.bias_deg_h", {0.0, 1e6}},
    KeyLimit{"gyro.scale_ppm", {0.0, 1e5}},
    KeyLimit{"gyro.nonorth_arcsec", {0.0, 1e5}},
    KeyLimit{"gyro.arw_deg_sqrt_h", {0.0, 1e3}},
    KeyLimit{"gyro.bias_instability_deg_h", {0.0, 1e6}},
    KeyLimit{"gyro.bias_correlation_s", {1e-3, 1e7}},
    KeyLimit{"gyro.quantization_deg_s", {0.0, 100.0}},
    KeyLimit{"gyro.range_deg_s", {0.0, 1e5}},
    KeyLimit{"gyro.g_sensitivity_deg_s_g", {0.0, 100.0}},
    KeyLimit{"accel.bias_mg", {0.0, 1e4}},
    KeyLimit{"accel.scale_ppm", {0.0, 1e5}},
    KeyLimit{"accel.nonorth_arcsec", {0.0, 1e5}},
    KeyLimit{"accel.vrw_ug_sqrt_hz", {0.0, 1e6}},
    KeyLimit{"accel.bias_instability_ug", {0.0, 1e7}},
    KeyLimit{"accel.bias_correlation_s", {1e-3, 1e7}},
    KeyLimit{"accel.quantization_mg", {0.0, 1e4}},
    KeyLimit{"accel.range_g", {0.0, 1e4}},
    KeyLimit{"sample_rate_hz", {1.0, limits::kLogSampleRateHz}},
    KeyLimit{"site.latitude_deg", {-90.0, 90.0}},
    KeyLimit{"site.height_m", {-1e5, 1e5}},
    KeyLimit{"site.heading_deg", {-360.0, 360.0}},
    KeyLimit{"filter.attitude_sigma_arcmin", {0.0, 10800.0}},
    KeyLimit{"filter.zupt_sigma_m_s", {1e-6, 100.0}},
    KeyLimit{"filter.position_sigma_m", {1e-6, 1000.0}},
    KeyLimit{"filter.turning_sigma_factor", {1.0, 1e4}},
    KeyLimit{"filter.turn_span_rate_deg_s", {0.0, 1e4}},
    KeyLimit{"filter.update_rate_hz", {0.01, limits::kLogSampleRateHz}},
    KeyLimit{"filter.start_still_s", {2.0, limits::kPlanSeconds}},
    KeyLimit{"filter.max_passes", {1.0, 20.0}},
    KeyLimit{"filter.still_update_span", {1.0, 20.0}},
    KeyLimit{"log.preamble_lines", {0.0, 1000.0}},
    KeyLimit{"plan.rotation_rate_deg_s", {limits::kTurnRateMinDegS, limits::kTurnRateMaxDegS, true}},
    KeyLimit{"plan.rotation_angle_deg", {0.0, limits::kTurnAngleDeg}},
    KeyLimit{"plan.dwell_s", {0.0, limits::kPlanSeconds}},
    KeyLimit{"plan.initial_still_s", {0.0, limits::kPlanSeconds}},
    KeyLimit{"plan.final_still_s", {0.0, limits::kPlanSeconds}},
    KeyLimit{"plan.target_observability", {0.0, 1e6}},
    KeyLimit{"plan.target_sigma.gyro_bias_deg_h", {0.0, 1e6}},
    KeyLimit{"plan.target_sigma.gyro_scale_ppm", {0.0, 1e5}},
    KeyLimit{"plan.target_sigma.gyro_nonorth_arcsec", {0.0, 1e5}},
    KeyLimit{"plan.target_sigma.accel_bias_ug", {0.0, 1e7}},
    KeyLimit{"plan.target_sigma.accel_scale_ppm", {0.0, 1e5}},
    KeyLimit{"plan.target_sigma.accel_nonorth_arcsec", {0.0, 1e5}},
    KeyLimit{"plan.max_rotations", {0.0, static_cast<double>(limits::kPlanSteps)}},
    KeyLimit{"raw.gyro_deg_s_per_count", {-1e3, 1e3}},
    KeyLimit{"raw.gyro_offset_counts", {-1e12, 1e12}},
    KeyLimit{"raw.accel_mg_per_count", {-1e4, 1e4}},
    KeyLimit{"raw.accel_offset_counts", {-1e12, 1e12}},
    KeyLimit{"hand_motion.axis_error_deg", {0.0, 90.0}},
    KeyLimit{"hand_motion.rate_unevenness", {0.0, 0.9}},
    KeyLimit{"hand_motion.lever_arm_m", {-1.0, 1.0}},
    KeyLimit{"hand_motion.carry_m", {0.0, 10.0}},
    KeyLimit{"hand_motion.hold_rate_deg_s", {0.0, 100.0}},
    KeyLimit{"filter.turn_closure_deg", {0.0, 90.0}},
    KeyLimit{"site.gravity_m_s2", {9.7, 9.9, true}},
    KeyLimit{"simulation.g_sensitivity_deg_s_g", {0.0, 100.0}},
    KeyLimit{"simulation.hold_rate_deg_s", {0.0, 100.0}},
    KeyLimit{"simulation.turn_closure_deg", {0.0, 90.0}},
    KeyLimit{"simulation.noise_factor", {0.01, 100.0}},
    KeyLimit{"simulation.warm_up_drift_deg_h", {0.0, 1e6}},
    KeyLimit{"simulation.warm_up_time_s", {1.0, limits::kPlanSeconds}},
    KeyLimit{"simulation.knock_after_turn", {0.0, static_cast<double>(limits::kPlanSteps)}},
    KeyLimit{"simulation.drop_after_turn", {0.0, static_cast<double>(limits::kPlanSteps)}},
    KeyLimit{"simulation.grip_after_turn", {0.0, static_cast<double>(limits::kPlanSteps)}},
    KeyLimit{"simulation.double_turn_after_turn", {0.0, static_cast<double>(limits::kPlanSteps)}},
    KeyLimit{"simulation.gyro_random_walk_deg_h_sqrt_h", {0.0, 1e6}},
    KeyLimit{"simulation.accel_random_walk_ug_sqrt_s", {0.0, 1e6}},
};

}  // namespace

std::optional<SpecLimit> specLimit(std::string_view key) {
  for (const KeyLimit& entry : kLimits)
    if (entry.key == key) return entry.limit;
  return std::nullopt;
}

}  // namespace imucal::io
