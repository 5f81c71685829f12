#include "imucal/calibration/model_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "imucal/filter/error_state_model.h"
#include "imucal/signal/still_noise.h"
#include "imucal/model/chi_square.h"
#include "imucal/model/attitude.h"
#include "imucal/model/earth.h"
#include "imucal/signal/held_poses.h"
#include "imucal/coarse/multi_position.h"
#include "imucal/model/number_text.h"
#include "imucal/model/units.h"

namespace imucal {

namespace {


ChiSquareCheck chiSquareCheck(double chiSquare, double dof) {
  return {chiSquare, dof, dof > 0.0 ? chiSquareQuantile(dof, kNormal99) : 0.0};
}

NoiseCheck checkNoise(const std::vector<ImuSample>& samples, std::size_t first, const SensorSpec& spec) {
  NoiseCheck check;
  std::size_t end = first;
  while (end < samples.size() && samples[end].t - samples[first].t < spec.filter.startStill) ++end;
  const StillNoise noise = measureStillNoise(samples, first, end);
  if (!noise.measured) return check;
  check.measured = true;
  check.gyroDensity = noise.gyroDensity;
  check.accelDensity = noise.accelDensity;
  if (spec.gyro.arw > 0.0) check.gyroRatio = check.gyroDensity / spec.gyro.arw;
  if (spec.accel.vrw > 0.0) check.accelRatio = check.accelDensity / spec.accel.vrw;
  return check;
}

/// d(compensated rate) / d(terms) at a pose's rate w and specific force f, to first
/// order: -(d Bg + d dKg w + d G f).
Eigen::Matrix<double, 3, kTermCount> rateJacobian(const Eigen::Vector3d& w, const Eigen::Vector3d& f) {
  Eigen::Matrix<double, 3, kTermCount> J = Eigen::Matrix<double, 3, kTermCount>::Zero();
  J.leftCols<3>() = -Eigen::Matrix3d::Identity();
  J.block<3, 9>(0, 6) = -fullMatrixJacobian(w);
  J.block<3, 9>(0, kGSensitivityOffset) = -fullMatrixJacobian(f);
  return J;
}

/// s trimmed from each end of a still period for the still check: a hand's turn ends
/// with a slow creep below the still detector's threshold, which the coarse stage's
/// quarter second leaves in the pose. A simulated turn's tail turns an 8 s pose's mean
/// rate by 30 to 60 deg/h; a second off each end leaves the noise and the Earth rate.
constexpr double kStillCheckMargin = 1.0;

/// d|f| / d(terms) at a pose's compensated specific force f: -u' (d Ba + d dKa f).
Eigen::Matrix<double, 1, kTermCount> normJacobian(const Eigen::Vector3d& f) {
  Eigen::Matrix<double, 3, kTermCount> J = Eigen::Matrix<double, 3, kTermCount>::Zero();
  J.block<3, 3>(0, 3) = -Eigen::Matrix3d::Identity();
  J.block<3, 6>(0, 15) = -accelMatrixJacobian(f);
  return f.normalized().transpose() * J;
}

StillResidualCheck checkStills(const std::vector<ImuSample>& samples, const ErrorTerms& terms,
                               const TermMatrix& covariance, const SensorSpec& spec) {
  const MultiPositionOptions options;
  const std::vector<HeldPose> poses = findHeldPoses(samples, spec, options.minPoseDuration, kStillCheckMargin);
  const double g = spec.gravity();
  const Eigen::Vector3d w_ie = earth::earthRateNav(spec.site.latitude);
  const double hold = spec.handMotion.holdRate;
  StillResidualCheck check;
  double normChi2 = 0.0, rateChi2 = 0.0, norm2 = 0.0, rate2 = 0.0;
  // The norm residuals with a common offset of variance s^2 where the site's gravity is
  // the formula's: r' (D + s^2 1 1')^-1 r = sum r^2 / d - s^2 (sum r / d)^2 / (1 + s^2 sum 1 / d).
  const double offset = spec.site.gravity > 0.0 ? 0.0 : kNormalGravityError * kNormalGravityError;
  double normSum = 0.0, normWeight = 0.0;
  struct Seen {
    Eigen::Vector3d up;
    double residual, noiseVariance, start;
  };
  std::vector<Seen> seen;
  for (const HeldPose& p : poses) {
    const double n = static_cast<double>(p.samples.size());
    const Eigen::Vector3d f = terms.compensateAccel(p.meanAccel), w = terms.compensateGyro(p.meanGyro, f);
    const Eigen::Vector3d up = f.normalized();
    const Eigen::Matrix<double, 1, kTermCount> Jn = normJacobian(f);
    const double normVariance = std::pow(up.cwiseAbs().dot(p.accelNoise), 2) / n +
                                (Jn * covariance * Jn.transpose())(0, 0) + 1e-18;
    const double normResidual = f.norm() - g;
    seen.push_back({up, normResidual, std::pow(up.cwiseAbs().dot(p.accelNoise), 2) / n, p.startTime});
    normChi2 += normResidual * normResidual / normVariance;
    normSum += normResidual / normVariance;
    normWeight += 1.0 / normVariance;
    norm2 += normResidual * normResidual;
    Eigen::Vector3d rate = w - w_ie.z() * up;
    const Eigen::Matrix<double, 3, kTermCount> J = rateJacobian(w, f);
    Eigen::Vector3d variance = (J * covariance * J.transpose()).diagonal();
    for (int i = 0; i < 3; ++i)
      variance(i) += p.gyroNoise(i) * p.gyroNoise(i) / n + w_ie.y() * w_ie.y() * (1.0 - up(i) * up(i)) / 2.0 + 1e-18;
    if (hold > 0.0) {
      // A hand turns the unit while it holds it: the accelerometers see the turn about the
      // horizontal axes (w = du/dt x u), which is taken off the rate with its noise; the
      // turn about the vertical they cannot see, and it counts with the hold rate.
      const PoseTilt tilt = measurePoseTilt(samples, p);
      const Eigen::Matrix3d U = skew(up);  // w = -[u x] du/dt
      rate += U * tilt.slope;
      variance += (U * tilt.noiseVariance.asDiagonal() * U.transpose()).diagonal() + hold * hold * up.cwiseAbs2();
    }
    rateChi2 += rate.cwiseAbs2().cwiseQuotient(variance).sum();
    rate2 += rate.squaredNorm() / 3.0;
  }
  normChi2 -= offset * normSum * normSum / (1.0 + offset * normWeight);
  check.poses = static_cast<int>(poses.size());
  if (check.poses == 0) return check;
  check.normRms = std::sqrt(norm2 / check.poses);
  check.rateRms = std::sqrt(rate2 / check.poses);
  check.test = chiSquareCheck(normChi2 + rateChi2, 4.0 * check.poses);
  check.norm = chiSquareCheck(normChi2, check.poses);
  check.rate = chiSquareCheck(rateChi2, 3.0 * check.poses);
  for (std::size_t a = 0; a < seen.size(); ++a)
    for (std::size_t b = a + 1; b < seen.size(); ++b) {
      if (seen[a].up.dot(seen[b].up) < std::cos(kSameFace)) continue;
      const double difference = seen[b].residual - seen[a].residual;
      const double sigmas = std::abs(difference) / std::sqrt(seen[a].noiseVariance + seen[b].noiseVariance + 1e-18);
      if (sigmas > check.repeat.sigmas) check.repeat = {difference, sigmas, seen[a].start, seen[b].start};
    }
  return check;
}

}  // namespace

bool NoiseCheck::apart() const {
  const auto off = [](double r) { return r > kNoiseRatioLimit || r < 1.0 / kNoiseRatioLimit; };
  return measured && (off(gyroRatio) || off(accelRatio));
}

double NoiseCheck::factor() const {
  const double worst = std::max(gyroRatio, accelRatio);
  return measured && worst > kNoiseRatioLimit ? worst : 1.0;
}

double ChiSquareCheck::factor() const { return exceeded() ? std::sqrt(chiSquare / degreesOfFreedom) : 1.0; }

namespace {

/// "; a or b or c gives such ..., and the model has each only with its option (set it to
/// auto to let the log decide)", or nothing where no option is left out.
std::string causesText(const std::vector<std::string>& causes, const std::string& gives) {
  if (causes.empty()) return {};
  std::string text = "; " + causes.front();
  for (std::size_t i = 1; i < causes.size(); ++i) text += " or " + causes[i];
  return text + " gives " + gives + ", and the model has each only with its option (\"auto\" lets the log decide)";
}

/// What the spec leaves out that a still pose's rate, less the Earth rate, would show.
std::vector<std::string> rateCauses(const SensorSpec& spec) {
  std::vector<std::string> causes;
  if (spec.handMotion.holdRate == 0.0)
    causes.push_back("a hand that turns the unit while it holds it (hand_motion.hold_rate_deg_s)");
  if (!spec.hasGSensitivity())
    causes.push_back("a gyro whose rate changes with the face down (gyro.g_sensitivity_deg_s_g)");
  if (spec.filter.turnClosure == 0.0)
    causes.push_back("turns that do not close, which pull the gyro terms (filter.turn_closure_deg)");
  return causes;
}

/// What the spec leaves out that makes the still updates' innovations too large.
std::vector<std::string> innovationCauses(const SensorSpec& spec) {
  std::vector<std::string> causes;
  if (!spec.carried())
    causes.push_back("a unit carried between poses (it moves where the filter holds its position; "
                     "hand_motion.fixed_centre false, hand_motion.carry_m)");
  if (!spec.hasGSensitivity())
    causes.push_back("a gyro whose rate error changes with the face down (it turns the computed attitude "
                     "while the unit is still; gyro.g_sensitivity_deg_s_g)");
  if (spec.filter.turnClosure == 0.0)
    causes.push_back("turns that do not close (they leave the attitude off after each turn; filter.turn_closure_deg)");
  return causes;
}

}  // namespace

ModelCheck checkModel(const std::vector<ImuSample>& samples, std::size_t first, const ErrorTerms& terms,
                      const TermMatrix& covariance, const NisStatistics& nis, const SensorSpec& spec) {
  ModelCheck check;
  check.noise = checkNoise(samples, first, spec);
  check.stills = checkStills(samples, terms, covariance, spec);
  check.innovations.nis = nis;
  check.innovations.test = chiSquareCheck(nis.sum, 6.0 * nis.count);

  const NoiseCheck& noise = check.noise;
  if (noise.apart())
    check.findings.push_back(
        "the noise of the first still period is not the spec's: ARW " +
        numberText(noise.gyroDensity / units::kDegPerSqrtHour, "%.3g") + " deg/sqrt(h) measured against " +
        numberText(spec.gyro.arw / units::kDegPerSqrtHour, "%.3g") + ", VRW " +
        numberText(noise.accelDensity / units::kMicroGPerSqrtHz, "%.3g") + " ug/sqrt(Hz) against " +
        numberText(spec.accel.vrw / units::kMicroGPerSqrtHz, "%.3g") + " (Allan deviation at 1 s)" +
        (spec.filter.noiseSetting == OptionSetting::Auto
             ? std::string()
             : "; filter.noise \"auto\" takes the measured noise where it differs from the spec's"));
  const StillResidualCheck& stills = check.stills;
  if (stills.test.exceeded()) {
    std::string parts;
    if (stills.rate.exceeded())
      parts += "; the rates are " + numberText(stills.rate.factor(), "%.2f") + " times what they allow" +
               causesText(rateCauses(spec), "such rates");
    if (stills.norm.exceeded()) {
      parts += "; the gravity norms are " + numberText(stills.norm.factor(), "%.2f") +
               " times what they allow: the accelerometers do not repeat from pose to pose";
      if (stills.repeat.sigmas > 3.0)
        parts += " (two poses facing the same way, from " + numberText(stills.repeat.firstTime, "%.1f") + " s and " +
                 numberText(stills.repeat.secondTime, "%.1f") + " s, differ by " +
                 numberText(stills.repeat.difference / units::kMilliG, "%+.2f") + " mg in |f|, " +
                 numberText(stills.repeat.sigmas, "%.0f") + " times their noise)";
      if (spec.site.gravity == 0.0) parts += ", or the site's gravity is not the normal formula's (site.gravity_m_s2)";
    }
    check.findings.push_back("the still poses do not fit the calibrated model: over " + std::to_string(stills.poses) +
                             " poses the residuals are " + numberText(stills.test.factor(), "%.2f") +
                             " times what their scatter allows (|f| - g RMS " + numberText(stills.normRms, "%.4f") +
                             " m/s^2, rate less the vertical Earth rate RMS " +
                             numberText(stills.rateRms / units::kDegPerHour, "%.1f") + " deg/h)" + parts);
  }
  const NisCheck& innovations = check.innovations;
  if (innovations.test.exceeded())
    check.findings.push_back("the filter's innovations are larger than its model allows: mean NIS " +
                             numberText(innovations.nis.mean(), "%.2f") + " over " +
                             std::to_string(innovations.nis.count) + " still updates, 99 % bound " +
                             numberText(innovations.test.bound / std::max(1, innovations.nis.count), "%.2f") +
                             causesText(innovationCauses(spec), "such innovations"));
  check.inflation = std::max({noise.factor(), stills.test.factor(), innovations.test.factor()});
  return check;
}

}  // namespace imucal
