// Pictures of the spec panel (Table 1 preset), the plan table (the greedy plan of the
// Table 1 preset with the classic 19-position path as baseline) and the comparison table
// (simulated estimates), written to the build folder for people to look at. The test
// checks that each picture was written and is not blank.
#include <QDir>
#include <QImage>
#include <QLineEdit>
#include <QTableView>
#include <QtTest>
#include <random>

#include "imucal/discrete/comparison.h"
#include "imucal/filter/covariance_analysis.h"
#include "imucal/plan/path_planner.h"
#include "imucal/widgets/comparison_table_model.h"
#include "imucal/widgets/plan_table_model.h"
#include "imucal/widgets/presets.h"
#include "imucal/widgets/spec_panel.h"
#include "imucal/widgets/table_view.h"

using namespace imucal;
using namespace imucal::widgets;

namespace {

SensorSpec table1Preset() {
  for (const Preset& preset : builtInPresets())
    if (preset.resourcePath.endsWith(QStringLiteral("mems-paper-table1.json"))) return preset.spec;
  qFatal("no Table 1 preset");
}

/// Fraction of pixels that differ from the top-left one.
double inkFraction(const QImage& image) {
  const QRgb background = image.pixel(0, 0);
  qint64 ink = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (image.pixel(x, y) != background) ++ink;
  return double(ink) / (double(image.width()) * image.height());
}

/// The comparison of a simulated session: truth drawn from the prior with random signs,
/// the system-level result near it with sigmas that plans of the paper reach, the
/// discrete one with larger sigmas and, for dKg_zz, an offset beyond 3 sigma.
std::vector<ComparisonRow> simulatedComparison(const SensorSpec& spec) {
  std::mt19937 random(7);
  std::normal_distribution<double> normal;
  const TermVector prior = spec.termPriorSigma();
  TermVector truth;
  for (int i = 0; i < kBaseTermCount; ++i) truth(i) = prior(i) * normal(random);
  TermEstimates system, discrete;
  system.sigma = prior * 0.03;
  discrete.sigma = prior * 0.05;
  for (int i = 0; i < kBaseTermCount; ++i) {
    system.value(i) = truth(i) + (*system.sigma)(i) * normal(random);
    discrete.value(i) = truth(i) + (*discrete.sigma)(i) * normal(random);
  }
  discrete.value(14) += 6.0 * (*discrete.sigma)(14);
  return compareCalibrations(system, discrete, truth);
}

}  // namespace

class TestScreenshotsTables : public QObject {
  Q_OBJECT

 private:
  QDir folder_;

  /// A table as it would be printed: all of it, no cell current.
  void showTable(QTableView& view) {
    view.setFocusPolicy(Qt::NoFocus);
    fitTableToContents(view);
  }

  void saveAndCheck(QWidget& widget, const QString& name) {
    widget.show();
    QVERIFY(QTest::qWaitForWindowExposed(&widget));
    const QString path = folder_.filePath(name);
    QVERIFY(widget.grab().save(path));
    const QImage image(path);
    QVERIFY2(!image.isNull(), qPrintable(path));
    QCOMPARE(image.size(), widget.size() * widget.devicePixelRatioF());
    const double ink = inkFraction(image);
    QVERIFY2(ink > 0.02, qPrintable(QStringLiteral("%1 is blank (%2 ink)").arg(path).arg(ink)));
    qInfo("%s", qPrintable(path));
  }

 private slots:
  void initTestCase() {
    QLocale::setDefault(QLocale::c());
    QVERIFY(QDir().mkpath(QStringLiteral(IMUCAL_SCREENSHOT_DIR)));
    folder_ = QDir(QStringLiteral(IMUCAL_SCREENSHOT_DIR));
  }

  void specPanel() {
    SpecPanel panel;
    panel.setSpec(table1Preset());
    panel.resize(panel.sizeHint());
    saveAndCheck(panel, QStringLiteral("spec_panel.png"));
  }

  void specPanelWithProblems() {
    SpecPanel panel;
    panel.setSpec(table1Preset());
    panel.resize(panel.sizeHint());
    panel.show();
    for (const auto& [name, typed] : {std::pair{"gyro.arw_deg_sqrt_h", "-0.25"},
                                      std::pair{"site.latitude_deg", "95"}}) {
      auto* edit = panel.findChild<QLineEdit*>(QString::fromLatin1(name));
      QVERIFY(edit);
      edit->setText(QString::fromLatin1(typed));
      emit edit->editingFinished();
    }
    QCOMPARE(panel.problems().size(), 2);
    panel.resize(panel.sizeHint());
    saveAndCheck(panel, QStringLiteral("spec_panel_problems.png"));
  }

  void planTable() {
    const SensorSpec spec = table1Preset();
    PlanTableModel model;
    model.setPlan(planPath(spec));
    model.setBaseline(QStringLiteral("classic-19-position"),
                      analyzePath(namedPath("classic-19-position", spec), spec));
    QTableView view;
    setUpReadOnlyTable(view);
    view.setModel(&model);
    showTable(view);
    saveAndCheck(view, QStringLiteral("plan_table.png"));
  }

  void comparisonTable() {
    ComparisonTableModel model;
    model.setRows(simulatedComparison(table1Preset()));
    QTableView view;
    setUpReadOnlyTable(view);
    view.setModel(&model);
    showTable(view);
    saveAndCheck(view, QStringLiteral("comparison_table.png"));
  }
};

QTEST_MAIN(TestScreenshotsTables)
#include "test_screenshots_tables.moc"
