#pragma once
// Replay of recorded samples (a log file or a saved session's imu.csv) in real time,
// `speed` times faster, or (speed 0) as fast as the batches go; ended() after the last.

#include <QTimer>

#include "workbench/data_source.h"
#include "workbench/sample_pacer.h"

namespace imucal::workbench {

class ReplaySource : public DataSource {
  Q_OBJECT

 public:
  ReplaySource(SampleBatch samples, double sampleRate, double speed, QString name,
               QObject* parent = nullptr);

  void start() override;
  void stop() override;
  bool isLive() const override { return false; }
  QString description() const override;

 private:
  void tick();

  SampleBatch samples_;
  QString name_;
  std::size_t next_ = 0;
  SamplePacer pacer_;
  QTimer timer_;
};

}  // namespace imucal::workbench
