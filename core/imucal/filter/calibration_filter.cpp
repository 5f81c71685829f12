#include "imucal/filter/calibration_filter.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Cholesky>

#include "imucal/model/chi_square.h"
#include "imucal/model/earth.h"
#include "imucal/model/turn_closure.h"
#include "imucal/sim/trajectory.h"
#include "imucal/model/units.h"
#include "imucal/signal/held_poses.h"

namespace imucal {

namespace {

bool finite(const NavState& s) {
  return s.q_nb.coeffs().allFinite() && s.velocity_n.allFinite() && s.displacement_n.allFinite() &&
         std::isfinite(s.position.latitude) && std::isfinite(s.position.longitude) && std::isfinite(s.position.height);
}

constexpr double kHistoryInterval = 0.1;     ///< s: about 10 Hz
/// Mean NIS over a second of still updates (expectation 6, standard deviation 0.35 at
/// 100 Hz) at twice its expectation means the zero-velocity assumption does not hold
/// (a 2 cm push of the unit reaches 18); the warning ends below 1.5 times. No mean can
/// exceed the gate below (kGateNis): an update beyond it is set aside instead.
constexpr double kZuptViolationNis = 12.0;
constexpr double kZuptClearNis = 9.0;
/// A gyro sample this close to the spec's full scale is clipped.
constexpr double kSaturated = 0.999;
/// The gate of a zero-motion update: chi-square with 6 degrees of freedom beyond its
/// one-sided 1e-7 point (about 45; z = 5.2): a filter whose model fits passes 30,000
/// updates (5 min at 100 Hz) without one beyond it 99.7 % of the time.
const double kGateNis = chiSquareQuantile(6.0, 5.2);
/// A stretch set aside ends when the unit is still again, or after this long (s) where it
/// goes on turning (a plan without dwells); where it does not turn, after this and the
/// still detector's warm-up (it may never be still enough for the detector).
constexpr double kSetAsideLongest = 1.0;
/// What it lets go of the attitude at its end (rad): a motion the model could not follow
/// may have turned it by a degree beyond what the gyro says. The velocity and position
/// start anew (anchorNavigation).
constexpr double kSetAsideAttitude = units::kDeg;
/// The still after a stretch levels the attitude again where its force shows the tilt
/// off by more than this many sigmas of the tilt with the let-go (3 deg at the least),
/// or where that sigma is beyond kSmallTilt: a spike or a clipped turn that the gyro
/// could not follow, after which every update would be set aside again.
constexpr double kRelevelSigmas = 3.0;
/// Beyond this tilt sigma (rad) the small-angle model no longer holds (a spike's
/// rates made the attitude's covariance meaningless): the still after a stretch levels again.
constexpr double kSmallTilt = 5.0 * units::kDeg;
/// A motion: the rate above kMotionRate (rad/s, beyond a hand's tremor: held_poses.h),
/// until it has stayed below for kMotionGap (s: a hand's settling motion after a turn
/// belongs to the turn, as in turn_detector.h). One that ends within kUndoneMotion (rad)
/// of where it began, and turned at least kNamedMotion and less than kHalfTurn in all (a
/// full turn of Ferraris' method ends where it began too), is named: a grip, a double
/// turn. The filter follows it as any motion.
constexpr double kMotionRate = 5.0 * units::kDeg;
constexpr double kMotionGap = TurnDetector::kSettleGap;
constexpr double kUndoneMotion = 10.0 * units::kDeg;
constexpr double kNamedMotion = 1.0 * units::kDeg;
constexpr double kHalfTurn = 180.0 * units::kDeg;
/// How old the checkpoint a divergence goes back to may be (s).
constexpr double kCheckpointInterval = 1.0;
/// A still update spans several base intervals only while each of them would pass its
/// own zero-motion update at 1 % (closeBaseInterval): a hand that starts to move ends
/// the span, and the gate then sees the motion at the base rate, as without spans.
const double kQuietNis = chiSquareQuantile(6.0, kNormal99);
/// ... and only while the unit turns slower than this (rad/s): the updates of a turning
/// unit see it at different attitudes, which one update at their mean time does not (on
/// Ferraris' slow turns, spans over them left Kgxy's sigma 14 % wide).
constexpr double kStillMergeRate = 0.5 * units::kDeg;

/// The mean of two linearization points over their times Ta and Tb (the latitude and
/// height are b's).
LinearizationPoint meanPoint(const LinearizationPoint& a, double Ta, const LinearizationPoint& b, double Tb) {
  const double wa = Ta / (Ta + Tb), wb = Tb / (Ta + Tb);
  LinearizationPoint mean = b;
  mean.C_nb = wa * a.C_nb + wb * b.C_nb;
  mean.omega_b = wa * a.omega_b + wb * b.omega_b;
  mean.f_b = wa * a.f_b + wb * b.f_b;
  return mean;
}

std::string fixed(double value, int decimals) {
  std::ostringstream s;
  s.precision(decimals);
  s << std::fixed << value;
  return s.str();
}

/// "t = 12.34 s: text", the form of every event message.
std::string format(double t, const std::string& text) { return "t = " + fixed(t, 2) + " s: " + text; }
/// "t = 12.34-13.50 s: text", for a stretch of the log.
std::string format(double from, double to, const std::string& text) {
  return "t = " + fixed(from, 2) + "-" + fixed(to, 2) + " s: " + text;
}

/// The body axis whose horizontal part carries the heading: x, or y where x is near
/// vertical; y points 90 deg counter-clockwise of x seen from above, so its azimuth is
/// the heading less `offset`.
struct HeadingAxis {
  Eigen::Vector3d axis_b;
  double offset;
};
HeadingAxis headingAxis(const Eigen::Vector3d& up_b) {
  if (std::abs(up_b.x()) > 0.7) return {Eigen::Vector3d::UnitY(), 0.5 * units::kPi};
  return {Eigen::Vector3d::UnitX(), 0.0};
}

/// C_nb from the up direction in body axes and the heading (of headingAxis()).
Eigen::Matrix3d levelledAttitude(const Eigen::Vector3d& up_b, double heading) {
  const HeadingAxis h = headingAxis(up_b);
  const double azimuth = heading - h.offset;
  const Eigen::Vector3d a = (h.axis_b - h.axis_b.dot(up_b) * up_b).normalized();  // azimuth `azimuth`
  const Eigen::Vector3d b = a.cross(up_b);                               // azimuth + 90 deg
  const Eigen::Vector3d north = std::cos(azimuth) * a - std::sin(azimuth) * b;
  const Eigen::Vector3d east = std::sin(azimuth) * a + std::cos(azimuth) * b;
  Eigen::Matrix3d C_nb;
  C_nb.row(0) = east.transpose();
  C_nb.row(1) = north.transpose();
  C_nb.row(2) = up_b.transpose();
  return C_nb;
}

}  // namespace

CalibrationFilter::CalibrationFilter(const SensorSpec& spec, Covariance mode, const std::optional<TermPrior>& prior)
    : spec_(spec),
      mode_(mode),
      stillDetector_(StillDetectorConfig::forSpec(spec), spec.sampleRate),
      stillWarmUp_(StillDetectorConfig::forSpec(spec).window + StillDetectorConfig::forSpec(spec).holdTime),
      updateInterval_(1.0 / std::min(spec.filter.updateRate, spec.sampleRate)),
      stillMergeCount_(spec.filter.stillUpdateSpan),
      termCount_(spec.termCount()),
      zeroRotation_(spec.hasGSensitivity()),
      gravity_(spec.gravity()),
      siteEarthRate_(earth::earthRateNav(spec.site.latitude)),
      turns_(turningRateThreshold(spec), turnSpanRate(spec)),
      heldDetector_(heldPoseDetector(spec), spec.sampleRate) {
  priorVariance_ = spec.termPriorSigma().cwiseAbs2();
  prior_ = prior.value_or(TermPrior{TermVector::Zero(), spec.termPriorSigma()});
  recentNis_.assign(static_cast<std::size_t>(std::lround(1.0 / updateInterval_)), 6.0);
  nisSum_ = 6.0 * static_cast<double>(recentNis_.size());
}

void CalibrationFilter::push(const ImuSample& sample) {
  if (phase_ == Phase::Failed) return;
  if (phase_ == Phase::Running) {
    admit(sample);
    return;
  }
  startBuffer_.push_back(sample);
  const bool still = stillDetector_.push(sample);
  const double stillFor = sample.t - startBuffer_.front().t;
  if (!still && stillFor > stillWarmUp_ + 1.0 / spec_.sampleRate) {
    fail(format(sample.t, "the log must start with the unit still for at least " +
                              fixed(spec_.filter.startStill, 1) + " s (filter.start_still_s), but it moved " +
                              fixed(stillFor, 2) + " s after the start"));
    return;
  }
  if (still && stillFor >= spec_.filter.startStill) start();
}

void CalibrationFilter::fail(const std::string& message) {
  phase_ = Phase::Failed;
  events_.push_back({previous_ ? previous_->t : 0.0, FilterEvent::Severity::Error, message});
}

void CalibrationFilter::start() {
  Eigen::Vector3d meanF = Eigen::Vector3d::Zero(), meanW = Eigen::Vector3d::Zero();
  for (const ImuSample& s : startBuffer_) {
    meanF += s.accel;
    meanW += s.gyro;
  }
  meanF /= static_cast<double>(startBuffer_.size());
  meanW /= static_cast<double>(startBuffer_.size());
  Eigen::Matrix3d C_nb = levelledAttitude(meanF.normalized(), spec_.site.heading);
  const bool gyrocompass = headingSource(spec_) == HeadingSource::Gyrocompass;
  if (gyrocompass) {
    // The mean rate's horizontal part is the Earth rate, pointing North: where it points
    // in the guessed frame (azimuth a) is how far the guess is off.
    const Eigen::Vector3d w_n = C_nb * meanW;
    const double a = std::atan2(w_n.x(), w_n.y());
    C_nb = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix() * C_nb;
  }
  coarseGyroBias_ = meanW - C_nb.transpose() * siteEarthRate_;

  NavState initial;
  initial.t = startBuffer_.front().t;
  initial.q_nb = Quaternion(C_nb);
  initial.position = siteOf(spec_);
  nav_.emplace(initial);
  const double stillDuration = startBuffer_.back().t - startBuffer_.front().t;
  P_ = initialCovariance(spec_, C_nb, meanF, stillDuration, prior_.sigma);
  startAttitude_ = initial.q_nb;
  startHeadingSigma_ = std::sqrt(P_(2, 2));
  // Residual sensor terms relative to the compensation: the state starts at the pass's
  // linearization point (0; the gyro bias at the start still's, which the samples have
  // taken out), not at the prior's mean. Started at the mean, every pass's early turns
  // ran the strapdown with the coarse stage's errors, which a carried turn then took
  // beyond the linear model (docs/profile.md). The mean comes in as the information
  // P0^-1 (mean - start), and what the filter reports adds P_ss of it: for the linear
  // model the posterior mean is exactly that.
  x_.setZero();
  TermVector start = TermVector::Zero();
  start.head<3>() = coarseGyroBias_;
  const TermVector priorVariance = prior_.sigma.cwiseAbs2();
  priorPull_ = TermVector::Zero();
  for (int i = 0; i < kSensorStateCount; ++i)
    if (priorVariance(i) > 0.0) priorPull_(i) = (prior_.mean(i) - start(i)) / priorVariance(i);
  refreshLinearization();
  intervalStart_ = initial.t;
  baseStart_ = initial.t;
  nextRecord_ = initial.t;
  phase_ = Phase::Running;

  // The heading the start-up found, in the convention of levelledAttitude().
  const HeadingAxis h = headingAxis(meanF.normalized());
  const Eigen::Vector3d axis_n = C_nb * h.axis_b;
  const double heading = std::fmod((std::atan2(axis_n.x(), axis_n.y()) + h.offset) / units::kDeg + 360.0, 360.0);
  const std::string source = gyrocompass ? "by gyrocompassing" : "from the spec (site.heading_deg)";
  events_.push_back({initial.t, FilterEvent::Severity::Info,
                     format(initial.t, "levelled from " + std::to_string(startBuffer_.size()) +
                                           " still samples; heading " + fixed(heading, 2) + " deg " + source +
                                           ", 1-sigma " + fixed(startHeadingSigma_ / units::kArcmin, 1) +
                                           " arcmin")});
  const std::vector<ImuSample> buffered = std::move(startBuffer_);
  startBuffer_.clear();
  for (const ImuSample& s : buffered) admit(s);
}

void CalibrationFilter::admit(const ImuSample& sample) {
  if (!lookAhead()) {
    process(sample, false);
    return;
  }
  if ((sample.gyro - coarseGyroBias_).norm() > kStillCoreRate) rotatingTimes_.push_back(sample.t);
  pending_.push_back(sample);
  while (phase_ == Phase::Running && !pending_.empty() && pending_.front().t <= sample.t - kStillCoreMargin)
    processPending(sample.t);
}

void CalibrationFilter::processPending(double lastKnown) {
  const ImuSample sample = pending_.front();
  pending_.pop_front();
  // In a still core: no rotating sample within the margin on either side, of those known.
  while (!rotatingTimes_.empty() && rotatingTimes_.front() < sample.t - kStillCoreMargin) rotatingTimes_.pop_front();
  const bool core = (rotatingTimes_.empty() || rotatingTimes_.front() > std::min(sample.t + kStillCoreMargin, lastKnown));
  process(sample, core);
}

bool CalibrationFilter::turnAhead(double t) const {
  bool reaches = false;
  double angle = 0.0;
  const double needed = turns_.spanAngleAt(t);
  for (const ImuSample& next : pending_) {
    const double rate = (next.gyro - coarseGyroBias_).norm();  // the Earth rate is far below the span
    if (rate <= turns_.span()) return false;
    angle += rate * (next.t - t);
    t = next.t;
    reaches = reaches || rate > turns_.threshold();
    if (reaches && angle >= needed) return true;
  }
  return false;
}

TermVector CalibrationFilter::centredEstimate() const {
  TermVector e = x_.tail<kSensorStateCount>();
  e.head<3>() += coarseGyroBias_;
  return e;
}

TermVector CalibrationFilter::estimate() const {
  return centredEstimate() + P_.bottomRightCorner<kSensorStateCount, kSensorStateCount>() * priorPull_;
}

void CalibrationFilter::refreshLinearization() {
  linearization_ = ErrorTerms::fromVector(centredEstimate());
  gyroInverse_ = (Eigen::Matrix3d::Identity() + linearization_.gyroMatrix).inverse();
  accelInverse_ = (Eigen::Matrix3d::Identity() + linearization_.accelMatrix).inverse();
}

void CalibrationFilter::process(const ImuSample& raw, bool stillCore) {
  // A still update under way ends before a sample that turns, or with the zero-rotation
  // update one outside the still core (its intervals are still, and in the core).
  if (mergedIntervals_ > 0 && ((raw.gyro - coarseGyroBias_).norm() > kStillMergeRate || (zeroRotation_ && !stillCore)))
    propagateAndUpdate();
  ImuSample s = raw;
  s.gyro -= coarseGyroBias_;
  sumGyro_ += previous_ ? Eigen::Vector3d(0.5 * (previous_->gyro + s.gyro)) : s.gyro;
  intervalStillCore_ = intervalStillCore_ && stillCore;
  const double dt = previous_ ? s.t - previous_->t : 0.0;
  if (previous_) {
    // A sample the strapdown cannot integrate (a rate that overflows it: only a source
    // that does not check its input, the readers refuse it) is taken as missing.
    const NavState before = nav_->state();
    nav_->update(*previous_, s);
    if (!finite(nav_->state())) nav_.emplace(before);
  }
  previous_ = s;
  stillNow_ = heldDetector_.push(raw);

  const Eigen::Matrix3d C_nb = nav_->state().q_nb.toRotationMatrix();
  const Eigen::Vector3d omega_nb = s.gyro - C_nb.transpose() * siteEarthRate_;
  const double rate = omega_nb.norm();
  followMotion(rate, dt);
  const bool turningNow = turns_.push(s.t, rate, turns_.mayStartAhead(rate) && turnAhead(s.t));
  sumC_ += C_nb;
  const Eigen::Vector3d f = accelInverse_ * (raw.accel - linearization_.accelBias);
  sumOmega_ += gyroInverse_ * (raw.gyro - linearization_.gyroBias - linearization_.gSensitivity * f);
  sumF_ += f;
  sumInputForce_ += raw.accel;
  intervalTurning_ = intervalTurning_ || turningNow;
  if (spec_.gyro.range > 0.0 && raw.gyro.cwiseAbs().maxCoeff() >= kSaturated * spec_.gyro.range) {
    ++intervalSaturated_;
    if (!saturationReported_) {
      saturationReported_ = true;
      events_.push_back({s.t, FilterEvent::Severity::Warning,
                         format(s.t, "the gyro reads its full scale (gyro.range_deg_s): the attitude is let go "
                                     "while it does, and found again from the still periods after")});
    }
  } else if (!turningNow) {
    saturationReported_ = false;  // one event a turn
  }
  ++intervalSamples_;
  if (s.t - baseStart_ >= updateInterval_ - 1e-9) closeBaseInterval(s.t);
  if (phase_ == Phase::Running && s.t >= nextRecord_ - 1e-9) {
    record(s.t);
    nextRecord_ += kHistoryInterval;
  }
}

void CalibrationFilter::closeBaseInterval(double t) {
  ++mergedIntervals_;
  baseStart_ = t;
  // What the base interval's own zero-motion update would have measured, and when.
  const Vector6 z = strapdownMotion();
  spanZ_ += z;
  spanTime_ += t;
  const bool goesOn = mergedIntervals_ < stillMergeCount_ && windowAllowsSpan(t) && stillNow_ && !intervalTurning_ &&
                      !setAsideStart_ && intervalSaturated_ == 0 && phase_ == Phase::Running && quiet(z);
  if (!goesOn) propagateAndUpdate();
}

bool CalibrationFilter::windowAllowsSpan(double t) const {
  // The zero-rotation window (still_rate_window.h) takes each covariance step, a span's
  // step put off included, and must end where it would without spans: where windows of
  // another length end, the noise they share moves the terms by a few percent of their
  // sigma (0.33 sigma on the consumer preset with G). So a span lies within one still
  // core and one window; with a hold rate the window is the whole core.
  if (!zeroRotation_) return true;
  if (!intervalStillCore_) return false;
  const double added = stillRate_.time() + (deferred_ ? deferred_->T : 0.0);
  return spec_.handMotion.holdRate > 0.0 || added + (t - intervalStart_) < kStillRateWindow - 1e-9;
}

Vector6 CalibrationFilter::strapdownMotion() const {
  Vector6 z;
  z << nav_->state().velocity_n, nav_->state().displacement_n;
  return z;
}

bool CalibrationFilter::quiet(const Vector6& z) const {
  // z's zero-motion update now, against the covariance of the last update (the span's
  // growth and the sensor terms' share are small in a still).
  return z.dot(zeroMotionInnovationCovariance(P_, zeroMotionNoise(spec_, false)).llt().solve(z)) < kQuietNis;
}

void CalibrationFilter::propagateAndUpdate() {
  const double T = previous_->t - intervalStart_;
  const double n = intervalSamples_;
  // The base intervals this update spans (closeBaseInterval). A span that a turning
  // sample ends early (process) ends inside a base interval, whose update at its end
  // counts that part: the base intervals keep their grid.
  const int spanned = mergedIntervals_;
  LinearizationPoint point;
  point.C_nb = sumC_ / n;
  point.omega_b = sumOmega_ / n;
  point.f_b = sumF_ / n;
  point.latitude = nav_->state().position.latitude;
  point.height = nav_->state().position.height;
  point.carriedTurn = spec_.carried() && intervalTurning_;
  // A span's covariance step on from its update (below) was put off to this interval's
  // first step, where this interval goes on with the still: otherwise it is made now.
  if (deferred_ && !continuesStill()) makeDeferredStep();
  // The core ended with the last interval: its window's update, at the window's end.
  if (!intervalStillCore_ && stillRate_.open()) applyStillRate();
  // A still update over several base intervals (closeBaseInterval) is made at the mean
  // time of their updates, with the mean of what they measured (over the span the
  // strapdown's errors grow as a line): the propagation to it, the update, and the
  // propagation on to the end.
  const bool merged = spanned > 1;
  const double toUpdate = merged ? spanTime_ / spanned - intervalStart_ : T;
  const ErrorDynamics F = errorDynamics(point);
  // The first covariance step takes the one put off with it, linearized at the mean of
  // both parts' points: each point holds its samples' noise, which F carries into the
  // covariance; full rate's steps add up their F, and one step at either part's point
  // alone moved sigmas on the MPU-6050 by 0.4 % (docs/profile.md).
  const double deferredTime = deferred_ ? deferred_->T : 0.0;
  const double firstStep = deferredTime + toUpdate;
  const LinearizationPoint firstPoint =
      deferred_ ? meanPoint(deferred_->point, deferredTime, point, toUpdate) : point;
  const Transition Phi = discretize(deferred_ ? errorDynamics(firstPoint) : F, firstStep, termCount_);
  NavMatrix Qk = discreteProcessNoise(Phi, firstPoint.C_nb, spec_.gyro.arw, spec_.accel.vrw, firstStep);
  // A clipped rate is beyond the range by an unknown amount: the attitude may turn by up
  // to a full-scale rate times the clipped samples' time, on any axis.
  if (intervalSaturated_ > 0) {
    const double angle = spec_.gyro.range * intervalSaturated_ / spec_.sampleRate;
    Qk.block<3, 3>(states::kAttitude, states::kAttitude).diagonal().array() += angle * angle;
  }
  // Turn closure (turn_closure.h): a hand's motion turns the attitude by more than the
  // gyro's noise, with the specific force beyond gravity of each kClosureWindow while the
  // unit turns (a window a turn's end cuts short counts as it is), beyond what its noise
  // explains. The force is the samples' as given (compensated with the pass's
  // linearization point, which the fixed point makes the unit's terms), not with the
  // running estimate, whose error early in a log reads as force. At rest the force is
  // gravity, and its noise alone would add attitude noise that a unit of Table 1's
  // precision feels: its gyro terms' sigma grew by 18 % on it.
  if (spec_.filter.turnClosure > 0.0) {
    if (intervalTurning_) {
      closureForce_ += sumInputForce_;
      closureSamples_ += intervalSamples_;
      closureTime_ += T;
    }
    if (closureSamples_ > 0 && (closureTime_ >= kClosureWindow - 1e-9 || !intervalTurning_)) {
      const Eigen::Vector3d f = closureForce_ / closureSamples_;
      const double noise = spec_.accel.vrw * std::sqrt(spec_.sampleRate / closureSamples_);
      Qk.block<3, 3>(states::kAttitude, states::kAttitude).diagonal().array() +=
          turnClosureVariance(spec_.filter.turnClosure, excessForce(f, gravity_, noise), gravity_, closureTime_);
      closureForce_.setZero();
      closureSamples_ = 0;
      closureTime_ = 0.0;
    }
  }

  propagateState(F, toUpdate);
  propagateCovariance(Phi, Qk);

  // The still-rate window takes each covariance step with its share of the angle (a
  // span's step put off with this one).
  const bool inWindow = inStillRateWindow();
  const Eigen::Vector3d stillRate =
      inWindow ? Eigen::Vector3d(sumGyro_ / n - point.C_nb.transpose() * earth::earthRateNav(point.latitude))
               : Eigen::Vector3d::Zero();
  if (inWindow) {
    const Eigen::Vector3d deferredAngle = deferred_ ? deferred_->angle : Eigen::Vector3d::Zero();
    stillRate_.add(Phi, firstPoint, stillRate * toUpdate + deferredAngle, spec_.gyro.arw, firstStep);
    if (!merged && stillRate_.full(spec_.handMotion.holdRate)) applyStillRate();
  }
  deferred_.reset();

  // A carried unit moves while it turns: no zero-motion update then, and its position
  // is let go as the turn starts (releasePosition), held again from the next still.
  const bool carriedNow = spec_.carried() && intervalTurning_;
  if (carriedNow && !previousIntervalTurning_) releasePosition(P_, spec_.handMotion.carry);
  previousIntervalTurning_ = intervalTurning_;
  double nis = 0.0;
  bool setAside = setAsideStart_.has_value();
  if (setAside) setAsideTurning_ = setAsideTurning_ || intervalTurning_;
  if (!carriedNow) {
    const ZeroMotionNoise noise = zeroMotionNoise(spec_, intervalTurning_);
    const Vector6 z = merged ? Vector6(spanZ_ / spanned) : strapdownMotion();
    setAside = setAsideUpdate(z - x_.segment<6>(states::kVelocity), noise, nis);
    if (!setAside) {
      const Vector6 innovation = z - x_.segment<6>(states::kVelocity);  // 0 where an anchor came
      // A still update spanning several base intervals holds the information of their
      // zero-motion updates: its noise variance is theirs over their count. The gate
      // and the NIS statistics keep the base interval's noise (docs/profile.md).
      ZeroMotionNoise spanNoise = noise;
      spanNoise.velocity /= std::sqrt(static_cast<double>(spanned));
      spanNoise.position /= std::sqrt(static_cast<double>(spanned));
      const ZeroMotionGain gain = mode_ == Covariance::Structured ? updateCovariance(P_, spanNoise, termCount_)
                                                                  : updateCovarianceDense(P_, spanNoise, termCount_);
      x_ += gain.K * innovation;
      stillRate_.afterZeroMotionUpdate(gain.K);
    }
  }
  if (merged) {
    // On to the span's end: the state now, with the strapdown it corrects; the covariance
    // step is put off to the next update's first step, which then spans both (one step a
    // span fewer), except after a set-aside or where it completes the zero-rotation
    // window, which must end where it would without spans (windowAllowsSpan).
    const double rest = T - toUpdate;
    propagateState(F, rest);
    deferred_ = DeferredStep{point, rest, inWindow, stillRate * rest};
    const bool fillsWindow =
        inWindow && spec_.handMotion.holdRate == 0.0 && stillRate_.time() + rest >= kStillRateWindow - 1e-9;
    if (setAside || fillsWindow) makeDeferredStep();
  }
  const std::string diverged = divergence(nis);
  if (!diverged.empty()) {
    recover(diverged);
    setAside = true;
    nis = 0.0;
  }

  // Closed loop: the navigation errors go back into the strapdown and are reset.
  nav_->correct(x_.segment<3>(states::kAttitude), x_.segment<3>(states::kVelocity),
                x_.segment<3>(states::kPosition));
  x_.head<kNavStateCount>().setZero();
  refreshLinearization();

  // A checkpoint: an update that passed its gate (not an anchor), the unit still; at
  // once after a stretch set aside, so that a divergence never goes back across one.
  const bool trusted = !setAside && !carriedNow && !intervalTurning_ && stillNow_ && nis > 0.0;
  if (trusted && (!checkpoint_ || previous_->t - checkpoint_->t >= kCheckpointInterval ||
                  (!setAside_.empty() && checkpoint_->t < setAside_.back().second))) {
    if (deferred_) makeDeferredStep();  // the checkpoint's covariance is at its time
    checkpoint_ = Checkpoint{previous_->t, x_.tail<kSensorStateCount>(), P_};
  }
  if (phase_ == Phase::Running) checkInnovation(nis, intervalTurning_ || setAside);

  intervalStart_ = previous_->t;
  mergedIntervals_ = 0;
  spanZ_.setZero();
  spanTime_ = 0.0;
  intervalSamples_ = 0;
  sumC_.setZero();
  sumOmega_.setZero();
  sumF_.setZero();
  sumInputForce_.setZero();
  sumGyro_.setZero();
  intervalStillCore_ = true;
  intervalTurning_ = false;
  intervalSaturated_ = 0;
}

bool CalibrationFilter::inStillRateWindow() const { return zeroRotation_ && intervalStillCore_ && !setAsideStart_; }

bool CalibrationFilter::continuesStill() const {
  return stillNow_ && !intervalTurning_ && intervalSaturated_ == 0 && !setAsideStart_ &&
         deferred_->inWindow == inStillRateWindow();
}

void CalibrationFilter::makeDeferredStep() {
  const DeferredStep d = *deferred_;
  deferred_.reset();
  const Transition Phi = discretize(errorDynamics(d.point), d.T, termCount_);
  propagateCovariance(Phi, discreteProcessNoise(Phi, d.point.C_nb, spec_.gyro.arw, spec_.accel.vrw, d.T));
  if (d.inWindow) {
    stillRate_.add(Phi, d.point, d.angle, spec_.gyro.arw, d.T);
    if (stillRate_.full(spec_.handMotion.holdRate)) applyStillRate();
  }
}

void CalibrationFilter::propagateState(const ErrorDynamics& F, double T) {
  // The navigation errors grow from themselves and the residual sensor terms: x_n by
  // A x_n + B x_s of discretize, A = I + Fnn T + (Fnn T)^2 / 2 and B = (I + Fnn T / 2) Fns T.
  const Eigen::Matrix<double, kNavStateCount, 1> rate =
      F.Fnn * x_.head<kNavStateCount>() + F.Fns * x_.tail<kSensorStateCount>();
  x_.head<kNavStateCount>() += T * rate + 0.5 * T * T * (F.Fnn * rate);
}

void CalibrationFilter::propagateCovariance(const Transition& Phi, const NavMatrix& Qk) {
  if (mode_ == Covariance::Structured) imucal::propagateCovariance(P_, Phi, Qk, termCount_);
  else propagateCovarianceDense(P_, Phi, Qk, termCount_);
}

bool CalibrationFilter::setAsideUpdate(const Vector6& innovation, const ZeroMotionNoise& noise, double& nis) {
  nis = 0.0;  // set aside, or the anchor's (its innovation is 0)
  if (setAsideStart_) {
    // Not still yet: a unit that does not turn gets the time the detector needs to say so.
    const double longest = turns_.turning() ? kSetAsideLongest : kSetAsideLongest + stillWarmUp_;
    if (!stillNow_ && (mustLevel() || previous_->t - *setAsideStart_ < longest)) return true;
    endSetAside(previous_->t, noise);
    return false;  // the anchor after it
  }
  const Matrix6 S = zeroMotionInnovationCovariance(P_, noise);
  nis = innovation.dot(S.llt().solve(innovation));
  if (!(nis > kGateNis)) return false;
  setAsideStart_ = intervalStart_;
  setAsideNis_ = nis;
  setAsideTurning_ = intervalTurning_;
  if (stillRate_.open()) stillRate_.reset();  // the window's rates are the bad moment's too
  return true;
}

void CalibrationFilter::endSetAside(double t, const ZeroMotionNoise& noise) {
  // The unit is at rest (or turning in place): the strapdown's velocity and displacement
  // are errors now, which the closed loop takes out.
  x_.segment<3>(states::kVelocity) = nav_->state().velocity_n;
  x_.segment<3>(states::kPosition) = nav_->state().displacement_n;
  const std::optional<Relevelling> levelled = stillNow_ ? relevel() : std::nullopt;
  anchorNavigation(P_, levelled ? 0.0 : kSetAsideAttitude, noise);
  setAside_.emplace_back(*setAsideStart_, t);
  std::string text;
  if (diverged_) {
    text = "set aside from the last trustworthy still to where the unit was still again, after the filter diverged";
  } else {
    text = (setAsideTurning_ ? "a motion the model cannot follow"
                             : "the unit moved while it should be still (a knock, a drop, a grip)") +
           std::string(", set aside: a zero-motion update's NIS ") + fixed(setAsideNis_, 1) + " is beyond the gate (" +
           fixed(kGateNis, 1) + "); no update until the unit was still again (or had turned 1 s), where the velocity and position " +
           "start anew and the attitude is let go by a degree";
  }
  if (levelled)
    text += "; the still after it showed the attitude " + fixed(levelled->angle / units::kDeg, 1) +
            " deg off: levelled again from its mean force, the heading let go by " +
            fixed(levelled->headingLetGo / units::kDeg, 1) + " deg";
  events_.push_back({*setAsideStart_, FilterEvent::Severity::Warning, format(*setAsideStart_, t, text)});
  setAsideStart_.reset();
  diverged_ = false;
}

void CalibrationFilter::followMotion(double rate, double dt) {
  const double t = previous_->t;
  const bool moving = rate > kMotionRate;
  if (moving && !motion_) motion_ = Motion{t, t, nav_->state().q_nb};
  if (!motion_) return;
  motion_->path += rate * dt;
  motion_->setAside = motion_->setAside || setAsideStart_.has_value();
  if (moving) motion_->lastMoving = t;
  if (t - motion_->lastMoving < kMotionGap) return;
  const double net = quaternionToRotationVector(nav_->state().q_nb * motion_->q_nb.conjugate()).norm();
  const double path = motion_->path;
  if (!motion_->setAside && net < kUndoneMotion && path >= kNamedMotion && path < kHalfTurn) {
    const std::string kind = path < kUndoneMotion ? "a grip, or the hand setting it straight" : "a double turn, or a turn undone";
    events_.push_back({motion_->start, FilterEvent::Severity::Warning,
                       format(motion_->start, motion_->lastMoving,
                              "a motion of " + fixed(path / units::kDeg, 1) + " deg in all that left the unit " +
                                  fixed(net / units::kDeg, 1) + " deg from where it was (" + kind +
                                  "): followed as a motion, not a turn of a plan")});
  }
  motion_.reset();
}

std::optional<CalibrationFilter::Relevelling> CalibrationFilter::relevel() {
  const Eigen::Vector3d f_b = accelInverse_ * (heldDetector_.meanAccel() - linearization_.accelBias);
  const Eigen::Matrix3d C_nb = nav_->state().q_nb.toRotationMatrix();
  // Where the still's force points in the computed frame, and the rotation that takes it
  // to the vertical: C_true = R(phi) C_nb, the closed loop's correction (Strapdown::correct).
  const Eigen::Vector3d up = (C_nb * f_b).normalized();
  const Eigen::Vector3d axis = up.cross(Eigen::Vector3d::UnitZ());
  const double angle = std::atan2(axis.norm(), up.z());
  if (!mustLevel() && angle <= kRelevelSigmas * tiltSigma()) return std::nullopt;
  // Upside down the axis is any horizontal one.
  const Eigen::Vector3d phi = axis.norm() > 1e-12 ? Eigen::Vector3d(axis.normalized() * angle)
                                                 : Eigen::Vector3d(angle, 0.0, 0.0);
  x_.segment<3>(states::kAttitude) = phi;
  const Eigen::Matrix3d levelled = rotationVectorToQuaternion(phi).toRotationMatrix() * C_nb;
  // The tilt is the force's: its terms' errors, its white noise over the window, and
  // what a hand's tremor leaves unexplained (filter.attitude_sigma_arcmin, as at the start).
  const double window = std::max(heldDetector_.windowDuration(), 1.0 / spec_.sampleRate);
  const double unexplained = spec_.filter.attitudeSigma.head<2>().maxCoeff();
  const double tiltNoise =
      spec_.accel.vrw * spec_.accel.vrw / window / (gravity_ * gravity_) + unexplained * unexplained;
  const Relevelling r{angle, diverged_ ? std::max(angle, kSetAsideAttitude) : angle};
  relevelAttitude(P_, levellingTilt(gravity_, levelled, f_b), tiltNoise, r.headingLetGo);
  return r;
}

double CalibrationFilter::tiltSigma() const {
  return std::sqrt(std::max(P_(0, 0), P_(1, 1)) + kSetAsideAttitude * kSetAsideAttitude);
}

bool CalibrationFilter::mustLevel() const { return diverged_ || tiltSigma() > kSmallTilt; }

std::string CalibrationFilter::divergence(double nis) const {
  // A sum is finite only where every element is (an overflow to infinity is a divergence
  // too), at 0.28 of allFinite's cost every step (docs/profile.md); over the states in
  // use, which alone the steps touch, as a fixed-size block (a dynamic one costs more).
  constexpr int kBaseStates = kNavStateCount + kBaseTermCount;
  const double sum = termCount_ == kBaseTermCount ? P_.topLeftCorner<kBaseStates, kBaseStates>().sum() : P_.sum();
  if (!std::isfinite(sum) || (P_.diagonal().head(kNavStateCount + termCount_).array() <= 0.0).any())
    return "its covariance is no longer positive";
  if (!std::isfinite(nis) || !x_.allFinite()) return "an innovation is not a number";
  return {};
}

void CalibrationFilter::recover(const std::string& reason) {
  const double t = previous_->t;
  if (!checkpoint_) {
    fail(format(t, "the filter diverged: " + reason + ", before any still it could go back to"));
    return;
  }
  x_.setZero();
  x_.tail<kSensorStateCount>() = checkpoint_->terms;
  P_ = checkpoint_->P;
  deferred_.reset();
  if (!diverged_) {
    events_.push_back({t, FilterEvent::Severity::Warning,
                       format(t, "the filter diverged (" + reason + "): it goes back to the last trustworthy still, t = " +
                                     fixed(checkpoint_->t, 2) +
                                     " s, sets aside the log since, and levels the attitude again at the next still")});
  }
  diverged_ = true;
  if (stillRate_.open()) stillRate_.reset();
  closureForce_.setZero();
  closureSamples_ = 0;
  closureTime_ = 0.0;
  // The stretches since the checkpoint are this one's now.
  while (!setAside_.empty() && setAside_.back().first >= checkpoint_->t) setAside_.pop_back();
  setAsideStart_ = checkpoint_->t;
}

void CalibrationFilter::applyStillRate() {
  const StillRateObservation o = stillRate_.observation(spec_.gyro.arw, spec_.handMotion.holdRate);
  x_ += updateStillRate(P_, o, termCount_) * (stillRate_.z() - o.H * x_);
  stillRate_.reset();
}

void CalibrationFilter::checkInnovation(double nis, bool turning) {
  // Moving mean over the last second of updates; while turning the noise is inflated
  // and the test is left to the still periods.
  const double value = turning ? 6.0 : nis;
  if (!turning) {
    stillNis_.sum += nis;
    ++stillNis_.count;
  }
  nisSum_ += value - recentNis_[nisNext_];
  recentNis_[nisNext_] = value;
  nisNext_ = (nisNext_ + 1) % recentNis_.size();
  const double meanNis = nisSum_ / static_cast<double>(recentNis_.size());
  const double t = previous_->t;
  if (meanNis > kZuptViolationNis && !zuptWarningActive_) {
    zuptWarningActive_ = true;
    events_.push_back({t, FilterEvent::Severity::Warning,
                       format(t, "zero-velocity assumption violated: the unit moved while it should "
                                 "be still, or the spec's noise is too optimistic (mean NIS " +
                                     fixed(meanNis, 1) + ", expected 6)")});
  } else if (meanNis < kZuptClearNis) {
    zuptWarningActive_ = false;
  }
}

void CalibrationFilter::record(double t) {
  history_.push_back(snapshot());
  history_.back().t = t;
}

CalibrationSnapshot CalibrationFilter::snapshot() const {
  CalibrationSnapshot s;
  s.t = previous_ ? previous_->t : 0.0;
  s.turning = turns_.turning();
  if (phase_ != Phase::Running && phase_ != Phase::Failed) return s;
  s.estimate = estimate();
  const TermVector variance = P_.diagonal().tail<kSensorStateCount>();
  s.sigma = variance.cwiseSqrt();
  s.observability.head(termCount_) =
      priorVariance_.head(termCount_).cwiseQuotient(variance.head(termCount_)).cwiseSqrt();
  return s;
}

void CalibrationFilter::finish() {
  if (phase_ == Phase::WaitingForStill) {
    const double length = startBuffer_.empty() ? 0.0 : startBuffer_.back().t - startBuffer_.front().t;
    fail("the log is too short to start: it needs at least " + fixed(spec_.filter.startStill, 1) +
         " s still at the start (filter.start_still_s), and holds " + fixed(length, 2) + " s");
  }
  if (phase_ == Phase::Failed) {
    for (const FilterEvent& e : events_)
      if (e.severity == FilterEvent::Severity::Error) throw CalibrationInputError(e.message);
  }
  if (phase_ == Phase::Running && !pending_.empty()) {
    const double lastKnown = pending_.back().t;  // the log ends: no turn after it
    while (phase_ == Phase::Running && !pending_.empty()) processPending(lastKnown);
  }
  // A still update under way at the log's end holds its intervals' information: made now.
  if (phase_ == Phase::Running && mergedIntervals_ > 0) propagateAndUpdate();
  if (phase_ == Phase::Running && deferred_) makeDeferredStep();
  if (phase_ == Phase::Running && stillRate_.open()) applyStillRate();
  if (phase_ == Phase::Running && setAsideStart_) endSetAside(previous_->t, zeroMotionNoise(spec_, false));
  if (previous_) turns_.finish(previous_->t);
  if (phase_ == Phase::Running && (history_.empty() || history_.back().t < previous_->t)) record(previous_->t);
}

CalibrationRun finishRun(CalibrationFilter& filter) {
  CalibrationRun run;
  try {
    filter.finish();
  } catch (const CalibrationInputError&) {
    if (filter.phase() != CalibrationFilter::Phase::Failed || filter.history().empty()) throw;
    run.failed = true;  // diverged after starting: the history up to then is still useful
  }
  run.final = filter.snapshot();
  run.covariance = filter.termCovariance();
  run.stillNis = filter.stillNis();
  run.history = filter.history();
  run.events = filter.events();
  run.turns = filter.turns();
  run.setAside = filter.setAside();
  return run;
}

CalibrationRun calibrateLog(const std::vector<ImuSample>& samples, const SensorSpec& spec,
                            CalibrationFilter::Covariance mode, const std::optional<TermPrior>& prior) {
  CalibrationFilter filter(spec, mode, prior);
  for (const ImuSample& s : samples) filter.push(s);
  return finishRun(filter);
}

}  // namespace imucal
