#pragma once
// The Noise tab: the Allan deviation of the first still period of the session's log
// (where the filter starts and the model check reads the noise), gyro and
// accelerometer (widgets/allan_plot.h), and the figures beside the spec's.

#include <QWidget>

#include "imucal/calibration/first_still_noise.h"
#include "imucal/model/sensor_spec.h"
#include "imucal/widgets/allan_plot.h"

class QLabel;

namespace imucal::workbench {

class NoisePanel : public QWidget {
  Q_OBJECT

 public:
  explicit NoisePanel(QWidget* parent = nullptr);

  /// The noise of the session's first still period, beside `spec`'s.
  void showStill(const StillPeriodNoise& noise, const SensorSpec& spec);
  void clear();

  const widgets::AllanPlot& plot(int sensor) const { return sensor == 0 ? *gyro_ : *accel_; }
  /// The line above the plots: which still, the white figures beside the spec's.
  QString summary() const;

 private:
  widgets::AllanPlot* gyro_;
  widgets::AllanPlot* accel_;
  QLabel* summary_;
};

}  // namespace imucal::workbench
