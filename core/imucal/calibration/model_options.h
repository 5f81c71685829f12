#pragma once
// What the log decides (DESIGN.md section 13 rule 1). Every model option that a spec
// leaves "auto" is decided from the log before the filter runs, by a test that does not
// reward parameters, and the decision is kept with its evidence for the result file,
// the command line, the workbench and the report:
//
//  * noise (filter.noise): the first still period's Allan deviation at 1 s
//    (still_noise.h) against the spec's ARW and VRW, each a chi-square test of its
//    variance at 1 % (two-sided); where the unit's noise differs, the measured density
//    is used.
//  * rotation during holds (hand_motion.hold_rate_deg_s): within each held pose the
//    gravity direction's slope in time, which is the hand's rotation about the
//    horizontal axes, against what the accelerometers' scatter gives it, chi-square at
//    1 %; sized as the RMS of the slope beyond its noise, taken to hold for every axis.
//  * g-sensitivity (gyro.g_sensitivity_deg_s_g): the poses' mean rates less the
//    vertical Earth rate regressed on their specific force (a bias and G f) against a
//    bias alone, held out (each pose predicted from the others) and by an F-test at 1 %;
//    on only where G wins both. The prior in force covers the regression's G
//    (kAutoPriorFactor times its RMS or its sigma, the larger), and the coarse stage and
//    the passes narrow it as for every term (unit_calibration.h).
//  * turn closure (filter.turn_closure_deg): the coarse stage's motions' misfit of the
//    gravity direction (MotionMisfit) against the force model of turn_closure.h, its
//    coefficient by maximum likelihood with each misfit's leverage taken off its
//    degrees of freedom, on where the likelihood ratio against none passes its 1 %
//    bound, and used at the upper end of its 68 % profile-likelihood interval (an
//    estimate from a dozen motions that comes out low made the filter overconfident);
//    the coarse stage is then fitted again with it, and the coefficient sized again,
//    until it holds.
//
// Options set "off" or to a number are written as such, with no test.

#include <cmath>
#include <string>
#include <vector>

#include "imucal/coarse/multi_position.h"
#include "imucal/model/imu_sample.h"
#include "imucal/model/sensor_spec.h"
#include "imucal/signal/held_poses.h"

namespace imucal {

/// The auto prior of G over what the regression of the pose means shows of it.
inline constexpr double kAutoPriorFactor = 3.0;
/// Rounds of coarse fit and turn-closure sizing at most.
inline constexpr int kClosureRounds = 3;

struct ModelDecision {
  std::string key;       ///< the spec key it decides: "gyro.g_sensitivity_deg_s_g"
  std::string name;      ///< in words: "g-sensitivity"
  bool automatic = true; ///< decided from the log (the spec said "auto"); false: the spec's own setting
  bool on = false;
  std::string value;     ///< the value in force with its unit ("0.12 deg/s"), empty when off
  std::string evidence;  ///< why, with the numbers of the test
  /// "g-sensitivity on, 0.05 deg/s/g: the pose means ..." (or "..., from the spec").
  std::string text() const;
};

/// Noise, rotation during holds and g-sensitivity: the options that need only the first
/// still period [stillFirst, stillEnd) and the held poses. Each one the spec leaves Auto
/// is decided in `spec` (its value in force set); every option gets a decision.
std::vector<ModelDecision> decideFromPoses(const std::vector<ImuSample>& samples, std::size_t stillFirst,
                                           std::size_t stillEnd, const std::vector<HeldPose>& poses,
                                           SensorSpec& spec);

/// The turn closure from a fit's motions (filter.turn_closure_deg Auto), set in `spec`;
/// the spec's own setting otherwise.
ModelDecision decideTurnClosure(const std::vector<MotionMisfit>& misfits, SensorSpec& spec);

/// The turn closure sized to hold: `misfitsWith(spec)` fits the motions with the spec's
/// closure in force; fit, size, and fit again with the new size while it moves by more
/// than a twentieth, kClosureRounds fits at most, the last fit made with the closure in
/// force. Returns the decision.
template <typename Fit>
ModelDecision sizeTurnClosure(SensorSpec& spec, Fit&& misfitsWith) {
  double fitted = spec.filter.turnClosure;  // what the last fit was made with
  ModelDecision closure = decideTurnClosure(misfitsWith(spec), spec);
  for (int round = 1; closure.automatic && round <= kClosureRounds; ++round) {
    if (std::abs(spec.filter.turnClosure - fitted) <= 0.05 * fitted) {
      spec.filter.turnClosure = fitted;
      break;
    }
    fitted = spec.filter.turnClosure;
    const std::vector<MotionMisfit> misfits = misfitsWith(spec);
    if (round < kClosureRounds) closure = decideTurnClosure(misfits, spec);
  }
  return closure;
}

/// The turn closure's decision where no coarse fit of the motions could be made.
ModelDecision turnClosureUndecided(const std::string& why, SensorSpec& spec);

}  // namespace imucal
