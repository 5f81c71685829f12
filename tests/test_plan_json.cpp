// Plan files read as rotation sequences (DESIGN.md section 9).

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "imucal/io/plan_json.h"
#include "imucal/model/units.h"
#include "test_support.h"

using imucal::RotationSequence;
using imucal::SensorSpec;
using namespace imucal::io;
namespace units = imucal::units;

class TestPlanJson : public QObject {
  Q_OBJECT

 private:
  imucal::io::testing::FixtureFolder dir_;


 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void readsAMinimalPlanWithTheSpecsDefaults() {
    const std::string path =
        dir_.write(QStringLiteral("minimal-plan.json"),
                "{\"steps\": [{\"axis\": \"x\", \"sign\": 1, \"angle_deg\": 90},\n"
                "            {\"axis\": \"z\", \"sign\": -1, \"angle_deg\": 180}]}");
    const SensorSpec spec = SensorSpec::defaults();
    const RotationSequence plan = readPlanFile(path, spec);
    QCOMPARE(QString::fromStdString(plan.name), QStringLiteral("minimal-plan"));
    QCOMPARE(plan.initialStill, spec.plan.initialStill);
    QCOMPARE(plan.finalStill, spec.plan.finalStill);
    QCOMPARE(plan.turns.size(), std::size_t{2});
    QCOMPARE(plan.turns[0].axis.axis, 0);
    QCOMPARE(plan.turns[0].axis.sign, 1);
    QCOMPARE(plan.turns[0].angle, 90.0 * units::kDeg);
    QCOMPARE(plan.turns[0].rate, spec.plan.rotationRate);
    QCOMPARE(plan.turns[0].dwell, spec.plan.dwell);
    QCOMPARE(plan.turns[1].axis.axis, 2);
    QCOMPARE(plan.turns[1].axis.sign, -1);
    QCOMPARE(plan.turns[1].angle, 180.0 * units::kDeg);
  }

  void readsAPlannersFile() {
    const std::string path = dir_.write(
        QStringLiteral("plan.json"),
        "{\"steps\": [{\"axis\": \"y\", \"sign\": -1, \"angle_deg\": 90, \"rate_deg_s\": 30,\n"
        "              \"dwell_s\": 2.5, \"start_s\": 90, \"duration_s\": 3, \"down\": \"-x\",\n"
        "              \"observability\": {\"Bgx\": 3.1}}],\n"
        " \"initial_still_s\": 90, \"final_still_s\": 45,\n"
        " \"total_time_s\": 140.5, \"termination\": \"target\"}");
    const RotationSequence plan = readPlanFile(path, SensorSpec::defaults());
    QCOMPARE(plan.initialStill, 90.0);
    QCOMPARE(plan.finalStill, 45.0);
    QCOMPARE(plan.turns.size(), std::size_t{1});
    QCOMPARE(plan.turns[0].axis.axis, 1);
    QCOMPARE(plan.turns[0].axis.sign, -1);
    QCOMPARE(plan.turns[0].rate, 30.0 * units::kDegPerSecond);
    QCOMPARE(plan.turns[0].dwell, 2.5);
  }

  void readsAPlanWithoutSteps() {
    const RotationSequence plan = readPlanFile(
        dir_.write(QStringLiteral("empty.json"), "{\"steps\": []}"), SensorSpec::defaults());
    QVERIFY(plan.turns.empty());
  }

  void rejectsMalformedPlans_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<double>("specRateDegS");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("reason");
    const QByteArray good = "  {\"axis\": \"x\", \"sign\": 1, \"angle_deg\": 90},\n";
    const auto plan = [&](const QByteArray& step) -> QByteArray {
      return "{\"steps\": [\n" + good + good + "  " + step + "\n]}";
    };
    QTest::newRow("syntax error") << QByteArray("{\"steps\": [\n  {\"axis\": x}\n]}") << 3.0 << 2
                                  << ""
                                  << "JSON syntax error";
    QTest::newRow("no steps") << QByteArray("{\n\"total_time_s\": 3}") << 3.0 << 0 << "steps"
                              << "missing: a plan needs a \"steps\" array";
    QTest::newRow("steps not an array") << QByteArray("{\n\"steps\": {}}") << 3.0 << 2 << "steps"
                                        << "must be an array of steps";
    QTest::newRow("step not an object") << plan("\"x\"") << 3.0 << 4 << "steps[2]"
                                        << "must be an object";
    QTest::newRow("unknown axis") << plan("{\"axis\": \"w\", \"sign\": 1, \"angle_deg\": 90}")
                                  << 3.0 << 4 << "steps[2].axis"
                                  << "must be \"x\", \"y\" or \"z\"";
    QTest::newRow("signed axis") << plan("{\"axis\": \"+x\", \"sign\": 1, \"angle_deg\": 90}")
                                 << 3.0 << 4 << "steps[2].axis"
                                 << "must be \"x\", \"y\" or \"z\"";
    QTest::newRow("missing axis") << plan("{\"sign\": 1, \"angle_deg\": 90}") << 3.0 << 4
                                  << "steps[2].axis"
                                  << "missing";
    QTest::newRow("sign 2") << plan("{\"axis\": \"x\", \"sign\": 2, \"angle_deg\": 90}") << 3.0 << 4
                            << "steps[2].sign"
                            << "must be 1 or -1";
    QTest::newRow("sign as text") << plan("{\"axis\": \"x\", \"sign\": \"-\", \"angle_deg\": 90}")
                                  << 3.0 << 4 << "steps[2].sign"
                                  << "must be 1 or -1";
    QTest::newRow("zero angle") << plan("{\"axis\": \"x\", \"sign\": 1, \"angle_deg\": 0}") << 3.0
                                << 4 << "steps[2].angle_deg"
                                << "must be greater than 0";
    QTest::newRow("negative angle") << plan("{\"axis\": \"x\", \"sign\": 1,\n \"angle_deg\": -90}")
                                    << 3.0 << 5 << "steps[2].angle_deg"
                                    << "must be greater than 0";
    QTest::newRow("missing angle")
        << plan("{\"axis\": \"x\", \"sign\": 1}") << 3.0 << 4 << "steps[2].angle_deg"
        << "missing";
    QTest::newRow("zero rate")
        << plan("{\"axis\": \"x\", \"sign\": 1, \"angle_deg\": 90, \"rate_deg_s\": 0}") << 3.0 << 4
        << "steps[2].rate_deg_s"
        << "must be greater than 0";
    QTest::newRow("no rate anywhere") << plan("{\"axis\": \"x\", \"sign\": 1, \"angle_deg\": 90}")
                                      << 0.0 << 2 << "steps[0].rate_deg_s"
                                      << "spec's plan.rotation_rate_deg_s is 0";
    QTest::newRow("negative dwell")
        << plan("{\"axis\": \"x\", \"sign\": 1, \"angle_deg\": 90, \"dwell_s\": -1}") << 3.0 << 4
        << "steps[2].dwell_s"
        << "must not be negative";
    QTest::newRow("turn of 1e300 deg")
        << plan("{\"axis\": \"x\", \"sign\": 1, \"angle_deg\": 1e300}") << 3.0 << 4 << "steps[2].angle_deg"
        << "out of range: must lie between 0 and 3600 deg";
    QTest::newRow("dwell of 1e9 s")
        << plan("{\"axis\": \"x\", \"sign\": 1, \"angle_deg\": 90, \"dwell_s\": 1e9}") << 3.0 << 4
        << "steps[2].dwell_s"
        << "out of range: must lie between 0 and 86400 s";
    QTest::newRow("rate of 1e-300 deg/s")
        << plan("{\"axis\": \"x\", \"sign\": 1, \"angle_deg\": 90, \"rate_deg_s\": 1e-300}") << 3.0 << 4
        << "steps[2].rate_deg_s"
        << "out of range: must lie between 0.01 and 2000 deg/s";
    QTest::newRow("plan longer than a day")
        << plan("{\"axis\": \"x\", \"sign\": 1, \"angle_deg\": 3600, \"rate_deg_s\": 0.01}") << 3.0 << 4
        << "steps[2]"
        << "the plan would last 360180 s, more than the limit of 86400 s (a day)";
    QTest::newRow("still periods longer than a day")
        << QByteArray("{\"steps\": [], \"initial_still_s\": 50000,\n\"final_still_s\": 50000}") << 3.0 << 2
        << "final_still_s"
        << "more than the limit of 86400 s (a day)";
    QTest::newRow("duplicate key in a step")
        << plan("{\"axis\": \"x\", \"sign\": 1,\n\"angle_deg\": 90, \"angle_deg\": 1e300}") << 3.0 << 5
        << "steps[2].angle_deg"
        << "duplicate key: it stands on line 5 and again on this line";
    QTest::newRow("byte-order mark keeps the lines")
        << "\xEF\xBB\xBF" + plan("{\"axis\": \"w\", \"sign\": 1, \"angle_deg\": 90}") << 3.0 << 4
        << "steps[2].axis"
        << "must be \"x\", \"y\" or \"z\"";
    QTest::newRow("negative initial still")
        << QByteArray("{\"steps\": [],\n\"initial_still_s\": -5}") << 3.0 << 2 << "initial_still_s"
        << "must not be negative";
  }

  void rejectsMalformedPlans() {
    QFETCH(QByteArray, content);
    QFETCH(double, specRateDegS);
    QFETCH(int, line);
    QFETCH(QString, field);
    QFETCH(QString, reason);
    SensorSpec spec = SensorSpec::defaults();
    spec.plan.rotationRate = specRateDegS * units::kDegPerSecond;
    IMUCAL_VERIFY_INPUT_ERROR(readPlanFile(dir_.write(QStringLiteral("bad-plan.json"), content), spec),
                              line, field, reason);
  }
};

QTEST_GUILESS_MAIN(TestPlanJson)
#include "test_plan_json.moc"
