// imucal report --spec S.json --plan P.json --result R.json [--discrete D.json]
//               [--multipos M.json] [--truth T.json] [--noise N.json] --out REPORT.pdf
#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <cstdio>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "imucal/io/calibration_result_reader.h"
#include "imucal/io/input_error.h"
#include "imucal/io/plan_steps_reader.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/io/terms_json.h"
#include "imucal/io/noise_json.h"
#include "report/discrete_input.h"
#include "report/report_writer.h"

namespace imucal::cli {

std::unique_ptr<QCoreApplication> reportApplication(int& argc, char* argv[]) {
  // Fonts and the plots need a GUI application; without a display, draw off screen.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY") &&
      qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  return std::make_unique<QApplication>(argc, argv);
}

int runReport(const QStringList& arguments) {
  return runGuarded("report", [&]() {
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("spec"), QStringLiteral("Sensor spec (JSON)."), QStringLiteral("S.json")});
    parser.addOption({QStringLiteral("plan"), QStringLiteral("The plan that was followed ('imucal plan')."),
                      QStringLiteral("P.json")});
    parser.addOption({QStringLiteral("result"), QStringLiteral("The result ('imucal calibrate')."),
                      QStringLiteral("R.json")});
    parser.addOption({QStringLiteral("discrete"),
                      QStringLiteral("A six-position result ('imucal sixpos'): adds the comparison (Table 5)."),
                      QStringLiteral("D.json")});
    parser.addOption({QStringLiteral("multipos"),
                      QStringLiteral("A multi-position result ('imucal multipos'): a third column in the comparison."),
                      QStringLiteral("M.json")});
    parser.addOption({QStringLiteral("truth"),
                      QStringLiteral("A truth file from 'imucal simulate': adds the truth and the errors."),
                      QStringLiteral("T.json")});
    parser.addOption({QStringLiteral("noise"),
                      QStringLiteral("A noise file ('imucal noise'): adds the noise page (the Allan deviation)."),
                      QStringLiteral("N.json")});
    parser.addOption({QStringLiteral("out"), QStringLiteral("The report to write (PDF)."), QStringLiteral("REPORT.pdf")});
    if (!parseCommandLine(parser, arguments, QStringLiteral("imucal report"),
                          QStringLiteral("Writes the calibration report as a PDF: verdict, spec, plan with a cube "
                                         "picture per step, result table, convergence plots, comparison, "
                                         "assumptions and warnings.")))
      return int(kDone);
    const std::string specPath = requiredValue(parser, QStringLiteral("spec"));
    const std::string planPath = requiredValue(parser, QStringLiteral("plan"));
    const std::string resultPath = requiredValue(parser, QStringLiteral("result"));
    const std::string outPath = outputPath(parser, QStringLiteral("out"));

    report::ReportInput input;
    input.spec = io::readSensorSpec(specPath);
    const io::PlanFile plan = io::readPlanSteps(planPath, input.spec);
    input.plan = plan.plan;
    input.planPredicted = plan.predicted;
    const io::CalibrationResultFile result = io::readCalibrationResult(resultPath);
    input.run = result.run;
    input.stages = result.stages;
    if (parser.isSet(QStringLiteral("discrete"))) {
      input.discrete = report::readDiscreteInput(parser.value(QStringLiteral("discrete")).toStdString());
      input.discreteSource = parser.value(QStringLiteral("discrete"));
    }
    if (parser.isSet(QStringLiteral("multipos"))) {
      input.multiPosition = report::readDiscreteInput(parser.value(QStringLiteral("multipos")).toStdString());
      input.multiPositionSource = parser.value(QStringLiteral("multipos"));
    }
    if (parser.isSet(QStringLiteral("noise"))) {
      io::NoiseFile noise = io::readNoiseFile(parser.value(QStringLiteral("noise")).toStdString());
      input.noise = std::move(noise.report);
      input.noiseOf = std::move(noise.source);
      input.noiseSource = parser.value(QStringLiteral("noise"));
    }
    input.truth = truthOption(parser);
    input.date = QFileInfo(QString::fromStdString(resultPath)).lastModified();  // when it was calibrated
    input.specSource = QString::fromStdString(specPath);
    input.planSource = QString::fromStdString(planPath);
    input.resultSource = QString::fromStdString(resultPath);
    input.logSource = QString::fromStdString(result.logPath);

    const int pages = report::writeReportPdf(input, QString::fromStdString(outPath));
    std::printf("imucal report: %d pages -> %s\n", pages, outPath.c_str());
    return int(kDone);
  });
}

}  // namespace imucal::cli
