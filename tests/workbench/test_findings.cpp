// What the Findings tab offers for each model check finding (findings.h, actionFor), for
// the spec in force: an option the spec turned off is offered "auto", a unit taken about
// a fixed centre a hand session, the measured noise where the log already decided; the
// changes apply to a spec as a spec file reads them, words and flags too; and each model
// option the log decided is one note in the user's words; passes that reached no fixed
// point are offered more passes.
#include <QtTest>

#include "imucal/io/sensor_spec_json.h"
#include "workbench/findings.h"

using namespace imucal;
using namespace imucal::workbench;

namespace {

/// A check whose chi-square test failed (chi^2 four times its degrees of freedom).
ChiSquareCheck failedTest() {
  ChiSquareCheck c;
  c.chiSquare = 400.0;
  c.degreesOfFreedom = 100.0;
  c.bound = 135.0;
  return c;
}

/// The stills' check failed, in its rates' part or its gravity norms'.
ModelCheck stillsFailed(bool rates, bool norms) {
  ModelCheck check;
  check.stills.test = failedTest();
  if (rates) check.stills.rate = failedTest();
  if (norms) check.stills.norm = failedTest();
  check.findings = {"the still poses do not fit the calibrated model"};
  return check;
}

/// A hand session with every model option off.
SensorSpec everyOptionOff() {
  SensorSpec spec = SensorSpec::defaults();
  spec.handMotion.fixedCentre = false;
  spec.handMotion.carry = kHandCarry;
  spec.gyro.gSensitivitySetting = OptionSetting::Off;
  spec.filter.turnClosureSetting = OptionSetting::Off;
  spec.handMotion.holdRateSetting = OptionSetting::Off;
  spec.filter.noiseSetting = OptionSetting::Off;
  return spec;
}

QStringList keysOf(const FindingAction& action) {
  QStringList keys;
  for (const SpecChange& c : action.changes) keys << QString::fromStdString(c.key);
  return keys;
}

}  // namespace

class TestFindings : public QObject {
  Q_OBJECT

 private slots:
  void noiseOffIsOfferedAuto() {
    ModelCheck check;
    check.noise.measured = true;
    check.noise.gyroDensity = 0.6 * units::kDegPerSqrtHour;
    check.noise.gyroRatio = 2.0;
    check.findings = {"the noise of the first still period is not the spec's"};
    const std::optional<FindingAction> off = actionFor(check, 0, everyOptionOff());
    QVERIFY(off);
    QCOMPARE(keysOf(*off), QStringList{QStringLiteral("filter.noise")});
    QCOMPARE(off->changes.front().value, QJsonValue(QStringLiteral("auto")));
    QCOMPARE(off->text, QStringLiteral("try “Filter › Noise from the log” = auto"));
    // Where the log decided and the check still finds it apart: the measured figure.
    SensorSpec decided = everyOptionOff();
    decided.filter.noiseSetting = OptionSetting::Auto;
    const std::optional<FindingAction> measured = actionFor(check, 0, decided);
    QVERIFY(measured);
    QCOMPARE(keysOf(*measured), QStringList{QStringLiteral("gyro.arw_deg_sqrt_h")});
    QCOMPARE(measured->changes.front().value.toDouble(), 0.6);
  }

  void stillRatesOfferAutoForEachOptionLeftOff() {
    const std::optional<FindingAction> action = actionFor(stillsFailed(true, false), 0, everyOptionOff());
    QVERIFY(action);
    QCOMPARE(keysOf(*action), (QStringList{QStringLiteral("hand_motion.hold_rate_deg_s"),
                                           QStringLiteral("gyro.g_sensitivity_deg_s_g"),
                                           QStringLiteral("filter.turn_closure_deg")}));
    for (const SpecChange& c : action->changes) QCOMPARE(c.value, QJsonValue(QStringLiteral("auto")));
    QVERIFY2(action->text.contains(QStringLiteral("“Hand motion › Rotation during holds” = auto")) &&
                 action->text.contains(QStringLiteral("“Gyroscope › g-sensitivity (1σ)” = auto")) &&
                 action->text.contains(QStringLiteral("“Filter › Turn closure” = auto")),
             qPrintable(action->text));
    // A number the user gave, or auto, is not offered again.
    SensorSpec some = everyOptionOff();
    some.gyro.gSensitivitySetting = OptionSetting::Value;
    some.gyro.gSensitivity = 0.05 * units::kDegPerSecond / units::kG;
    some.filter.turnClosureSetting = OptionSetting::Auto;
    QCOMPARE(keysOf(*actionFor(stillsFailed(true, false), 0, some)),
             QStringList{QStringLiteral("hand_motion.hold_rate_deg_s")});
    SensorSpec automatic = SensorSpec::defaults();
    for (OptionSetting* s : {&automatic.gyro.gSensitivitySetting, &automatic.filter.turnClosureSetting,
                             &automatic.handMotion.holdRateSetting})
      *s = OptionSetting::Auto;
    QVERIFY(!actionFor(stillsFailed(true, false), 0, automatic));
  }

  void gravityNormsOfferNothing() {
    // The site's gravity is a number only the user knows: the finding names it.
    QVERIFY(!actionFor(stillsFailed(false, true), 0, everyOptionOff()));
  }

  void innovationsOfAFixedCentreOfferAHandSession() {
    ModelCheck check;
    check.innovations.test = failedTest();
    check.findings = {"the filter's innovations are larger than its model allows"};
    SensorSpec fixed = everyOptionOff();
    fixed.handMotion.fixedCentre = true;
    fixed.handMotion.carry = 0.0;
    fixed.filter.turnClosureSetting = OptionSetting::Value;
    fixed.filter.turnClosure = 0.5 * units::kDeg;
    const std::optional<FindingAction> action = actionFor(check, 0, fixed);
    QVERIFY(action);
    QCOMPARE(keysOf(*action), (QStringList{QStringLiteral("hand_motion.fixed_centre"), QStringLiteral("hand_motion.carry_m"),
                                           QStringLiteral("gyro.g_sensitivity_deg_s_g")}));
    QVERIFY2(action->text.contains(QStringLiteral("“Hand motion › Turned about a fixed centre (turntable, gimbal)” = no")) &&
                 action->text.contains(QStringLiteral("“Hand motion › Carried while turning” = 0.30 m")),
             qPrintable(action->text));
    // Applied as a spec file reads them: a word, a flag and a number.
    const SensorSpec changed = withChanges(fixed, action->changes);
    QVERIFY(!changed.handMotion.fixedCentre);
    QCOMPARE(changed.handMotion.carry, kHandCarry);
    QCOMPARE(changed.gyro.gSensitivitySetting, OptionSetting::Auto);
    QCOMPARE(changed.filter.turnClosureSetting, OptionSetting::Value);
    QCOMPARE(changed.filter.noiseSetting, OptionSetting::Off);
    // A hand session already carried: only the options.
    QCOMPARE(keysOf(*actionFor(check, 0, everyOptionOff())),
             (QStringList{QStringLiteral("gyro.g_sensitivity_deg_s_g"), QStringLiteral("filter.turn_closure_deg")}));
  }

  void passesWithoutAFixedPointOfferMorePasses() {
    // The calibration's "not converged" warning offers twice the passes, as a spec file
    // reads them; at the spec's limit of 20 nothing.
    UnitCalibration calibration;
    calibration.spec = everyOptionOff();
    calibration.converged = false;
    calibration.run.events = {{1.0, FilterEvent::Severity::Warning,
                               "not converged: no fixed point within 5 passes (filter.max_passes); their largest "
                               "changes, in sigmas: 209 (Kayx), 17.2 (Baz), 6.04 (Kgxx), 1 (Baz), 0.299 (Kgxx)"}};
    std::vector<Finding> findings = findingsOf(calibration, 0.0);
    QCOMPARE(int(findings.size()), 1);
    QVERIFY(findings.front().action);
    QCOMPARE(findings.front().action->text, QStringLiteral("try “Filter › Filter passes at most” = 10"));
    QCOMPARE(withChanges(calibration.spec, findings.front().action->changes).filter.maxPasses, 10);
    calibration.spec.filter.maxPasses = 20;
    QVERIFY(!findingsOf(calibration, 0.0).front().action);
    // A converged calibration's events offer nothing of the kind.
    calibration.spec.filter.maxPasses = 5;
    calibration.converged = true;
    QVERIFY(!findingsOf(calibration, 0.0).front().action);
  }

  void eachDecisionOfTheLogIsOneNoteInTheUsersWords() {
    UnitCalibration calibration;
    calibration.spec = everyOptionOff();
    const ModelDecision hold{"hand_motion.hold_rate_deg_s", "rotation during holds", true, true, "0.0479 deg/s RMS per axis",
                             "the accelerometers see the unit tilt within its 20 held poses beyond their noise"};
    ModelDecision closure{"filter.turn_closure_deg", "turn closure", true, true, "0.2 deg per sqrt(g s)",
                          "the motions miss the gravity direction"};
    const ModelDecision noise{"filter.noise", "noise from the log", false, false, {},
                              "the spec's ARW and VRW, as filter.noise says"};
    ModelDecision first = closure;
    first.value = "0.5 deg per sqrt(g s)";
    calibration.decisions = {noise, hold, closure};
    calibration.run.events = {
        {1.0, FilterEvent::Severity::Info, "coarse stage: 20 still poses"},
        {1.0, FilterEvent::Severity::Info, "model option " + hold.text()},
        {1.0, FilterEvent::Severity::Info, "model option " + first.text()},
        {1.0, FilterEvent::Severity::Info, "model option sized again on the first pass's accelerometer terms: " +
                                               closure.text()},
        {1.0, FilterEvent::Severity::Info, "pass 1: the largest change 0.05 sigma (Bgx)"}};
    const std::vector<Finding> findings = findingsOf(calibration, 1.0);
    QStringList texts;
    for (const Finding& f : findings) texts << f.text;
    QCOMPARE(texts, (QStringList{QStringLiteral("coarse stage: 20 still poses"), decisionText(hold), decisionText(closure),
                                 QStringLiteral("pass 1: the largest change 0.05 sigma (Bgx)")}));
    QCOMPARE(decisionText(hold),
             QStringLiteral("model option “Hand motion › Rotation during holds” on, 0.0479 deg/s RMS per axis: the "
                            "accelerometers see the unit tilt within its 20 held poses beyond their noise"));
    QVERIFY(decisionText(closure).contains(QStringLiteral("0.2 deg per sqrt(g s)")));
    QCOMPARE(decisionText(noise), QStringLiteral("model option “Filter › Noise from the log” off: the spec's ARW and "
                                                 "VRW, as “Filter › Noise from the log” says"));
    for (const Finding& f : findings) QCOMPARE(f.severity, FilterEvent::Severity::Info);
  }
};

QTEST_GUILESS_MAIN(TestFindings)
#include "test_findings.moc"
