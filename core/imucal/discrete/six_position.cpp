#include "imucal/discrete/six_position.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "imucal/model/earth.h"
#include "imucal/discrete/six_position_segments.h"

namespace imucal {

int poseIndex(const SignedAxis& down) { return 2 * down.axis + (down.sign > 0 ? 1 : 0); }

SignedAxis poseDownAxis(int pose) { return SignedAxis{pose / 2, pose % 2 == 0 ? -1 : 1}; }

std::string poseName(int pose) {
  return std::string(1, static_cast<char>('x' + pose / 2)) + (pose % 2 == 0 ? " up" : " down");
}

LowerTriangularForm lowerTriangularForm(const Eigen::Matrix3d& full) {
  // full^T = Q1 R1 (Householder), so full = R1^T Q1^T; signs moved so diag(L) > 0.
  const Eigen::HouseholderQR<Eigen::Matrix3d> qr(full.transpose());
  const Eigen::Matrix3d q1 = qr.householderQ();
  const Eigen::Matrix3d r1 = qr.matrixQR().triangularView<Eigen::Upper>();
  Eigen::Vector3d signs;
  for (int i = 0; i < 3; ++i) signs(i) = r1(i, i) < 0.0 ? -1.0 : 1.0;
  return {(signs.asDiagonal() * r1).transpose(), (q1 * signs.asDiagonal()).transpose()};
}

namespace {

Eigen::Vector3d upVector(int pose) { return -poseDownAxis(pose).vector(); }

/// The largest-magnitude component of v as a signed axis.
SignedAxis dominantAxis(const Eigen::Vector3d& v) {
  int k = 0;
  v.cwiseAbs().maxCoeff(&k);
  return SignedAxis{k, v(k) < 0.0 ? -1 : 1};
}

struct EarthRate {
  double vertical = 0.0;    ///< Omega sin(L), along up
  double horizontal = 0.0;  ///< Omega cos(L), towards North
};

/// Per component i, the most |row i of G M H| (h in the plane across `up`, |h| = 1) can
/// reach: the horizontal Earth rate's unknown contribution per unit of its magnitude.
Eigen::Vector3d horizontalReach(const Eigen::Matrix3d& gm, const Eigen::Vector3d& up) {
  const Eigen::Vector3d h1 = up.unitOrthogonal(), h2 = up.cross(h1);
  Eigen::Vector3d reach;
  for (int i = 0; i < 3; ++i) reach(i) = std::hypot(gm.row(i).dot(h1), gm.row(i).dot(h2));
  return reach;
}

class Solver {
 public:
  Solver(const std::vector<ImuSample>& samples, const SensorSpec& spec, const SixPositionOptions& options,
         SixPositionResult& result)
      : samples_(samples), options_(options), result_(result) {
    const Eigen::Vector3d w = earth::earthRateNav(spec.site.latitude);
    earth_ = {w.z(), w.y()};
    result_.gravity = spec.gravity();
  }

  void solveAccel() {
    const auto& p = result_.poses;
    Eigen::Vector3d bias = Eigen::Vector3d::Zero(), biasVar = Eigen::Vector3d::Zero();
    // A placement tilted by t moves the horizontal components of the mean by g t.
    const double tiltVar = std::pow(result_.gravity * result_.placementSigma, 2);
    for (int k = 0; k < 3; ++k) {
      const DiscretePose& up = p[static_cast<std::size_t>(2 * k)];
      const DiscretePose& down = p[static_cast<std::size_t>(2 * k + 1)];
      bias += (up.meanAccel + down.meanAccel) / 6.0;
      Eigen::Vector3d placement = Eigen::Vector3d::Constant(tiltVar);
      placement(k) = 0.0;
      const Eigen::Vector3d varUp = meanVariance(up.accelNoise, up) + placement,
                            varDown = meanVariance(down.accelNoise, down) + placement;
      biasVar += (varUp + varDown) / 36.0;
      A_.col(k) = (up.meanAccel - down.meanAccel) / (2.0 * result_.gravity);
      accelColVar_.col(k) = (varUp + varDown) / std::pow(2.0 * result_.gravity, 2);
    }
    accelBias_ = bias;
    accelBiasVar_ = biasVar;
  }

  /// Bias and columns depend on each other only through the small Earth-rate terms;
  /// a few rounds settle them to rounding.
  void solveGyro() {
    for (int round = 0; round < 4; ++round) {
      solveGyroBias();
      if (options_.rateTableRate > 0.0)
        solveRateTableColumns();
      else
        solveTurnColumns();
    }
  }

  const Eigen::Vector3d& gyroBias() const { return gyroBias_; }

  void solveGyroBias() {
    for (int k = 0; k < 3; ++k) {
      double sum = 0.0, var = 0.0, reach = 0.0;
      for (const int pose : {2 * k, 2 * k + 1}) {
        const DiscretePose& p = result_.poses[static_cast<std::size_t>(pose)];
        const Eigen::Vector3d up = upVector(pose);
        sum += p.meanGyro(k) - earth_.vertical * G_.row(k).dot(up);
        var += meanVariance(p.gyroNoise, p)(k);
        reach += horizontalReach(G_, up)(k);
      }
      gyroBias_(k) = sum / 2.0;
      gyroBiasVar_(k) = var / 4.0;
      gyroBiasBound_(k) = earth_.horizontal * reach / 2.0;
    }
  }

  void finish() {
    const LowerTriangularForm form = lowerTriangularForm(A_);
    result_.accelPoseFrame = A_;
    result_.gyroPoseFrame = G_;
    result_.frameRotation = form.rotation;
    ErrorTerms terms;
    terms.gyroBias = gyroBias_;
    terms.accelBias = accelBias_;
    terms.accelMatrix = form.lower - Eigen::Matrix3d::Identity();
    terms.accelMatrix.triangularView<Eigen::StrictlyUpper>().setZero();
    terms.gyroMatrix = G_ * form.rotation.transpose() - Eigen::Matrix3d::Identity();
    result_.terms.value = terms.toVector();

    // Variances to first order: the frame change adds S_ij and S_ji below the
    // diagonal (DESIGN.md section 8) and leaves the gyro matrix as it is.
    ErrorTerms var;
    var.gyroBias = gyroBiasVar_;
    var.accelBias = accelBiasVar_;
    var.gyroMatrix = gyroColVar_;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j <= i; ++j)
        var.accelMatrix(i, j) = accelColVar_(i, j) + (i == j ? 0.0 : accelColVar_(j, i));
    ErrorTerms bound;
    bound.gyroBias = gyroBiasBound_;
    bound.gyroMatrix = gyroColBound_;
    result_.earthRateBound = bound.toVector();
    // A bound b taken as a uniform error on [-b, b] has variance b^2 / 3.
    result_.terms.sigma = (var.toVector() + result_.earthRateBound.cwiseAbs2() / 3.0).cwiseSqrt();
  }

 private:
  /// The unknown horizontal Earth rate turns the integrated attitude by up to
  /// Omega_h t; that moves the integral of the Earth rate (magnitude Omega) by up to
  /// Omega Omega_h sum w_k t_k.
  double attitudeCoupling(const MotionIntegral& m) const {
    return std::hypot(earth_.vertical, earth_.horizontal) * earth_.horizontal * m.timeMoment;
  }

  /// Per-sample gyro noise pooled over the six poses (rad/s, per axis).
  Eigen::Vector3d pooledGyroNoise() const {
    Eigen::Vector3d var = Eigen::Vector3d::Zero();
    for (const DiscretePose& p : result_.poses) var += p.gyroNoise.cwiseAbs2() / kPoseCount;
    return var.cwiseSqrt();
  }

  void solveTurnColumns() {
    const Eigen::Vector3d noise = pooledGyroNoise();
    for (const DiscreteRotation& r : result_.rotations) {
      if (!r.used) continue;
      const Eigen::Vector3d up = upVector(poseIndex(r.downBefore));
      const MotionIntegral m = integrateMotion(samples_, r.motion, r.samples, gyroBias_, earth_.vertical * up);
      const int k = r.axis.axis;
      const double theta = r.axis.sign * options_.turnAngle;
      G_.col(k) = (m.rate - G_ * (earth_.vertical * m.attitude * up)) / theta;
      gyroColVar_.col(k) = (m.weightSquares * noise.cwiseAbs2() +
                            m.duration * m.duration * gyroBiasVar_) / (theta * theta);
      // The horizontal Earth rate during the turn, through the bias before it, and
      // through the attitude it turns unseen.
      gyroColBound_.col(k) = (earth_.horizontal * horizontalReach(G_ * m.attitude, up) +
                              m.duration * gyroBiasBound_ +
                              Eigen::Vector3d::Constant(attitudeCoupling(m))) / std::abs(theta);
    }
  }

  void solveRateTableColumns() {
    const Eigen::Vector3d noise = pooledGyroNoise();
    const double w = options_.rateTableRate;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d diff = Eigen::Vector3d::Zero(), var = Eigen::Vector3d::Zero(),
                      reach = Eigen::Vector3d::Zero();
      for (const DiscreteRotation& r : result_.rotations) {
        if (!r.used || r.axis.axis != k) continue;
        const Eigen::Vector3d up = upVector(poseIndex(r.downBefore));
        const MotionIntegral m = integrateMotion(samples_, r.motion, r.samples, gyroBias_, earth_.vertical * up);
        // Mean rate less the mean vertical Earth rate, with the sense of the segment.
        diff += r.axis.sign * (m.rate - G_ * (earth_.vertical * m.attitude * up)) / m.duration;
        var += m.weightSquares / (m.duration * m.duration) * noise.cwiseAbs2();
        reach += (earth_.horizontal * horizontalReach(G_ * m.attitude, up) +
                  Eigen::Vector3d::Constant(attitudeCoupling(m))) / m.duration;
      }
      // The bias cancels in m+ - m-: diff already holds both signs' means.
      G_.col(k) = diff / (2.0 * w);
      gyroColVar_.col(k) = var / (4.0 * w * w);
      gyroColBound_.col(k) = reach / (2.0 * w);
    }
  }

  const std::vector<ImuSample>& samples_;
  const SixPositionOptions& options_;
  SixPositionResult& result_;
  EarthRate earth_;
  Eigen::Matrix3d A_ = Eigen::Matrix3d::Identity(), G_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d accelColVar_ = Eigen::Matrix3d::Zero(), gyroColVar_ = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d gyroColBound_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d accelBias_ = Eigen::Vector3d::Zero(), accelBiasVar_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyroBias_ = Eigen::Vector3d::Zero(), gyroBiasVar_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyroBiasBound_ = Eigen::Vector3d::Zero();
};

std::string degrees(double rad) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f deg", rad / units::kDeg);
  return text;
}

/// Measures each candidate motion and decides which are the gyro turns (or rate-table
/// segments) to use: one turn per axis, or one segment of each sense per axis. Throws
/// SixPositionError when an axis has none, with what was found about it.
void classifyRotations(const std::vector<ImuSample>& samples, const std::vector<RotationCandidate>& candidates,
                       const SensorSpec& spec, const SixPositionOptions& options, const Eigen::Vector3d& gyroBias,
                       SixPositionResult& result) {
  const bool rateTable = options.rateTableRate > 0.0;
  const double turnTolerance = options.turnTolerance > 0.0
                                   ? options.turnTolerance
                                   : 10.0 * units::kDeg + 4.0 * spec.gyro.scale * options.turnAngle;
  std::array<std::array<bool, 2>, 3> taken{};  // [axis][sense < 0]
  for (const RotationCandidate& c : candidates) {
    DiscreteRotation r;
    r.downBefore = c.downBefore;
    r.motion = r.samples = c.whole;
    if (rateTable) {
      const auto part = constantRatePart(samples, c.whole, gyroBias, options.rateTableRate, options);
      if (!part) continue;  // not at the table's rate at all: the unit was moved
      r.samples = *part;
      const MotionIntegral m = integrateMotion(samples, c.whole, *part, gyroBias, Eigen::Vector3d::Zero());
      r.axis = dominantAxis(m.rate);
      r.measured = std::abs(m.rate(r.axis.axis)) / m.duration;
      if (std::abs(r.measured - options.rateTableRate) > options.rateTolerance * options.rateTableRate)
        r.reason = "turned at " + degrees(r.measured) + "/s about its axis, expected " +
                   degrees(options.rateTableRate) + "/s";
    } else {
      const MotionIntegral m = integrateMotion(samples, c.whole, c.whole, gyroBias, Eigen::Vector3d::Zero());
      r.axis = dominantAxis(m.rate);
      r.measured = m.rate.norm();
      // Re-placing the unit on the same face turns it a little; a turn is more than half.
      if (!c.sectionAxis && r.measured < options.turnAngle / 2.0) continue;
      if (c.sectionAxis && *c.sectionAxis != r.axis.axis)
        r.reason = "turned about " + r.axis.name() + ", not about the section's axis";
      else if (std::abs(r.measured - options.turnAngle) > turnTolerance)
        r.reason = "turned " + degrees(r.measured) + ", expected " + degrees(options.turnAngle) + " +/- " +
                   degrees(turnTolerance);
    }
    r.startTime = samples[r.samples.first].t;
    r.endTime = samples[r.samples.last].t;
    bool& slot = taken[static_cast<std::size_t>(r.axis.axis)][rateTable && r.axis.sign < 0 ? 1 : 0];
    if (r.reason.empty() && slot)
      r.reason = std::string("another ") + (rateTable ? "segment" : "turn") + " about " +
                 (rateTable ? r.axis.name() : std::string(1, static_cast<char>('x' + r.axis.axis))) +
                 " is used";
    r.used = r.reason.empty();
    slot = slot || r.used;
    if (!r.used)
      result.notes.push_back("the " + std::string(rateTable ? "segment" : "turn") + " at " +
                             std::to_string(static_cast<int>(std::lround(r.startTime))) + " s is not used: " +
                             r.reason);
    result.rotations.push_back(r);
  }
  for (int k = 0; k < 3; ++k) {
    const auto& slots = taken[static_cast<std::size_t>(k)];
    const std::string axis(1, static_cast<char>('x' + k));
    std::string rejected;
    for (const DiscreteRotation& r : result.rotations)
      if (r.axis.axis == k && !r.used)
        rejected += "; at " + std::to_string(static_cast<int>(std::lround(r.startTime))) + " s it " + r.reason;
    if (!rateTable && !slots[0])
      throw SixPositionError("no usable turn of " + degrees(options.turnAngle) + " about " + axis +
                             " between two still poses on the same face" + rejected);
    if (rateTable && !(slots[0] && slots[1]))
      throw SixPositionError("no usable rate-table segment at " + std::string(slots[0] ? "-" : "+") +
                             degrees(options.rateTableRate) + "/s about " + axis + rejected);
  }
}

}  // namespace

SixPositionResult sixPositionCalibration(const std::vector<ImuSample>& samples, const SensorSpec& spec,
                                         const SixPositionOptions& options,
                                         const std::optional<SixPositionSections>& sections) {
  SixPositionResult result;
  result.gyroMethod = options.rateTableRate > 0.0 ? "rate-table" : "turns";
  const std::vector<RotationCandidate> candidates =
      findPosesAndMotions(samples, spec, options, sections, result);
  Solver solver(samples, spec, options, result);
  solver.solveAccel();
  solver.solveGyroBias();  // a turn is told by its angle, which needs the bias
  classifyRotations(samples, candidates, spec, options, solver.gyroBias(), result);
  solver.solveGyro();
  solver.finish();
  return result;
}

}  // namespace imucal
