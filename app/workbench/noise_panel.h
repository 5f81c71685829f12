#pragma once
// The Noise tab: the Allan deviation of the first still period of the session's log
// (where the filter starts and the model check reads the noise), gyro and
// accelerometer (widgets/allan_plot.h), and the figures beside the spec's.

#include <QWidget>

#include "imucal/model/sensor_spec.h"
#include "imucal/signal/noise_figures.h"
#include "imucal/widgets/allan_plot.h"

class QLabel;

namespace imucal::workbench {

class NoisePanel : public QWidget {
  Q_OBJECT

 public:
  explicit NoisePanel(QWidget* parent = nullptr);

  /// The noise of samples [first, end) of `samples`, the still from `from` to `to` (s).
  void showStill(const std::vector<ImuSample>& samples, std::size_t first, std::size_t end, double from, double to,
                 const SensorSpec& spec);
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
