#pragma once
// The built-in simulated IMU (DESIGN.md section 10), the default source: a unit with
// true error terms drawn from the spec's prior that lies still until the session asks
// for a turn, then makes exactly that turn (at the spec's rate, nominal profile) and
// lies still again. Samples come in real time or `speed` times faster, in batches on a
// 20 ms timer; speed 0 means as fast as the batches go.
//
// The motion is built piece by piece, each piece a Trajectory from the attitude where
// the last one ended, sampled by its own ImuSimulator (seeded from the source's seed
// and the index of the piece's first sample) at the source's running sample times. A
// turn starts at the sample after the one the session asked at; the samples already
// made past it are void and made again, as the turn. So the log depends on the seed
// and the plan only, not on the speed or where the batches end.

#include <QTimer>
#include <memory>
#include <optional>
#include <utility>

#include "imucal/model/error_model.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/model/sensor_spec.h"
#include "imucal/sim/trajectory.h"
#include "workbench/data_source.h"
#include "workbench/sample_pacer.h"

namespace imucal::workbench {

class SimulatedSource : public DataSource {
  Q_OBJECT

 public:
  SimulatedSource(const SensorSpec& spec, std::uint64_t seed, double speed, QObject* parent = nullptr);
  ~SimulatedSource() override;

  void start() override;
  void stop() override;
  void requestTurn(const Turn& turn, double afterTime) override;
  bool makesRequestedTurns() const override { return true; }
  QString description() const override;

  /// The true error terms of the simulated unit.
  const ErrorTerms& truth() const { return truth_; }
  /// An operator's slip, for tests and demonstrations: the turn asked for `request`-th
  /// (0-based) is made about `axis` instead.
  void makeWrongTurn(int request, const SignedAxis& axis) { wrongTurn_ = {request, axis}; }

 private:
  void tick();
  /// Starts a new piece at sample index_ from attitude `from`: the turn, or (none) a
  /// still period.
  void startPiece(const Quaternion& from, const std::optional<Turn>& turn);
  ImuSample nextSample();

  SensorSpec spec_;
  std::uint64_t seed_;
  double speed_;
  ErrorTerms truth_;
  SamplePacer pacer_;
  QTimer timer_;
  long long index_ = 0;         ///< index of the next sample
  Quaternion attitude_;         ///< where the current piece started
  long long pieceStart_ = 0;    ///< index of its first sample
  long long pieceLength_ = 0;   ///< its samples
  std::unique_ptr<Trajectory> trajectory_;
  std::unique_ptr<ImuSimulator> simulator_;
  int requests_ = 0;  ///< turns asked for so far
  std::optional<std::pair<int, SignedAxis>> wrongTurn_;
};

}  // namespace imucal::workbench
