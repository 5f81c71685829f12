// The planner's limits (plan_tree.h, plan_search.h): a node holds its parent's turns,
// not a copy of its path; the cache stays within its bound; every search, greedy too,
// ends at its time limit within 10 %; and the planner's memory at max_rotations 10,000
// with a target it cannot reach stays below the bound the README states.
#include <QtTest>
#include <chrono>
#include <sys/resource.h>

#include "imucal/plan/plan_search.h"
#include "imucal/plan/plan_tree.h"

using namespace imucal;

namespace {

/// Table 1 with a target no plan reaches (degree 1000) and the most turns allowed: every
/// search runs until its time limit.
SensorSpec unreachable() {
  SensorSpec spec = SensorSpec::defaults();
  spec.plan.targetObservability = 1000.0;
  spec.plan.maxRotations = 10000;
  return spec;
}

/// The peak resident memory of this process so far (MB).
double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // kB on Linux
}

/// The README's bound on the test process' peak memory while planning (MB): the
/// planner's cache (kMaxCachedNodes nodes), the plans' links and the program itself.
constexpr double kPeakRssBoundMb = 200.0;

/// How far past its limit a search may end: 10 %, and under a sanitizer, where one
/// greedy step takes some 90 ms (60 times the plain build's), 25 %.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kLateShare = 0.25;
#else
constexpr double kLateShare = 0.10;
#endif

}  // namespace

class TestPlanLimits : public QObject {
  Q_OBJECT

 private slots:
  void aNodeHoldsItsParentsTurns() {
    const PlanTree tree(SensorSpec::defaults(), PlanOptions{});
    const NodePtr& root = tree.root();
    const NodePtr kid = tree.child(root, 0);
    const NodePtr grandkid = tree.child(kid, 2);
    QCOMPARE(root->turns(), 0);
    QCOMPARE(grandkid->turns(), 2);
    QCOMPARE(grandkid->depth, 2);
    QVERIFY(grandkid->last->previous == kid->last);  // shared, not copied
    QVERIFY(kid->last->previous == nullptr);
    const std::vector<PlannedStep> steps = grandkid->steps();
    QCOMPARE(steps.size(), std::size_t{2});
    QCOMPARE(steps[0].turn.axis.name(), std::string("+x"));
    QCOMPARE(steps[1].turn.axis.name(), std::string("+y"));
    QCOMPARE(steps[1].start, kid->time);
    QVERIFY(tree.child(kid, 2) == grandkid);  // from the cache
    qInfo("a node %zu bytes, a link of a path %zu bytes", PlanTree::kNodeBytes, PlanTree::kLinkBytes);
  }

  void theCacheStaysWithinItsBound() {
    PlanOptions options;
    options.method = PlanOptions::Method::Beam;
    options.beamWidth = 6;
    options.lookahead = 2;
    options.timeLimit = 2.0;
    const PlanTree tree(unreachable(), options);
    const Continuation end = beamSearch(tree, deadlineOf(tree));
    qInfo("beam: %d turns, %zu nodes cached (at most %zu)", end.node->turns(), tree.cachedNodes(),
          PlanTree::kMaxCachedNodes);
    QVERIFY(tree.cachedNodes() <= PlanTree::kMaxCachedNodes);
    QCOMPARE(QString::fromStdString(end.termination), QStringLiteral("time_limit"));
  }

  void everySearchEndsAtItsTimeLimit_data() {
    QTest::addColumn<int>("method");
    QTest::newRow("greedy") << int(PlanOptions::Method::Greedy);
    QTest::newRow("beam") << int(PlanOptions::Method::Beam);
    QTest::newRow("shortest") << int(PlanOptions::Method::Shortest);
  }
  void everySearchEndsAtItsTimeLimit() {
    QFETCH(int, method);
    PlanOptions options;
    options.method = PlanOptions::Method(method);
    options.beamWidth = 6;
    options.lookahead = 2;
    options.timeLimit = 2.0;
    const auto start = std::chrono::steady_clock::now();
    const Plan plan = planPath(unreachable(), options);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    qInfo("%s after %.3f s of a %.1f s limit: %zu turns, peak RSS %.0f MB", plan.termination.c_str(), elapsed,
          options.timeLimit, plan.steps.size(), peakRssMb());
    QCOMPARE(QString::fromStdString(plan.termination), QStringLiteral("time_limit"));
    QVERIFY2(elapsed <= (1.0 + kLateShare) * options.timeLimit, qPrintable(QString::number(elapsed)));
    QVERIFY(!plan.steps.empty());
  }

  void thePlannersMemoryStaysBelowItsBound() {
    // Greedy for 4 s at max_rotations 10,000 (about 1.3 ms a turn here): the nodes used
    // to copy their paths and stay cached, 0.67 GB after 800 turns.
#if defined(__SANITIZE_ADDRESS__)
    QSKIP("AddressSanitizer's shadow memory and quarantine are not the planner's, and it plans 60 times slower");
#endif
    PlanOptions options;
    options.timeLimit = 4.0;
    const Plan plan = planPath(unreachable(), options);
    qInfo("greedy: %zu turns in %.0f s of plan, peak RSS %.0f MB (bound %.0f MB)", plan.steps.size(), plan.totalTime,
          peakRssMb(), kPeakRssBoundMb);
    QVERIFY(plan.steps.size() > 100);
    QVERIFY2(peakRssMb() < kPeakRssBoundMb, qPrintable(QString::number(peakRssMb())));
  }
};

QTEST_GUILESS_MAIN(TestPlanLimits)
#include "test_plan_limits.moc"
