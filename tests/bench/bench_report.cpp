// The PDF report of the default session (paper Table 1, its greedy plan, seed 1, with
// the truth and the noise page of its first still period): its size and how long writing it takes (issue 16: at most 0.6 MB, 0.3 s),
// beside one filter pass over the same log in the same run, so that the ratio holds on
// a busy machine. One JSON object per line.
#include <chrono>
#include <cstdio>

#include <QApplication>
#include <QFileInfo>
#include <QTemporaryDir>

#include "imucal/calibration/first_still_noise.h"
#include "imucal/calibration/unit_calibration.h"
#include "imucal/plan/path_planner.h"
#include "imucal/sim/imu_simulator.h"
#include "report/report_writer.h"

using namespace imucal;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  const SensorSpec spec = SensorSpec::defaults();
  const Plan plan = planPath(spec);
  const ErrorTerms truth = drawTrueErrors(spec, 1);
  SimulationOptions options;
  options.seed = 1;
  const std::vector<ImuSample> samples =
      ImuSimulator(buildTrajectory(plan.sequence, spec, 1), spec, truth, options).remaining();
  const UnitCalibration calibration = calibrateUnit(samples, spec);

  report::ReportInput input;
  input.spec = spec;
  input.plan = plan;
  input.run = calibration.run;
  input.stages = stagesOf(calibration);
  input.truth = truth.toVector();
  input.date = QDateTime::currentDateTime();
  const StillPeriodNoise noise = firstStillNoise(samples, spec);  // the noise page, as the session's report has it
  input.noise = noise.report;
  input.noiseOf.stillPeriod = std::make_pair(noise.still.startTime, noise.still.endTime);

  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("report.pdf"));
  double best = 1e9;
  int pages = 0;
  for (int i = 0; i < 3; ++i) {  // best of three: the machine is shared
    const auto t0 = Clock::now();
    pages = report::writeReportPdf(input, path);
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  const auto t0 = Clock::now();
  calibrateLog(samples, spec);
  const double pass = std::chrono::duration<double>(Clock::now() - t0).count();
  const double megabytes = static_cast<double>(QFileInfo(path).size()) / 1e6;
  std::printf("{\"benchmark\": \"report_default_session\", \"pages\": %d, \"seconds\": %.4f, \"goal_seconds\": 0.3, "
              "\"megabytes\": %.3f, \"goal_megabytes\": 0.6}\n",
              pages, best, megabytes);
  std::printf("{\"benchmark\": \"filter_pass_default_session\", \"samples\": %zu, \"seconds\": %.4f}\n",
              samples.size(), pass);
  std::printf("{\"ratio\": \"report / filter pass\", \"value\": %.2f}\n", best / pass);
  return 0;
}
