#include "workbench/simulated_source.h"

#include <cmath>

#include "imucal/model/units.h"

namespace imucal::workbench {

namespace {
constexpr double kStillPiece = 10.0;  ///< a still piece's length (s); another follows
}  // namespace

SimulatedSource::SimulatedSource(const SensorSpec& spec, std::uint64_t seed, double speed, QObject* parent)
    : DataSource(parent),
      spec_(spec),
      seed_(seed),
      speed_(speed),
      truth_(drawTrueErrors(spec, seed)),
      pacer_(spec.sampleRate, speed),
      attitude_(levelAttitude(spec.site.heading)) {
  timer_.setInterval(SamplePacer::kTickMs);
  connect(&timer_, &QTimer::timeout, this, &SimulatedSource::tick);
}

SimulatedSource::~SimulatedSource() = default;

void SimulatedSource::start() {
  if (!trajectory_) startPiece(attitude_, std::nullopt);
  pacer_.start();
  timer_.start();
}

void SimulatedSource::stop() { timer_.stop(); }

void SimulatedSource::requestTurn(const Turn& turn, double afterTime) {
  const long long next = std::llround(afterTime * spec_.sampleRate) + 1;
  if (next > index_) return;  // not a sample this source made
  // The unit is still at the request: it lies where the piece holding that sample put it.
  const Quaternion at = next > pieceStart_
                            ? trajectory_->at(static_cast<double>(next - 1 - pieceStart_) / spec_.sampleRate).q_nb
                            : attitude_;
  counters_.samples -= index_ - next;
  index_ = next;
  Turn made = turn;
  if (wrongTurn_ && wrongTurn_->first == requests_) made.axis = wrongTurn_->second;
  ++requests_;
  startPiece(at, made);
}

QString SimulatedSource::description() const {
  if (speed_ <= 0.0) return tr("simulated IMU, as fast as possible");
  return tr("simulated IMU, %1× real time").arg(speed_);
}

void SimulatedSource::startPiece(const Quaternion& from, const std::optional<Turn>& turn) {
  attitude_ = from;
  trajectory_ = std::make_unique<Trajectory>(siteOf(spec_), attitude_, spec_.handMotion.leverArm);
  double length = kStillPiece;
  if (turn) {
    length = turn->duration();
    trajectory_->addTurn(turn->axis.vector(), turn->angle, length, nominalTurnProfile(length));
  } else {
    trajectory_->addStill(length);
  }
  SimulationOptions options;
  options.seed = seed_ * 1000003u + static_cast<std::uint64_t>(index_);
  simulator_ = std::make_unique<ImuSimulator>(*trajectory_, spec_, truth_, options);
  pieceStart_ = index_;
  pieceLength_ = static_cast<long long>(std::ceil(length * spec_.sampleRate - 1e-9));
}

ImuSample SimulatedSource::nextSample() {
  if (index_ - pieceStart_ >= pieceLength_) startPiece(trajectory_->endAttitude(), std::nullopt);
  ImuSample sample;
  simulator_->next(sample);
  sample.t = static_cast<double>(index_) / spec_.sampleRate;
  ++index_;
  return sample;
}

void SimulatedSource::tick() {
  const std::size_t count = pacer_.due();
  SampleBatch batch;
  batch.reserve(count);
  for (std::size_t i = 0; i < count; ++i) batch.push_back(nextSample());
  deliver(batch);
}

}  // namespace imucal::workbench
