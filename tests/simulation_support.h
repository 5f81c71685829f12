#pragma once
// Shared by the tests that simulate a session: a preset, and the simulated IMU along a
// path with given true errors.

#include <QtGlobal>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <string>
#include <vector>

#include "imucal/model/chi_square.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/sim/trajectory.h"

namespace imucal::testing {

/// A preset of resources/presets by file name.
inline SensorSpec presetSpec(const std::string& file) {
  return io::readSensorSpec(IMUCAL_SOURCE_DIR "/resources/presets/" + file);
}

/// The IMU along `path` (hand motion from the spec), every random stream from `seed`;
/// `noise` false: no white noise, drift or quantization.
inline std::vector<ImuSample> simulateSession(const SensorSpec& spec, const RotationSequence& path,
                                              const ErrorTerms& truth, std::uint64_t seed, bool noise = true) {
  SimulationOptions options;
  options.seed = seed;
  options.whiteNoise = options.biasDrift = options.quantization = noise;
  return ImuSimulator(buildTrajectory(path, spec, seed), spec, truth, options).remaining();
}

/// Errors in sigmas over Monte Carlo runs of a model of `terms` terms: the NEES sum, its
/// 95 % band, the count of |z| > 3 in all and per term, and each term's mean z^2 (1 for a
/// consistent estimator; over 20 runs its 95 % range is [0.48, 1.71]), which says which
/// terms make a mean NEES outside its band.
class NeesTally {
 public:
  explicit NeesTally(int terms) : terms_(terms) {}
  void add(const TermVector& z, int seed) {
    ++runs_;
    sum_ += z.head(terms_).squaredNorm();
    sumSquaresPerTerm_.head(terms_) += z.head(terms_).cwiseAbs2();
    for (int i = 0; i < terms_; ++i)
      if (std::abs(z(i)) > 3.0) {
        ++beyond_;
        ++beyondPerTerm_(i);
        qInfo("seed %d: %s %.2f sigma", seed, kTermNames[i].data(), z(i));
      }
  }
  double mean() const { return sum_ / runs_; }
  double low() const { return chiSquareQuantile(double(terms_) * runs_, -kNormal975) / runs_; }
  double high() const { return chiSquareQuantile(double(terms_) * runs_, kNormal975) / runs_; }
  int beyond() const { return beyond_; }
  int mostBeyondForOneTerm() const { return beyondPerTerm_.maxCoeff(); }
  void print() const {
    qInfo("mean NEES %.2f, 95 %% band [%.2f, %.2f]; %d of %d term-seeds beyond 3 sigma", mean(), low(), high(),
          beyond_, terms_ * runs_);
    std::string perTerm;
    for (int i = 0; i < terms_; ++i) {
      char text[32];
      std::snprintf(text, sizeof text, " %s %.2f", kTermNames[i].data(), sumSquaresPerTerm_(i) / runs_);
      perTerm += text;
    }
    qInfo("mean z^2 per term:%s", perTerm.c_str());
  }

 private:
  int terms_;
  int runs_ = 0;
  double sum_ = 0.0;
  int beyond_ = 0;
  Eigen::Matrix<double, kTermCount, 1> sumSquaresPerTerm_ = Eigen::Matrix<double, kTermCount, 1>::Zero();
  Eigen::Matrix<int, kTermCount, 1> beyondPerTerm_ = Eigen::Matrix<int, kTermCount, 1>::Zero();
};

/// The samples compensated with `terms`: what `imucal apply` writes.
inline std::vector<ImuSample> compensated(std::vector<ImuSample> samples, const ErrorTerms& terms) {
  const SampleCompensation compensate(terms);
  for (ImuSample& s : samples) s = compensate(s);
  return samples;
}

}  // namespace imucal::testing
