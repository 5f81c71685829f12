#pragma once
// The IMU simulator: ideal rates and specific force along a trajectory, the 21 error
// terms of error_model.h (30 with G), white noise from ARW and VRW (sigma = ARW /
// sqrt(dt), times the spec's simulation.noise_factor), optional first-order Gauss-Markov
// bias drift, quantization and range clipping; and what a hand session does beyond the
// model where the spec says (SimulationSpec): turn closure, rate noise of density
// k^2 e / g while the unit turns (turn_closure.h, from the true specific force), and a
// warm-up, a gyro bias change d exp(-t / tau) with d drawn per axis; and a random walk
// of each bias (simulation.gyro_random_walk_deg_h_sqrt_h, accel_random_walk_ug_sqrt_s),
// a step of K sqrt(dt) per sample. Every random stream is seeded explicitly
// (random_streams.h).

#include <cstdint>
#include <vector>

#include "imucal/model/error_model.h"
#include "imucal/model/imu_sample.h"
#include "imucal/model/random_streams.h"
#include "imucal/model/sensor_spec.h"
#include "imucal/sim/trajectory.h"

namespace imucal {

struct SimulationOptions {
  std::uint64_t seed = 1;
  bool whiteNoise = true;    ///< ARW and VRW of the spec
  bool biasDrift = true;     ///< Gauss-Markov drift where the spec has a bias instability
  bool quantization = true;  ///< rounding and clipping where the spec has them
};

/// True error terms drawn from the spec's prior, N(0, sigma^2) each (random signs); G
/// from the simulated g-sensitivity (SensorSpec::simulatedGSensitivity).
ErrorTerms drawTrueErrors(const SensorSpec& spec, std::uint64_t seed);

/// Error-free IMU output at time t: w_ib^b = w_nb^b + C_n^b (w_ie^n + w_en^n) and
/// f^b = C_n^b (a^n + (2 w_ie^n + w_en^n) x v^n - g^n), at the sensor's position.
ImuSample idealImuSample(const Trajectory& trajectory, double t);
/// The same for a motion state already evaluated at t.
ImuSample idealImuSample(const Trajectory& trajectory, const MotionState& motion, double t);

class ImuSimulator {
 public:
  ImuSimulator(const Trajectory& trajectory, const SensorSpec& spec, const ErrorTerms& truth,
               const SimulationOptions& options);

  /// Samples at t_k = k / rate for k = 0 .. count-1, covering the whole trajectory.
  std::size_t sampleCount() const { return count_; }
  double sampleRate() const { return rate_; }

  /// The next measured sample; false once all were produced.
  bool next(ImuSample& sample);
  /// All remaining samples.
  std::vector<ImuSample> remaining();

 private:
  /// Gauss-Markov step: b <- a b + sigma sqrt(1 - a^2) n, a = exp(-dt / tau).
  struct Drift {
    double decay = 0.0;
    double drive = 0.0;
    Eigen::Vector3d value = Eigen::Vector3d::Zero();
  };
  static Drift makeDrift(double sigma, double correlationTime, double dt, bool enabled);
  static void step(Drift& drift, NormalStream& stream);
  static Eigen::Vector3d quantize(const Eigen::Vector3d& v, double lsb, double range);

  const Trajectory& trajectory_;
  ErrorTerms truth_;
  SimulationOptions options_;
  double rate_;
  std::size_t count_;
  std::size_t index_ = 0;
  double gyroSigma_, accelSigma_;
  double turnClosure_;  ///< k (rad per sqrt(g s)), 0: none
  double gravity_;
  Eigen::Vector3d warmUp_ = Eigen::Vector3d::Zero();  ///< d (rad/s)
  double warmUpTime_;
  double gyroLsb_, accelLsb_, gyroRange_, accelRange_;
  Drift gyroDrift_, accelDrift_;
  /// The random walk of each bias: its value and its step's sigma K sqrt(dt).
  Eigen::Vector3d gyroWalk_ = Eigen::Vector3d::Zero(), accelWalk_ = Eigen::Vector3d::Zero();
  double gyroWalkStep_, accelWalkStep_;
  NormalStream gyroNoise_, accelNoise_, gyroDriftNoise_, accelDriftNoise_, closureNoise_, gyroWalkNoise_,
      accelWalkNoise_;
};

}  // namespace imucal
