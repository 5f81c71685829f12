#include "workbench/noise_panel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "imucal/model/units.h"

namespace imucal::workbench {

namespace {

/// Below QwtPlot's own hint (axes, titles and legend at full size), which would widen
/// the window past a 1366-pixel screen.
const QSize kPlotMinimum(220, 200);

}  // namespace

NoisePanel::NoisePanel(QWidget* parent)
    : QWidget(parent), gyro_(new widgets::AllanPlot(0)), accel_(new widgets::AllanPlot(1)), summary_(new QLabel) {
  auto* column = new QVBoxLayout(this);
  summary_->setWordWrap(true);
  column->addWidget(summary_);
  auto* plots = new QHBoxLayout;
  for (widgets::AllanPlot* plot : {gyro_, accel_}) {
    plot->setMinimumSize(kPlotMinimum);  // the pane narrows with the window, as the estimates do
    plots->addWidget(plot);
  }
  column->addLayout(plots, 1);
  clear();
}

void NoisePanel::showStill(const StillPeriodNoise& noise, const SensorSpec& spec) {
  const NoiseReport& report = noise.report;
  gyro_->setReport(report);
  accel_->setReport(report);
  summary_->setText(tr("The first still period, %1-%2 s (%3 samples): ARW %4 deg/\u221Ah (the spec's %5), VRW %6 "
                       "\u00B5g/\u221AHz (the spec's %7), RMS over the axes at 1 s. Dashed: the lines the figures are "
                       "read from; dotted: upper bounds (imucal noise, README).")
                        .arg(noise.still.startTime, 0, 'f', 2)
                        .arg(noise.still.endTime, 0, 'f', 2)
                        .arg(report.samples)
                        .arg(report.whiteRms(0) / units::kDegPerSqrtHour, 0, 'g', 3)
                        .arg(spec.gyro.arw / units::kDegPerSqrtHour, 0, 'g', 3)
                        .arg(report.whiteRms(1) / units::kMicroGPerSqrtHz, 0, 'g', 3)
                        .arg(spec.accel.vrw / units::kMicroGPerSqrtHz, 0, 'g', 3));
}

void NoisePanel::clear() {
  gyro_->setReport(NoiseReport{});
  accel_->setReport(NoiseReport{});
  summary_->setText(tr("The noise of the first still period shows here once a session has a result."));
}

QString NoisePanel::summary() const { return summary_->text(); }

}  // namespace imucal::workbench
