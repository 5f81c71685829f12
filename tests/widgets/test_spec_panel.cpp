// The sensor spec panel: presets, edits through the editors, what it rejects and how it
// says so, and spec files loaded, edited and saved.
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "../test_support.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/model/units.h"
#include "imucal/widgets/spec_panel.h"
#include "imucal/widgets/spec_problem_texts.h"

using namespace imucal;
using imucal::widgets::SpecPanel;

namespace {

QString presetPath(const char* name) {
  return QStringLiteral(IMUCAL_SOURCE_DIR "/resources/presets/") + QString::fromLatin1(name);
}

SensorSpec table1() { return io::readSensorSpec(presetPath("mems-paper-table1.json").toStdString()); }
SensorSpec table3() { return io::readSensorSpec(presetPath("mems-paper-table3.json").toStdString()); }

QByteArray fileBytes(const std::string& path) {
  QFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::ReadOnly)) return {};
  return file.readAll();
}

/// Types `text` over the editor's contents and presses Return, as a user would.
void typeInto(QLineEdit* edit, const QString& text) {
  edit->setFocus();
  edit->selectAll();
  QTest::keyClick(edit, Qt::Key_Delete);  // an empty text clears the field
  QTest::keyClicks(edit, text);
  QTest::keyClick(edit, Qt::Key_Return);
}

bool marked(const QLineEdit* edit) { return edit->property("specProblem").toBool(); }

/// `widget`'s rectangle in the coordinates of `panel`.
QRect rectIn(const QWidget* panel, const QWidget* widget) {
  return QRect(widget->mapTo(panel, QPoint(0, 0)), widget->size());
}

}  // namespace

class TestSpecPanel : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<SpecPanel> panel_;

  QLineEdit* editor(const QString& name) const {
    auto* edit = panel_->findChild<QLineEdit*>(name);
    if (!edit) qFatal("no editor %s", qPrintable(name));
    return edit;
  }
  /// The label under an editor that says what is wrong with it.
  QLabel* problemLabel(const QLineEdit* edit) const {
    auto* label = panel_->findChild<QLabel*>(edit->objectName() + QStringLiteral(":problem"));
    if (!label) qFatal("no problem label of %s", qPrintable(edit->objectName()));
    return label;
  }
  QLabel* summary() const { return panel_->findChild<QLabel*>(QStringLiteral("problemSummary")); }
  /// The problem labels shown now, by their editor's name.
  QStringList shownProblemLabels() const {
    QStringList shown;
    for (const QLineEdit* edit : panel_->findChildren<QLineEdit*>())
      if (edit->objectName() != QStringLiteral("name") && problemLabel(edit)->isVisible()) shown << edit->objectName();
    return shown;
  }

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale::c()); }

  void init() {
    panel_ = std::make_unique<SpecPanel>();
    panel_->show();
    QVERIFY(QTest::qWaitForWindowExposed(panel_.get()));
  }
  void cleanup() { panel_.reset(); }

  void startsWithTheFirstPresetAndOffersTheOthers() {
    QCOMPARE(io::sensorSpecToJson(panel_->spec()), io::sensorSpecToJson(table1()));
    const auto* presets = panel_->findChild<QComboBox*>();
    QVERIFY(presets);
    QCOMPARE(presets->count(), 4);  // the default first, then by file name
    QCOMPARE(presets->itemText(1), QStringLiteral("Consumer MEMS held by hand (a realistic simulated session)"));
    QCOMPARE(presets->itemText(2), QStringLiteral("Consumer MEMS read with datasheet factors (raw errors)"));
    QCOMPARE(presets->itemText(3), QStringLiteral("MEMS hand calibration (paper Table 3)"));
    QVERIFY(panel_->problems().isEmpty());
  }

  void showsValuesInDisplayUnits() {
    QCOMPARE(editor(QStringLiteral("gyro.bias_deg_h"))->text(), QStringLiteral("20"));
    QCOMPARE(editor(QStringLiteral("gyro.arw_deg_sqrt_h"))->text(), QStringLiteral("0.25"));
    QCOMPARE(editor(QStringLiteral("accel.vrw_ug_sqrt_hz"))->text(), QStringLiteral("100"));
    QCOMPARE(editor(QStringLiteral("site.latitude_deg"))->text(), QStringLiteral("40"));
    QCOMPARE(editor(QStringLiteral("filter.attitude_sigma_arcmin[2]"))->text(), QStringLiteral("5"));
    QCOMPARE(editor(QStringLiteral("plan.max_rotations"))->text(), QStringLiteral("50"));
  }

  void rejectsBadInput_data() {
    QTest::addColumn<QString>("editorName");
    QTest::addColumn<QString>("typed");
    QTest::addColumn<QString>("label");
    QTest::addColumn<QString>("reason");
    QTest::addColumn<QString>("correction");
    QTest::newRow("negative ARW") << "gyro.arw_deg_sqrt_h" << "-0.1" << "Angle random walk"
                                  << "must not be negative" << "0.3";
    QTest::newRow("latitude 95") << "site.latitude_deg" << "95" << "Latitude"
                                 << "must lie between -89.99 and 89.99" << "-33.9";
    QTest::newRow("not a number") << "accel.bias_mg" << "2x" << "Bias" << "is not a number"
                                  << "3";
    QTest::newRow("implausible") << "gyro.bias_deg_h" << "2000000" << "Bias" << "plausible"
                                 << "2000";
    QTest::newRow("fraction of a count") << "plan.max_rotations" << "2.5" << "Maximum rotations"
                                         << "whole number" << "30";
    QTest::newRow("one of three") << "filter.attitude_sigma_arcmin[2]" << "-1"
                                  << "Initial attitude 1σ Up" << "must not be negative" << "60";
    QTest::newRow("turning factor") << "filter.turning_sigma_factor" << "0.5"
                                    << "Factor while turning" << "at least 1" << "10";
  }

  void rejectsBadInput() {
    QFETCH(QString, editorName);
    QFETCH(QString, typed);
    QFETCH(QString, label);
    QFETCH(QString, reason);
    QFETCH(QString, correction);
    const QByteArray before = io::sensorSpecToJson(panel_->spec());
    QSignalSpy changed(panel_.get(), &SpecPanel::specChanged);
    QLineEdit* edit = editor(editorName);

    typeInto(edit, typed);
    QCOMPARE(changed.count(), 0);
    QCOMPARE(io::sensorSpecToJson(panel_->spec()), before);
    QCOMPARE(panel_->problems().size(), 1);
    const QString message = panel_->problems().front();
    const QString key = editorName.section(QLatin1Char('['), 0, 0);
    QVERIFY2(message.contains(key), qPrintable(message));
    QVERIFY2(message.contains(label), qPrintable(message));
    QVERIFY2(message.contains(reason), qPrintable(message));
    QVERIFY(marked(edit));
    for (const QLineEdit* other : panel_->findChildren<QLineEdit*>())
      if (other != edit) QVERIFY2(!marked(other), qPrintable(other->objectName()));
    QCOMPARE(shownProblemLabels(), QStringList{editorName});
    QVERIFY2(problemLabel(edit)->text().contains(reason), qPrintable(problemLabel(edit)->text()));
    QVERIFY2(summary()->text().contains(label), qPrintable(summary()->text()));

    // Putting it right takes the edit, clears the message and the mark.
    typeInto(edit, correction);
    QCOMPARE(changed.count(), 1);
    QVERIFY(panel_->problems().isEmpty());
    QVERIFY(!marked(edit));
    QVERIFY(shownProblemLabels().isEmpty());
  }

  void showsAProblemUnderItsFieldAndSumsItUpAtTheTop() {
    QLineEdit* bias = editor(QStringLiteral("gyro.bias_deg_h"));
    QCOMPARE(summary()->text(), QStringLiteral("The spec is valid."));
    QVERIFY(!problemLabel(bias)->isVisible());

    typeInto(bias, QStringLiteral("20 deg/s"));
    QLabel* reason = problemLabel(bias);
    QVERIFY(reason->isVisible());
    QCOMPARE(reason->text(), QStringLiteral("“20 deg/s” is not a number"));
    // Right under its editor, from its left edge.
    const QRect editRect = rectIn(panel_.get(), bias), reasonRect = rectIn(panel_.get(), reason);
    QVERIFY2(reasonRect.top() >= editRect.bottom() && reasonRect.top() - editRect.bottom() <= 4,
             qPrintable(QStringLiteral("editor ends at %1, its problem starts at %2").arg(editRect.bottom()).arg(reasonRect.top())));
    QCOMPARE(reasonRect.left(), editRect.left());
    QCOMPARE(shownProblemLabels(), QStringList{bias->objectName()});
    // The summary above every field names it.
    QCOMPARE(summary()->text(), QStringLiteral("1 field needs attention: Gyroscope › Bias (1σ)"));
    for (const QGroupBox* group : panel_->findChildren<QGroupBox*>())
      QVERIFY(rectIn(panel_.get(), summary()).bottom() < rectIn(panel_.get(), group).top());

    typeInto(editor(QStringLiteral("sample_rate_hz")), QStringLiteral("0"));
    QCOMPARE(summary()->text(),
             QStringLiteral("2 fields need attention: Gyroscope › Bias (1σ), Sampling › Sample rate"));
    QCOMPARE(problemLabel(editor(QStringLiteral("sample_rate_hz")))->text(), QStringLiteral("must be greater than 0"));

    // Fixing both clears the labels and the summary.
    typeInto(bias, QStringLiteral("30"));
    typeInto(editor(QStringLiteral("sample_rate_hz")), QStringLiteral("200"));
    QVERIFY(panel_->problems().isEmpty());
    QVERIFY(shownProblemLabels().isEmpty());
    QCOMPARE(summary()->text(), QStringLiteral("The spec is valid."));
    QCOMPARE(panel_->spec().gyro.bias, 30.0 * units::kDegPerHour);
  }

  void theSummaryStaysInSightWhileTheFieldsScroll() {
    panel_->resize(panel_->width(), 320);
    auto* fields = panel_->findChild<QScrollArea*>();
    QVERIFY(fields);
    QLineEdit* last = editor(QStringLiteral("plan.max_rotations"));
    typeInto(last, QStringLiteral("2.5"));
    fields->ensureWidgetVisible(problemLabel(last));
    QVERIFY(fields->verticalScrollBar()->value() > 0);  // the fields did scroll
    QVERIFY(problemLabel(last)->visibleRegion().boundingRect().height() > 0);
    const QRect summaryRect = rectIn(panel_.get(), summary());
    QVERIFY(panel_->rect().contains(summaryRect));
    QCOMPARE(summary()->visibleRegion().boundingRect().size(), summary()->size());
    QVERIFY(summary()->text().contains(QStringLiteral("Plan › Maximum rotations")));
  }

  void aProblemWithoutAFieldShowsInTheSummary() {
    panel_->setSpec(table1());
    QVERIFY(!panel_->loadFile(QStringLiteral("/nonexistent/spec.json")));
    QVERIFY(shownProblemLabels().isEmpty());
    QVERIFY2(summary()->text().startsWith(QStringLiteral("Not loaded: ")), qPrintable(summary()->text()));
  }

  void aValidEditEmitsTheNewSpecOnce() {
    QSignalSpy changed(panel_.get(), &SpecPanel::specChanged);
    typeInto(editor(QStringLiteral("gyro.arw_deg_sqrt_h")), QStringLiteral("0.3"));
    QCOMPARE(changed.count(), 1);
    const auto emitted = changed.front().front().value<SensorSpec>();
    QCOMPARE(emitted.gyro.arw, 0.3 * units::kDegPerSqrtHour);
    QCOMPARE(panel_->spec().gyro.arw, 0.3 * units::kDegPerSqrtHour);
    // The rest is untouched, bit for bit.
    SensorSpec expected = table1();
    expected.gyro.arw = 0.3 * units::kDegPerSqrtHour;
    QCOMPARE(io::sensorSpecToJson(emitted), io::sensorSpecToJson(expected));
    QCOMPARE(emitted.site.latitude, expected.site.latitude);

    // The same value again, or the same number written differently, is no change.
    typeInto(editor(QStringLiteral("gyro.arw_deg_sqrt_h")), QStringLiteral("0.30"));
    QCOMPARE(changed.count(), 1);
  }

  void setSpecDoesNotEmit() {
    QSignalSpy changed(panel_.get(), &SpecPanel::specChanged);
    panel_->setSpec(table3());
    QCOMPARE(changed.count(), 0);
    QCOMPARE(editor(QStringLiteral("sample_rate_hz"))->text(), QStringLiteral("400"));
  }

  void keepsTheHiddenPartsAcrossEdits() {
    SensorSpec spec = table3();
    spec.raw.gyroScale = Eigen::Vector3d(1e-4, 2e-4, 3e-4);
    spec.raw.accelOffset = Eigen::Vector3d(10, 20, 30);
    spec.log.columns = {{"gyr_x", "gx_deg_s"}, {"time", "t_s"}};
    panel_->setSpec(spec);
    typeInto(editor(QStringLiteral("plan.dwell_s")), QStringLiteral("5"));
    typeInto(panel_->findChild<QLineEdit*>(QStringLiteral("name")), QStringLiteral("Renamed"));

    const SensorSpec& edited = panel_->spec();
    QCOMPARE(edited.plan.dwell, 5.0);
    QCOMPARE(edited.name, std::string("Renamed"));
    QVERIFY(edited.handMotion.leverArm == spec.handMotion.leverArm);
    QCOMPARE(edited.handMotion.axisError, spec.handMotion.axisError);
    QCOMPARE(edited.handMotion.rateUnevenness, spec.handMotion.rateUnevenness);
    QVERIFY(edited.raw.gyroScale == spec.raw.gyroScale);
    QVERIFY(edited.raw.accelOffset == spec.raw.accelOffset);
    QVERIFY(edited.log.columns == spec.log.columns);
  }

  void loadEditSaveGivesTheEditedSpecFile() {
    io::testing::FixtureFolder folder;
    QSignalSpy changed(panel_.get(), &SpecPanel::specChanged);
    QVERIFY(panel_->loadFile(presetPath("mems-paper-table3.json")));
    QCOMPARE(changed.count(), 1);
    typeInto(editor(QStringLiteral("site.latitude_deg")), QStringLiteral("31.2"));
    const std::string saved = folder.path(QStringLiteral("edited.json"));
    QVERIFY(panel_->saveFile(QString::fromStdString(saved)));

    SensorSpec expected = table3();
    expected.site.latitude = 31.2 * units::kDeg;
    const SensorSpec readBack = io::readSensorSpec(saved);
    QCOMPARE(readBack.site.latitude, expected.site.latitude);
    QCOMPARE(io::sensorSpecToJson(readBack), io::sensorSpecToJson(expected));
    QCOMPARE(fileBytes(saved), io::sensorSpecToJson(expected));
  }

  void loadAndSaveWithoutEditsKeepsTheFile() {
    io::testing::FixtureFolder folder;
    for (const char* preset : {"mems-paper-table1.json", "mems-paper-table3.json"}) {
      QVERIFY(panel_->loadFile(presetPath(preset)));
      const std::string saved = folder.path(QStringLiteral("same.json"));
      QVERIFY(panel_->saveFile(QString::fromStdString(saved)));
      const QByteArray original =
          io::sensorSpecToJson(io::readSensorSpec(presetPath(preset).toStdString()));
      QCOMPARE(fileBytes(saved), original);
      QCOMPARE(io::sensorSpecToJson(io::readSensorSpec(saved)), original);
    }
  }

  void showsWhyAFileDoesNotLoad() {
    io::testing::FixtureFolder folder;
    const std::string bad = folder.write(QStringLiteral("bad.json"),
                                         "{\n  \"name\": \"bad\",\n"
                                         "  \"gyro\": {\"arw_deg_sqrt_h\": -1}\n}\n");
    const QByteArray before = io::sensorSpecToJson(panel_->spec());
    QSignalSpy changed(panel_.get(), &SpecPanel::specChanged);
    QVERIFY(!panel_->loadFile(QString::fromStdString(bad)));
    QCOMPARE(changed.count(), 0);
    QCOMPARE(io::sensorSpecToJson(panel_->spec()), before);
    QCOMPARE(panel_->problems().size(), 1);
    const QString message = panel_->problems().front();
    QVERIFY2(message.contains(QStringLiteral("bad.json:3")), qPrintable(message));
    QVERIFY2(message.contains(QStringLiteral("gyro.arw_deg_sqrt_h")), qPrintable(message));
    QVERIFY2(message.contains(QStringLiteral("must not be negative")), qPrintable(message));
  }

  void doesNotSaveWhileAFieldIsWrong() {
    io::testing::FixtureFolder folder;
    typeInto(editor(QStringLiteral("gyro.arw_deg_sqrt_h")), QStringLiteral("-1"));
    const std::string path = folder.path(QStringLiteral("never.json"));
    QVERIFY(!panel_->saveFile(QString::fromStdString(path)));
    QVERIFY(!QFile::exists(QString::fromStdString(path)));
    QVERIFY(panel_->problems().last().contains(QStringLiteral("Not saved")));
    QVERIFY(marked(editor(QStringLiteral("gyro.arw_deg_sqrt_h"))));
  }

  void aPresetChosenIsEmitted() {
    QSignalSpy changed(panel_.get(), &SpecPanel::specChanged);
    auto* presets = panel_->findChild<QComboBox*>();
    presets->setCurrentIndex(3);
    emit presets->activated(3);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(io::sensorSpecToJson(panel_->spec()), io::sensorSpecToJson(table3()));
  }

  // The model options of DESIGN.md section 13: "auto", "off" or a number, each into its
  // setting and value in force, as the spec file reads them.
  void aModelOptionIsTypedAsAutoOffOrANumber_data() {
    QTest::addColumn<QString>("key");
    QTest::addColumn<double>("unitToSi");
    QTest::newRow("g-sensitivity") << "gyro.g_sensitivity_deg_s_g" << units::kDegPerSecond / units::kG;
    QTest::newRow("turn closure") << "filter.turn_closure_deg" << units::kDeg;
    QTest::newRow("rotation during holds") << "hand_motion.hold_rate_deg_s" << units::kDegPerSecond;
  }

  void aModelOptionIsTypedAsAutoOffOrANumber() {
    QFETCH(QString, key);
    QFETCH(double, unitToSi);
    const widgets::SpecField* field = widgets::specFieldOf(key.toStdString());
    QVERIFY(field);
    const auto setting = [&] { return field->settingOf(panel_->spec()); };
    const auto value = [&] { return field->displayValue(panel_->spec()) * unitToSi; };
    QLineEdit* edit = editor(key);
    QCOMPARE(edit->text(), QStringLiteral("auto"));  // Table 1 leaves it to the log
    QCOMPARE(setting(), OptionSetting::Auto);
    QVERIFY2(edit->toolTip().contains(QStringLiteral("auto: ")), qPrintable(edit->toolTip()));
    QSignalSpy changed(panel_.get(), &SpecPanel::specChanged);

    typeInto(edit, QStringLiteral("0.05"));
    QCOMPARE(setting(), OptionSetting::Value);
    QCOMPARE(value(), 0.05 * unitToSi);
    typeInto(edit, QStringLiteral("off"));
    QCOMPARE(setting(), OptionSetting::Off);
    QCOMPARE(value(), 0.0);
    QCOMPARE(edit->text(), QStringLiteral("off"));
    typeInto(edit, QStringLiteral("Auto"));
    QCOMPARE(setting(), OptionSetting::Auto);
    QCOMPARE(edit->text(), QStringLiteral("auto"));
    typeInto(edit, QStringLiteral("0"));  // 0 is off, as in the file
    QCOMPARE(setting(), OptionSetting::Off);
    QCOMPARE(edit->text(), QStringLiteral("off"));
    QCOMPARE(changed.count(), 4);

    typeInto(edit, QStringLiteral("sometimes"));
    QCOMPARE(panel_->problems().size(), 1);
    QVERIFY2(panel_->problems().front().contains(QStringLiteral("is not “auto”, “off” or a number")),
             qPrintable(panel_->problems().front()));
    QCOMPARE(setting(), OptionSetting::Off);
    typeInto(edit, QStringLiteral("-1"));
    QVERIFY2(panel_->problems().front().contains(QStringLiteral("must not be negative")),
             qPrintable(panel_->problems().front()));
    typeInto(edit, QStringLiteral("0.2"));
    QVERIFY(panel_->problems().isEmpty());

    // The spec file says what the panel says.
    io::testing::FixtureFolder folder;
    const std::string saved = folder.path(QStringLiteral("options.json"));
    QVERIFY(panel_->saveFile(QString::fromStdString(saved)));
    const SensorSpec readBack = io::readSensorSpec(saved);
    QCOMPARE(field->settingOf(readBack), OptionSetting::Value);
    QCOMPARE(field->displayValue(readBack), 0.2);
    // An option the log decided shows "auto", not the value it came to.
    SensorSpec decided = panel_->spec();
    *field->setting(decided) = OptionSetting::Auto;
    field->setDisplayValue(decided, 0.07);
    panel_->setSpec(decided);
    QCOMPARE(edit->text(), QStringLiteral("auto"));
  }

  void theNoiseFromTheLogIsAutoOrOff() {
    auto* noise = panel_->findChild<QComboBox*>(QStringLiteral("filter.noise"));
    QVERIFY(noise);
    QCOMPARE(noise->currentText(), QStringLiteral("auto"));
    QVERIFY(noise->toolTip().contains(QStringLiteral("Allan deviation")));
    QSignalSpy changed(panel_.get(), &SpecPanel::specChanged);
    noise->setCurrentIndex(noise->findText(QStringLiteral("off")));
    emit noise->activated(noise->currentIndex());
    QCOMPARE(changed.count(), 1);
    QCOMPARE(panel_->spec().filter.noiseSetting, OptionSetting::Off);
    panel_->setSpec(table3());
    QCOMPARE(noise->currentText(), QStringLiteral("auto"));
  }

  void aFixedCentreIsNotCarried() {
    auto* fixed = panel_->findChild<QCheckBox*>(QStringLiteral("hand_motion.fixed_centre"));
    QVERIFY(fixed);
    QCOMPARE(fixed->text(), QStringLiteral("Turned about a fixed centre (turntable, gimbal)"));
    QVERIFY(fixed->isChecked());  // Table 1: the paper's simulation
    QLineEdit* carry = editor(QStringLiteral("hand_motion.carry_m"));
    QVERIFY(!carry->isEnabled());
    QSignalSpy changed(panel_.get(), &SpecPanel::specChanged);
    fixed->click();  // by hand: a hand's carry
    QCOMPARE(changed.count(), 1);
    QVERIFY(!panel_->spec().handMotion.fixedCentre);
    QCOMPARE(panel_->spec().handMotion.carry, kHandCarry);
    QVERIFY(carry->isEnabled());
    QCOMPARE(carry->text(), QStringLiteral("0.3"));
    typeInto(carry, QStringLiteral("0.1"));
    fixed->click();
    QVERIFY(panel_->spec().handMotion.fixedCentre);
    QCOMPARE(panel_->spec().handMotion.carry, 0.0);
    QVERIFY(!carry->isEnabled());
    // What the file reads back (a fixed centre with a carry is refused there).
    io::testing::FixtureFolder folder;
    const std::string saved = folder.path(QStringLiteral("fixed.json"));
    QVERIFY(panel_->saveFile(QString::fromStdString(saved)));
    QVERIFY(io::readSensorSpec(saved).handMotion.fixedCentre);
    panel_->setSpec(table3());
    QVERIFY(!fixed->isChecked());
    QVERIFY(carry->isEnabled());
  }

  void theSitesGravityIsOptional() {
    QLineEdit* gravity = editor(QStringLiteral("site.gravity_m_s2"));
    QCOMPARE(gravity->text(), QString());
    QCOMPARE(gravity->placeholderText(), QStringLiteral("normal gravity formula"));
    typeInto(gravity, QStringLiteral("9.7963"));
    QCOMPARE(panel_->spec().site.gravity, 9.7963);
    QCOMPARE(panel_->spec().gravity(), 9.7963);
    typeInto(gravity, QStringLiteral("9.5"));  // beyond what the file reads
    QCOMPARE(panel_->problems().size(), 1);
    QVERIFY2(panel_->problems().front().contains(QStringLiteral("must lie between 9.7 and 9.9, or be empty")),
             qPrintable(panel_->problems().front()));
    QCOMPARE(panel_->spec().site.gravity, 9.7963);
    typeInto(gravity, QString());
    QVERIFY2(panel_->problems().isEmpty(), qPrintable(panel_->problems().join(QLatin1Char('\n'))));
    QCOMPARE(panel_->spec().site.gravity, 0.0);
    QCOMPARE(gravity->text(), QString());
  }

  void everyNewFieldNamesItsKeyInTheUsersWords() {
    const std::pair<const char*, const char*> names[] = {
        {"gyro.g_sensitivity_deg_s_g", "Gyroscope › g-sensitivity (1σ)"},
        {"filter.turn_closure_deg", "Filter › Turn closure"},
        {"hand_motion.hold_rate_deg_s", "Hand motion › Rotation during holds"},
        {"filter.noise", "Filter › Noise from the log"},
        {"hand_motion.fixed_centre", "Hand motion › Turned about a fixed centre (turntable, gimbal)"},
        {"hand_motion.carry_m", "Hand motion › Carried while turning"},
        {"site.gravity_m_s2", "Site › Local gravity"},
    };
    for (const auto& [key, name] : names) {
      QCOMPARE(widgets::specFieldName(key), QString::fromUtf8(name));
      const QString text = widgets::withFieldNames(QStringLiteral("set %1 to \"auto\"").arg(QLatin1String(key)));
      QCOMPARE(text, QStringLiteral("set “%1” to \"auto\"").arg(QString::fromUtf8(name)));
    }
  }

  void everyReasonOfTheCoreIsMarkedForTranslation() {
    // A spec wrong in every way validateSpec checks: each reason it gives must be one
    // the panel can translate (the list lupdate reads).
    SensorSpec s = table1();
    for (double* v : {&s.gyro.bias, &s.gyro.scale, &s.gyro.nonorth, &s.gyro.arw, &s.accel.bias, &s.accel.vrw,
                      &s.plan.rotationRate, &s.plan.dwell, &s.handMotion.axisError})
      *v = -1.0;
    s.gyro.biasCorrelationTime = 0.0;
    s.sampleRate = 0.0;
    s.site.latitude = 95.0 * units::kDeg;
    s.site.height = 2e5;
    s.site.heading = std::nan("");
    s.filter.turningSigmaFactor = 0.5;
    s.filter.startStill = 1.0;
    s.plan.maxRotations = -1;
    s.handMotion.rateUnevenness = 2.0;
    s.handMotion.leverArm = Eigen::Vector3d(2.0, 0.0, 0.0);
    const std::vector<SpecProblem> problems = validateSpec(s);
    QVERIFY(problems.size() >= 15);
    const auto& known = widgets::specProblemTexts();
    for (const SpecProblem& problem : problems)
      QVERIFY2(std::find_if(known.begin(), known.end(),
                            [&](const char* text) { return problem.reason == text; }) != known.end(),
               problem.reason.c_str());
  }
};

QTEST_MAIN(TestSpecPanel)
#include "test_spec_panel.moc"
