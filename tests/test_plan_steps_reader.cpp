// Plan files read with every step's start, face down and predicted observability: a
// planner's plan comes back as planned; a minimal plan gets its times and faces from
// the turns and no prediction.

#include <QtTest>

#include "imucal/io/plan_json.h"
#include "imucal/io/plan_steps_reader.h"
#include "imucal/model/units.h"
#include "test_support.h"

using namespace imucal;
using namespace imucal::io;

class TestPlanStepsReader : public QObject {
  Q_OBJECT

 private:
  testing::FixtureFolder dir_;

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void readsBackAPlannersPlan() {
    SensorSpec spec = SensorSpec::defaults();
    spec.plan.maxRotations = 4;  // a short plan is enough
    const Plan planned = planPath(spec);
    const std::string path = dir_.path(QStringLiteral("plan.json"));
    writePlanFile(path, planned, "greedy");
    const PlanFile file = readPlanSteps(path, spec);
    QVERIFY(file.predicted);
    QCOMPARE(file.method, std::string("greedy"));
    QCOMPARE(file.plan.termination, planned.termination);
    QCOMPARE(file.plan.totalTime, planned.totalTime);
    QCOMPARE(file.plan.steps.size(), planned.steps.size());
    for (std::size_t k = 0; k < planned.steps.size(); ++k) {
      const PlannedStep& a = file.plan.steps[k];
      const PlannedStep& b = planned.steps[k];
      QVERIFY(a.turn.axis == b.turn.axis);
      QCOMPARE(a.turn.angle, b.turn.angle);
      QCOMPARE(a.start, b.start);
      QVERIFY(a.downAfter == b.downAfter);
      for (int i = 0; i < kBaseTermCount; ++i) QCOMPARE(a.observability(i), b.observability(i));
    }
    for (int i = 0; i < kBaseTermCount; ++i) QCOMPARE(file.plan.finalObservability(i), planned.finalObservability(i));
  }

  void aMinimalPlanGetsTimesAndFacesFromItsTurns() {
    const SensorSpec spec = SensorSpec::defaults();
    const std::string path = dir_.write(QStringLiteral("minimal.json"),
                                        "{\"steps\": [{\"axis\": \"y\", \"sign\": 1, \"angle_deg\": 90},\n"
                                        "             {\"axis\": \"x\", \"sign\": -1, \"angle_deg\": 90}]}");
    const PlanFile file = readPlanSteps(path, spec);
    QVERIFY(!file.predicted);
    QCOMPARE(file.plan.steps.size(), std::size_t{2});
    const Turn& first = file.plan.steps[0].turn;
    QCOMPARE(file.plan.steps[0].start, spec.plan.initialStill);
    QCOMPARE(file.plan.steps[1].start, spec.plan.initialStill + first.duration() + first.dwell);
    // Level z up, +90 deg about +y: body x goes down. Then -90 deg about the new body x
    // (pointing down) brings body y... which way is checked against the attitudes.
    QVERIFY(file.plan.steps[0].downAfter == (SignedAxis{0, 1}));
    const std::vector<Quaternion> attitudes = nominalAttitudes(file.plan.sequence, spec.site.heading);
    QCOMPARE(attitudes.size(), std::size_t{3});
    QVERIFY(file.plan.steps[1].downAfter == downAxis(attitudes[2]));
    QCOMPARE(file.plan.totalTime, file.plan.sequence.totalTime());
  }

  void rejectsMalformedSteps_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("reason");
    QTest::newRow("bad face") << QByteArray(
                                     "{\"steps\": [\n"
                                     "  {\"axis\": \"x\", \"sign\": 1, \"angle_deg\": 90, \"down\": \"up\"}]}")
                              << 2 << QStringLiteral("steps[0].down") << QStringLiteral("signed body axis");
    QTest::newRow("prediction on one step only")
        << QByteArray("{\"steps\": [\n"
                      "  {\"axis\": \"x\", \"sign\": 1, \"angle_deg\": 90, \"observability\": {}},\n"
                      "  {\"axis\": \"x\", \"sign\": 1, \"angle_deg\": 90}]}")
        << 2 << QStringLiteral("steps[0].observability.Bgx") << QStringLiteral("missing");
    QTest::newRow("prediction missing later")
        << QByteArray("{\"steps\": [\n"
                      "  {\"axis\": \"x\", \"sign\": 1, \"angle_deg\": 90, \"observability\": " +
                      QByteArray(R"({"Bgx":1,"Bgy":1,"Bgz":1,"Bax":1,"Bay":1,"Baz":1,"Kgxx":1,"Kgyx":1,)"
                                 R"("Kgzx":1,"Kgxy":1,"Kgyy":1,"Kgzy":1,"Kgxz":1,"Kgyz":1,"Kgzz":1,"Kaxx":1,)"
                                 R"("Kayx":1,"Kazx":1,"Kayy":1,"Kazy":1,"Kazz":1})") +
                      "},\n"
                      "  {\"axis\": \"x\", \"sign\": 1, \"angle_deg\": 90}]}")
        << 3 << QStringLiteral("steps[1].observability") << QStringLiteral("give it for all steps or none");
    QTest::newRow("start not a number")
        << QByteArray("{\"steps\": [\n"
                      "  {\"axis\": \"x\", \"sign\": 1, \"angle_deg\": 90,\n"
                      "   \"start_s\": \"soon\"}]}")
        << 3 << QStringLiteral("steps[0].start_s") << QStringLiteral("must be a number");
    QTest::newRow("bad axis, as readPlanFile says")
        << QByteArray("{\"steps\": [\n  {\"axis\": \"w\", \"sign\": 1, \"angle_deg\": 90}]}") << 2
        << QStringLiteral("steps[0].axis") << QStringLiteral("\"x\", \"y\" or \"z\"");
  }

  void rejectsMalformedSteps() {
    QFETCH(QByteArray, content);
    QFETCH(int, line);
    QFETCH(QString, field);
    QFETCH(QString, reason);
    const std::string path = dir_.write(QStringLiteral("bad-plan.json"), content);
    IMUCAL_VERIFY_INPUT_ERROR(readPlanSteps(path, SensorSpec::defaults()), line, field, reason);
  }
};

QTEST_GUILESS_MAIN(TestPlanStepsReader)
#include "test_plan_steps_reader.moc"
