#include "imucal/calibration/model_options.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "imucal/model/chi_square.h"
#include "imucal/model/earth.h"
#include "imucal/model/number_text.h"
#include "imucal/model/units.h"
#include "imucal/signal/still_noise.h"

namespace imucal {

std::string ModelDecision::text() const {
  std::string out = name + (on ? " on" : " off");
  if (on && !value.empty()) out += ", " + value;
  return out + ": " + evidence;
}

namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

/// The decision of an option the spec sets itself ("off" or a number).
ModelDecision fromSpec(std::string key, std::string name, double value, const std::string& valueText) {
  ModelDecision d{std::move(key), std::move(name), false, value > 0.0, value > 0.0 ? valueText : std::string(), {}};
  d.evidence = value > 0.0 ? "as the spec sets it" : "the spec leaves it out";
  return d;
}

std::string gSensitivityText(double si) {
  return numberText(si / (units::kDegPerSecond / units::kG), "%.3g") + " deg/s/g";
}
std::string closureText(double k) { return numberText(k / units::kDeg, "%.3g") + " deg per sqrt(g s)"; }

// --- noise ---------------------------------------------------------------------------

ModelDecision decideNoise(const std::vector<ImuSample>& samples, std::size_t first, std::size_t end,
                          SensorSpec& spec) {
  ModelDecision d{"filter.noise", "noise from the log", true, false, {}, {}};
  if (spec.filter.noiseSetting != OptionSetting::Auto) {
    d.automatic = false;
    d.evidence = "the spec's ARW and VRW, as filter.noise says";
    return d;
  }
  const StillNoise noise = measureStillNoise(samples, first, end);
  if (!noise.measured) {
    d.evidence = "the first still period is too short for an Allan deviation at 1 s; the spec's ARW and VRW";
    return d;
  }
  const double seconds = samples[end - 1].t - samples[first].t;
  const bool gyro = noise.differs(noise.gyroDensity, spec.gyro.arw);
  const bool accel = noise.differs(noise.accelDensity, spec.accel.vrw);
  const auto part = [&](const char* what, double measured, double specified, double unit, const char* unitText,
                        bool used) {
    return std::string(what) + " " + numberText(measured / unit, "%.3g") + " " + unitText + " (the spec's " +
           numberText(specified / unit, "%.3g") + ")" + (used ? ", used" : ", within what the still tells: the spec's kept");
  };
  d.evidence = "the first still period (" + numberText(seconds, "%.1f") + " s) measures " +
               part("ARW", noise.gyroDensity, spec.gyro.arw, units::kDegPerSqrtHour, "deg/sqrt(h)", gyro) + "; " +
               part("VRW", noise.accelDensity, spec.accel.vrw, units::kMicroGPerSqrtHz, "ug/sqrt(Hz)", accel) +
               " (Allan deviation at 1 s, chi-square at 1 %)";
  if (gyro) spec.gyro.arw = noise.gyroDensity;
  if (accel) spec.accel.vrw = noise.accelDensity;
  d.on = gyro || accel;
  return d;
}

// --- rotation during holds -------------------------------------------------------------

/// The tilt rate of a pose across its gravity direction on two axes, and each one's
/// noise variance.
struct TangentTilt {
  Eigen::Vector2d slope, noiseVariance;
};
TangentTilt tangentTilt(const std::vector<ImuSample>& samples, const HeldPose& pose) {
  const PoseTilt tilt = measurePoseTilt(samples, pose);
  const Vector3d up = pose.meanAccel.normalized();
  const Vector3d e1 = up.unitOrthogonal(), e2 = up.cross(e1);
  TangentTilt t;
  t.slope << e1.dot(tilt.slope), e2.dot(tilt.slope);
  t.noiseVariance << e1.cwiseAbs2().dot(tilt.noiseVariance), e2.cwiseAbs2().dot(tilt.noiseVariance);
  t.noiseVariance = t.noiseVariance.cwiseMax(1e-24);  // a noise-free simulation
  return t;
}

ModelDecision decideHoldRate(const std::vector<ImuSample>& samples, const std::vector<HeldPose>& poses,
                             SensorSpec& spec) {
  if (spec.handMotion.holdRateSetting != OptionSetting::Auto)
    return fromSpec("hand_motion.hold_rate_deg_s", "rotation during holds", spec.handMotion.holdRate,
                    degPerSecondText(spec.handMotion.holdRate));
  ModelDecision d{"hand_motion.hold_rate_deg_s", "rotation during holds", true, false, {}, {}};
  spec.handMotion.holdRate = 0.0;  // until the test says on
  double chi2 = 0.0, excess = 0.0;
  for (const HeldPose& pose : poses) {
    const TangentTilt tilt = tangentTilt(samples, pose);
    chi2 += tilt.slope.cwiseAbs2().cwiseQuotient(tilt.noiseVariance).sum();
    excess += (tilt.slope.cwiseAbs2() - tilt.noiseVariance).sum();
  }
  const double dof = 2.0 * static_cast<double>(poses.size());
  if (poses.empty()) {
    d.evidence = "no held pose to tell";
    return d;
  }
  const double bound = chiSquareQuantile(dof, kNormal99);
  const double rate = std::sqrt(std::max(0.0, excess / dof));
  const std::string test = "chi-square " + numberText(chi2, "%.1f") + " over " + numberText(dof, "%.0f") +
                           ", 1 % bound " + numberText(bound, "%.1f");
  d.on = chi2 > bound && rate > 0.0;
  if (d.on) {
    spec.handMotion.holdRate = rate;
    d.value = degPerSecondText(rate) + " RMS per axis";
    d.evidence = "the accelerometers see the unit tilt within its " + std::to_string(poses.size()) +
                 " held poses beyond their noise (" + test + ")";
  } else if (chi2 > bound) {
    // Known (issue 27's note): one short, noisy pose, a piece a grip split off, can
    // outweigh the rest in the mean of the squares less their noise.
    d.evidence = "the held poses tilt beyond their noise (" + test +
                 "), but their tilt rates less that noise come out at none: a short pose's noise outweighs them";
  } else {
    d.evidence = "the held poses' gravity directions stay within their noise (" + test + ")";
  }
  return d;
}

// --- g-sensitivity -----------------------------------------------------------------------

/// A weighted linear fit of the pose means: residual sum of squares (whitened), the same
/// of each pose predicted from the others, and the parameters with their covariance.
struct PoseRegression {
  double rss = 0.0;
  double heldOut = 0.0;
  VectorXd x;
  MatrixXd covariance;  ///< unscaled, (X' W X)^-1
};

/// rows 3p..3p+2: pose p; y and X already whitened.
PoseRegression regress(const VectorXd& y, const MatrixXd& X) {
  PoseRegression r;
  const MatrixXd normal = X.transpose() * X;
  const Eigen::LDLT<MatrixXd> ldlt(normal);
  r.x = ldlt.solve(X.transpose() * y);
  r.covariance = ldlt.solve(MatrixXd::Identity(X.cols(), X.cols()));
  const VectorXd residual = y - X * r.x;
  r.rss = residual.squaredNorm();
  for (Eigen::Index p = 0; p < y.size() / 3; ++p) {
    const MatrixXd Xp = X.middleRows(3 * p, 3);
    const Matrix3d H = Xp * r.covariance * Xp.transpose();  // the pose's block of the hat matrix
    const Vector3d e = (Matrix3d::Identity() - H).fullPivLu().solve(residual.segment<3>(3 * p));
    r.heldOut += e.squaredNorm();
  }
  return r;
}

ModelDecision decideGSensitivity(const std::vector<HeldPose>& poses, SensorSpec& spec) {
  if (spec.gyro.gSensitivitySetting != OptionSetting::Auto)
    return fromSpec("gyro.g_sensitivity_deg_s_g", "g-sensitivity", spec.gyro.gSensitivity,
                    gSensitivityText(spec.gyro.gSensitivity));
  ModelDecision d{"gyro.g_sensitivity_deg_s_g", "g-sensitivity", true, false, {}, {}};
  spec.gyro.gSensitivity = 0.0;  // until the test says on
  const Eigen::Index n = static_cast<Eigen::Index>(poses.size());
  constexpr Eigen::Index kGTerms = 9, kBias = 3;
  if (3 * n <= kGTerms + kBias + 2) {
    d.evidence = "too few held poses (" + std::to_string(n) + ") to tell a bias from G f (it needs 5)";
    return d;
  }
  const Vector3d w_ie = earth::earthRateNav(spec.site.latitude);
  const double floor = 0.1 * w_ie.y();  // as the coarse stage's gyro fit
  VectorXd y(3 * n);
  MatrixXd X = MatrixXd::Zero(3 * n, kBias + kGTerms);
  for (Eigen::Index p = 0; p < n; ++p) {
    const HeldPose& pose = poses[static_cast<std::size_t>(p)];
    const Vector3d up = pose.meanAccel.normalized();
    const double count = static_cast<double>(pose.samples.size());
    for (int i = 0; i < 3; ++i) {
      // The pose mean's noise, the unknown horizontal Earth rate and the hand's rotation.
      const double sigma = std::sqrt(pose.gyroNoise(i) * pose.gyroNoise(i) / count + w_ie.y() * w_ie.y() / 2.0 +
                                     floor * floor + spec.handMotion.holdRate * spec.handMotion.holdRate);
      const Eigen::Index row = 3 * p + i;
      y(row) = (pose.meanGyro(i) - w_ie.z() * up(i)) / sigma;
      X(row, i) = 1.0 / sigma;
      for (int j = 0; j < 3; ++j) X(row, kBias + 3 * j + i) = pose.meanAccel(j) / sigma;  // G column by column
    }
  }
  const PoseRegression bias = regress(y, X.leftCols(kBias));
  const PoseRegression withG = regress(y, X);
  const double dofG = static_cast<double>(3 * n - kBias - kGTerms);
  const double F = ((bias.rss - withG.rss) / kGTerms) / (withG.rss / dofG);
  const double bound = fQuantile(kGTerms, dofG, kNormal99);
  const double share = 1.0 - withG.heldOut / bias.heldOut;
  const std::string test = numberText(100.0 * share, "%.0f") + " % of what a bias alone leaves, held out (F " +
                           numberText(F, "%.2f") + ", 1 % bound " + numberText(bound, "%.2f") + ", " +
                           std::to_string(n) + " poses)";
  d.on = share > 0.0 && F > bound;
  if (!d.on) {
    d.evidence = "G f does not explain the pose means beyond a bias: " + test;
    return d;
  }
  const VectorXd G = withG.x.tail(kGTerms);
  const double sigma = std::sqrt(withG.covariance.diagonal().tail(kGTerms).mean() * withG.rss / dofG);
  const double prior = kAutoPriorFactor * std::max(std::sqrt(G.squaredNorm() / kGTerms), sigma);
  spec.gyro.gSensitivity = prior;
  d.value = "prior " + gSensitivityText(prior);
  d.evidence = "the pose means fit G f: " + test;
  return d;
}

// --- turn closure -------------------------------------------------------------------

/// The log-likelihood of the misfits at closure variance coefficient `c` (k^2 / g):
/// each misfit's square over (2 - leverage) degrees of freedom of variance noise + c int e.
double closureLikelihood(const std::vector<MotionMisfit>& misfits, double c) {
  double l = 0.0;
  for (const MotionMisfit& m : misfits) {
    const double v = m.noiseVariance + c * m.excessForce;
    const double dof = std::max(0.5, 2.0 - m.leverage);
    l -= 0.5 * (m.residual.squaredNorm() / v + dof * std::log(v));
  }
  return l;
}

/// The coefficient c >= 0 of the largest likelihood: a scan in decades, then golden
/// sections on log c around the best.
double closureMaximumLikelihood(const std::vector<MotionMisfit>& misfits) {
  double best = 0.0, bestL = closureLikelihood(misfits, 0.0);
  for (double logC = -14.0; logC <= 0.0; logC += 0.5) {
    const double l = closureLikelihood(misfits, std::pow(10.0, logC));
    if (l > bestL) {
      bestL = l;
      best = logC;
    }
  }
  if (bestL == closureLikelihood(misfits, 0.0)) return 0.0;
  double a = best - 0.5, b = best + 0.5;
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 40; ++i) {
    const double x1 = b - r * (b - a), x2 = a + r * (b - a);
    if (closureLikelihood(misfits, std::pow(10.0, x1)) > closureLikelihood(misfits, std::pow(10.0, x2)))
      b = x2;
    else
      a = x1;
  }
  return std::pow(10.0, 0.5 * (a + b));
}

/// The coefficient used: the upper end of the profile likelihood's 68 % interval above
/// `best` (where 2 (L(best) - L(c)) = 1). A variance estimated from a dozen motions is
/// low on some logs, and the filter made with it is then overconfident; the upper end
/// is about one of its sigmas more.
double closureUpperBound(const std::vector<MotionMisfit>& misfits, double best) {
  const double target = closureLikelihood(misfits, best) - 0.5;
  double a = std::log10(best), b = a + 3.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (a + b);
    (closureLikelihood(misfits, std::pow(10.0, mid)) > target ? a : b) = mid;
  }
  return std::pow(10.0, 0.5 * (a + b));
}

}  // namespace

std::vector<ModelDecision> decideFromPoses(const std::vector<ImuSample>& samples, std::size_t stillFirst,
                                           std::size_t stillEnd, const std::vector<HeldPose>& poses,
                                           SensorSpec& spec) {
  std::vector<ModelDecision> decisions;
  decisions.push_back(decideNoise(samples, stillFirst, stillEnd, spec));
  decisions.push_back(decideHoldRate(samples, poses, spec));
  decisions.push_back(decideGSensitivity(poses, spec));
  return decisions;
}

ModelDecision decideTurnClosure(const std::vector<MotionMisfit>& misfits, SensorSpec& spec) {
  if (spec.filter.turnClosureSetting != OptionSetting::Auto)
    return fromSpec("filter.turn_closure_deg", "turn closure", spec.filter.turnClosure,
                    closureText(spec.filter.turnClosure));
  ModelDecision d{"filter.turn_closure_deg", "turn closure", true, false, {}, {}};
  if (misfits.size() < 3) {
    d.evidence = "too few motions between held poses (" + std::to_string(misfits.size()) + ") to tell";
    spec.filter.turnClosure = 0.0;
    return d;
  }
  const double c = closureMaximumLikelihood(misfits);
  const double ratio = 2.0 * (closureLikelihood(misfits, c) - closureLikelihood(misfits, 0.0));
  const double bound = kNormal995 * kNormal995;  // chi-square(1) at 99 %
  const std::string test = "likelihood ratio " + numberText(ratio, "%.1f") + " against none, 1 % bound " +
                           numberText(bound, "%.1f") + ", " + std::to_string(misfits.size()) + " motions";
  d.on = c > 0.0 && ratio > bound;
  const double g = spec.gravity();
  spec.filter.turnClosure = d.on ? std::sqrt(closureUpperBound(misfits, c) * g) : 0.0;
  if (d.on) {
    d.value = closureText(spec.filter.turnClosure);
    d.evidence = "the motions miss the gravity direction by more than the gyro's noise, growing with the "
                 "specific force beyond gravity they hold (" + test + "; the most likely " +
                 closureText(std::sqrt(c * g)) + ", the upper end of its 68 % interval used)";
  } else {
    d.evidence = "the motions close within the gyro's noise (" + test + ")";
  }
  return d;
}

ModelDecision turnClosureUndecided(const std::string& why, SensorSpec& spec) {
  if (spec.filter.turnClosureSetting != OptionSetting::Auto)
    return fromSpec("filter.turn_closure_deg", "turn closure", spec.filter.turnClosure,
                    closureText(spec.filter.turnClosure));
  spec.filter.turnClosure = 0.0;
  return {"filter.turn_closure_deg", "turn closure", true, false, {}, why};
}

}  // namespace imucal
