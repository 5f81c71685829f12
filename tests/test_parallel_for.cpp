// The planner's parallelFor (parallel_for.h): every index once, and a job's exception
// reaches the caller instead of ending the program (std::terminate, as a bad_alloc in a
// worker did under a memory cap).
#include <QtTest>
#include <atomic>
#include <new>
#include <stdexcept>
#include <vector>

#include "imucal/plan/parallel_for.h"

using imucal::parallelFor;

class TestParallelFor : public QObject {
  Q_OBJECT

 private slots:
  void callsEveryIndexOnce_data() {
    QTest::addColumn<bool>("serial");
    QTest::newRow("all cores") << false;
    QTest::newRow("one thread") << true;
  }
  void callsEveryIndexOnce() {
    QFETCH(bool, serial);
    std::vector<std::atomic<int>> calls(1000);
    parallelFor(calls.size(), serial, [&](std::size_t i) { ++calls[i]; });
    for (const auto& c : calls) QCOMPARE(c.load(), 1);
  }

  void aJobsExceptionReachesTheCaller_data() {
    QTest::addColumn<bool>("serial");
    QTest::addColumn<std::size_t>("failing");
    for (bool serial : {false, true})
      for (std::size_t failing : {std::size_t{0}, std::size_t{7}, std::size_t{999}})
        QTest::newRow(qPrintable(QStringLiteral("%1, job %2").arg(QLatin1String(serial ? "one thread" : "all cores")).arg(failing)))
            << serial << failing;
  }
  void aJobsExceptionReachesTheCaller() {
    QFETCH(bool, serial);
    QFETCH(std::size_t, failing);
    std::atomic<int> ran{0};
    try {
      parallelFor(1000, serial, [&](std::size_t i) {
        ++ran;
        if (i == failing) throw std::runtime_error("job " + std::to_string(i));
      });
      QFAIL("no exception");
    } catch (const std::runtime_error& e) {
      QCOMPARE(QString::fromStdString(e.what()), QStringLiteral("job %1").arg(failing));
    }
    QVERIFY(ran.load() >= 1 && ran.load() <= 1000);
  }

  void aWorkersBadAllocReachesTheCaller() {
    // Every job but the first fails, so that a worker thread (not only the caller's)
    // throws; the caller gets a bad_alloc, the first thrown.
    bool caught = false;
    try {
      parallelFor(64, false, [&](std::size_t i) {
        if (i > 0) throw std::bad_alloc();
      });
    } catch (const std::bad_alloc&) {
      caught = true;
    }
    QVERIFY(caught);
  }
};

QTEST_GUILESS_MAIN(TestParallelFor)
#include "test_parallel_for.moc"
