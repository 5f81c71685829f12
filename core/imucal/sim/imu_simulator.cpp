#include "imucal/sim/imu_simulator.h"

#include <cmath>

#include "imucal/model/turn_closure.h"

namespace imucal {

ErrorTerms drawTrueErrors(const SensorSpec& spec, std::uint64_t seed) {
  NormalStream normal(seed, RandomStream::TrueErrors);
  SensorSpec simulated = spec;
  simulated.gyro.gSensitivity = spec.simulatedGSensitivity();
  const TermVector sigma = simulated.termPriorSigma();
  TermVector value;
  for (int i = 0; i < kTermCount; ++i) value(i) = sigma(i) * normal.draw();
  return ErrorTerms::fromVector(value);
}

ImuSample idealImuSample(const Trajectory& trajectory, double t) {
  return idealImuSample(trajectory, trajectory.at(t), t);
}

ImuSample idealImuSample(const Trajectory& trajectory, const MotionState& m, double t) {
  const earth::Site& start = trajectory.site();
  earth::Site here = start;
  here.latitude += m.position_n.y() / (earth::meridianRadius(start.latitude) + start.height);
  here.longitude += m.position_n.x() / ((earth::primeVerticalRadius(start.latitude) + start.height) *
                                       std::cos(start.latitude));
  here.height += m.position_n.z();
  const Eigen::Vector3d omega_ie = earth::earthRateNav(here.latitude);
  const Eigen::Vector3d omega_en = earth::transportRateNav(here, m.velocity_n);
  const Quaternion q_bn = m.q_nb.conjugate();

  ImuSample s;
  s.t = t;
  s.gyro = m.omega_nb_b + q_bn * (omega_ie + omega_en);
  s.accel = q_bn * (m.acceleration_n + (2.0 * omega_ie + omega_en).cross(m.velocity_n) -
                    earth::gravityNav(here));
  return s;
}

ImuSimulator::ImuSimulator(const Trajectory& trajectory, const SensorSpec& spec,
                           const ErrorTerms& truth, const SimulationOptions& options)
    : trajectory_(trajectory),
      truth_(truth),
      options_(options),
      rate_(spec.sampleRate),
      count_(static_cast<std::size_t>(std::floor(trajectory.duration() * spec.sampleRate + 1e-9)) + 1),
      gyroSigma_(options.whiteNoise ? spec.simulation.noiseFactor * spec.gyro.arw * std::sqrt(spec.sampleRate) : 0.0),
      accelSigma_(options.whiteNoise ? spec.simulation.noiseFactor * spec.accel.vrw * std::sqrt(spec.sampleRate)
                                     : 0.0),
      turnClosure_(spec.simulatedTurnClosure()),
      gravity_(spec.gravity()),
      warmUpTime_(spec.simulation.warmUpTime),
      gyroLsb_(options.quantization ? spec.gyro.quantization : 0.0),
      accelLsb_(options.quantization ? spec.accel.quantization : 0.0),
      gyroRange_(options.quantization ? spec.gyro.range : 0.0),
      accelRange_(options.quantization ? spec.accel.range : 0.0),
      gyroDrift_(makeDrift(spec.gyro.biasInstability, spec.gyro.biasCorrelationTime,
                           1.0 / spec.sampleRate, options.biasDrift)),
      accelDrift_(makeDrift(spec.accel.biasInstability, spec.accel.biasCorrelationTime,
                            1.0 / spec.sampleRate, options.biasDrift)),
      gyroWalkStep_(options.biasDrift ? spec.simulation.gyroRandomWalk / std::sqrt(spec.sampleRate) : 0.0),
      accelWalkStep_(options.biasDrift ? spec.simulation.accelRandomWalk / std::sqrt(spec.sampleRate) : 0.0),
      gyroNoise_(options.seed, RandomStream::GyroNoise),
      accelNoise_(options.seed, RandomStream::AccelNoise),
      gyroDriftNoise_(options.seed, RandomStream::GyroBiasDrift),
      accelDriftNoise_(options.seed, RandomStream::AccelBiasDrift),
      closureNoise_(options.seed, RandomStream::TurnClosure),
      gyroWalkNoise_(options.seed, RandomStream::GyroBiasWalk),
      accelWalkNoise_(options.seed, RandomStream::AccelBiasWalk) {
  NormalStream warmUp(options.seed, RandomStream::WarmUp);
  warmUp_ = warmUp.draw3(spec.simulation.warmUpDrift);
}

ImuSimulator::Drift ImuSimulator::makeDrift(double sigma, double correlationTime, double dt,
                                            bool enabled) {
  Drift d;
  if (!enabled || sigma <= 0.0) return d;
  d.decay = std::exp(-dt / correlationTime);
  d.drive = sigma * std::sqrt(1.0 - d.decay * d.decay);
  return d;
}

void ImuSimulator::step(Drift& drift, NormalStream& stream) {
  if (drift.drive <= 0.0) return;
  drift.value = drift.decay * drift.value + stream.draw3(drift.drive);
}

Eigen::Vector3d ImuSimulator::quantize(const Eigen::Vector3d& v, double lsb, double range) {
  Eigen::Vector3d out = v;
  if (lsb > 0.0) out = (v / lsb).array().round() * lsb;
  if (range > 0.0) out = out.cwiseMax(-range).cwiseMin(range);
  return out;
}

bool ImuSimulator::next(ImuSample& sample) {
  if (index_ >= count_) return false;
  const ImuSample ideal = idealImuSample(trajectory_, static_cast<double>(index_) / rate_);
  sample.t = ideal.t;
  Eigen::Vector3d closure = Eigen::Vector3d::Zero();  // rate noise of density k^2 e / g
  if (turnClosure_ > 0.0)
    closure = closureNoise_.draw3(
        std::sqrt(turnClosureVariance(turnClosure_, excessForce(ideal.accel, gravity_, 0.0), gravity_, rate_)));
  const Eigen::Vector3d warmUp = warmUp_ * std::exp(-ideal.t / warmUpTime_);
  sample.gyro = quantize(truth_.applyGyro(ideal.gyro, ideal.accel) + gyroDrift_.value + gyroWalk_ + warmUp +
                             closure + gyroNoise_.draw3(gyroSigma_),
                         gyroLsb_, gyroRange_);
  sample.accel = quantize(
      truth_.applyAccel(ideal.accel) + accelDrift_.value + accelWalk_ + accelNoise_.draw3(accelSigma_), accelLsb_,
      accelRange_);
  step(gyroDrift_, gyroDriftNoise_);
  step(accelDrift_, accelDriftNoise_);
  if (gyroWalkStep_ > 0.0) gyroWalk_ += gyroWalkNoise_.draw3(gyroWalkStep_);
  if (accelWalkStep_ > 0.0) accelWalk_ += accelWalkNoise_.draw3(accelWalkStep_);
  ++index_;
  return true;
}

std::vector<ImuSample> ImuSimulator::remaining() {
  std::vector<ImuSample> samples;
  samples.reserve(count_ - index_);
  ImuSample s;
  while (next(s)) samples.push_back(s);
  return samples;
}

}  // namespace imucal
