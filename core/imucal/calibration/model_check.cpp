#include "imucal/calibration/model_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "imucal/filter/error_state_model.h"
#include "imucal/signal/allan.h"
#include "imucal/model/chi_square.h"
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

/// RMS over the axes of the Allan deviation at 1 s of one sensor's samples [first, end).
double allanAtOneSecond(const std::vector<ImuSample>& samples, std::size_t first, std::size_t end, bool gyro) {
  const double dt = (samples[end - 1].t - samples[first].t) / static_cast<double>(end - 1 - first);
  const int m = static_cast<int>(std::lround(1.0 / dt));
  double sum = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> x;
    x.reserve(end - first);
    for (std::size_t k = first; k < end; ++k) x.push_back(gyro ? samples[k].gyro(axis) : samples[k].accel(axis));
    sum += std::pow(allanDeviation(x, dt, m), 2);
  }
  return std::sqrt(sum / 3.0);
}

NoiseCheck checkNoise(const std::vector<ImuSample>& samples, std::size_t first, const SensorSpec& spec) {
  NoiseCheck check;
  std::size_t end = first;
  while (end < samples.size() && samples[end].t - samples[first].t < spec.filter.startStill) ++end;
  if (end - first < 3 || samples[end - 1].t - samples[first].t < 2.0) return check;
  // White noise of density N has an Allan deviation of N / sqrt(tau): at tau = 1 s, N.
  check.gyroDensity = allanAtOneSecond(samples, first, end, true);
  check.accelDensity = allanAtOneSecond(samples, first, end, false);
  if (!std::isfinite(check.gyroDensity) || !std::isfinite(check.accelDensity)) return check;
  check.measured = true;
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

StillResidualCheck checkStills(const std::vector<ImuSample>& samples, const ErrorTerms& terms,
                               const TermMatrix& covariance, const SensorSpec& spec) {
  const MultiPositionOptions options;
  const std::vector<HeldPose> poses = findHeldPoses(samples, spec, options.minPoseDuration, kStillCheckMargin);
  const double g = earth::normalGravity(spec.site.latitude, spec.site.height);
  const Eigen::Vector3d w_ie = earth::earthRateNav(spec.site.latitude);
  StillResidualCheck check;
  double chi2 = 0.0, norm2 = 0.0, rate2 = 0.0;
  for (const HeldPose& p : poses) {
    const double n = static_cast<double>(p.samples.size());
    const Eigen::Vector3d f = terms.compensateAccel(p.meanAccel), w = terms.compensateGyro(p.meanGyro, f);
    const Eigen::Vector3d up = f.normalized();
    const double normSigma = std::max(up.cwiseAbs().dot(p.accelNoise) / std::sqrt(n), 1e-9);
    const double normResidual = f.norm() - g;
    chi2 += std::pow(normResidual / normSigma, 2);
    norm2 += normResidual * normResidual;
    const Eigen::Vector3d rate = w - w_ie.z() * up;
    const Eigen::Matrix<double, 3, kTermCount> J = rateJacobian(w, f);
    const Eigen::Vector3d estimateVariance = (J * covariance * J.transpose()).diagonal();
    for (int i = 0; i < 3; ++i) {
      const double var = p.gyroNoise(i) * p.gyroNoise(i) / n + w_ie.y() * w_ie.y() * (1.0 - up(i) * up(i)) / 2.0 +
                         estimateVariance(i) + 1e-18;
      chi2 += rate(i) * rate(i) / var;
    }
    rate2 += rate.squaredNorm() / 3.0;
  }
  check.poses = static_cast<int>(poses.size());
  if (check.poses == 0) return check;
  check.normRms = std::sqrt(norm2 / check.poses);
  check.rateRms = std::sqrt(rate2 / check.poses);
  check.test = chiSquareCheck(chi2, 4.0 * check.poses);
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

/// What the spec leaves out that makes the still updates' innovations too large.
std::string innovationCauses(const SensorSpec& spec) {
  std::vector<std::string> causes;
  if (!spec.carried())
    causes.push_back("a unit carried between poses (it moves where the filter holds its position; "
                     "hand_motion.carry_m)");
  if (!spec.hasGSensitivity())
    causes.push_back("a gyro whose rate error changes with the face down (it turns the computed attitude "
                     "while the unit is still; gyro.g_sensitivity_deg_s_g)");
  if (causes.empty()) return {};
  std::string text = "; " + causes.front();
  for (std::size_t i = 1; i < causes.size(); ++i) text += " or " + causes[i];
  return text + " gives such innovations, and the model has each only with its option";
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
        numberText(spec.accel.vrw / units::kMicroGPerSqrtHz, "%.3g") + " (Allan deviation at 1 s)");
  const StillResidualCheck& stills = check.stills;
  if (stills.test.exceeded())
    check.findings.push_back("the still poses do not fit the calibrated model: over " + std::to_string(stills.poses) +
                             " poses the residuals are " + numberText(stills.test.factor(), "%.2f") +
                             " times what their scatter allows (|f| - g RMS " + numberText(stills.normRms, "%.4f") +
                             " m/s^2, rate less the vertical Earth rate RMS " +
                             numberText(stills.rateRms / units::kDegPerHour, "%.1f") + " deg/h)" +
                             (spec.hasGSensitivity() ? std::string()
                                                     : "; rates that change with the face down are what a g-sensitive "
                                                       "gyro gives, which the model has only with "
                                                       "gyro.g_sensitivity_deg_s_g"));
  const NisCheck& innovations = check.innovations;
  if (innovations.test.exceeded())
    check.findings.push_back("the filter's innovations are larger than its model allows: mean NIS " +
                             numberText(innovations.nis.mean(), "%.2f") + " over " +
                             std::to_string(innovations.nis.count) + " still updates, 99 % bound " +
                             numberText(innovations.test.bound / std::max(1, innovations.nis.count), "%.2f") +
                             innovationCauses(spec));
  check.inflation = std::max({noise.factor(), stills.test.factor(), innovations.test.factor()});
  return check;
}

}  // namespace imucal
