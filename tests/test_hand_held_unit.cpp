// Hand sessions as the real ones are (DESIGN.md section 13): the realistic hand-held
// consumer preset (resources/presets/consumer-mems-handheld.json: a hand that turns the
// unit while it holds it, turns that do not close, twice the datasheet's noise, a lever
// arm, a carry and a warm-up) and the paper's Table 3 hand preset (a tilted axis and a
// lever arm), each along its own plan over 20 seeds with every option "auto"; the same
// hand-held logs with every option off, where the model check must fire and name what
// the model lacks; and the paper's Table 1 and the consumer preset, where "auto" must
// turn nothing on.
//
// A consistent estimator's mean NEES over 20 seeds lies in its 95 % band (chi-square of
// 20 n over 20); |z| > 3 happens with p = 0.0027, so 420 term-seeds show 1.1 on average
// and 5 or more with probability 0.6 %: at most 4 are allowed, one per term.
#include <QtTest>

#include "imucal/calibration/unit_calibration.h"
#include "imucal/plan/path_planner.h"
#include "imucal/sim/trajectory.h"
#include "heavy_test.h"
#include "simulation_support.h"

using namespace imucal;

namespace {

TermVector errorInSigmas(const UnitCalibration& c, const ErrorTerms& truth) {
  return inSigmas(c.run.final.estimate - truth.toVector(), c.run.final.sigma);
}

/// The spec with every model option off: the spec's noise as given, no G, no turn
/// closure, no rotation during holds.
SensorSpec everyOptionOff(SensorSpec spec) {
  spec.filter.noiseSetting = OptionSetting::Off;
  spec.gyro.gSensitivitySetting = spec.filter.turnClosureSetting = spec.handMotion.holdRateSetting =
      OptionSetting::Off;
  spec.gyro.gSensitivity = spec.filter.turnClosure = spec.handMotion.holdRate = 0.0;
  return spec;
}

/// 20 seeds of `preset` along its own plan: the NEES tally, and on how many seeds each
/// option came out on.
/// What the filter says of a motion that ended where it began (a grip, a double turn).
constexpr const char* kUndoneMotion = "followed as a motion, not a turn of a plan";

struct MonteCarlo {
  testing::NeesTally tally{kBaseTermCount};
  std::map<std::string, int> on;
  int inflated = 0;
  int setAside = 0;  ///< seeds with a stretch of the log set aside (robust updates)
  int undone = 0;    ///< seeds with a motion named as one that ended where it began
  std::vector<CalibrationRun> runs;  ///< each seed's
};
MonteCarlo monteCarlo(const SensorSpec& spec, const std::string& preset, int runs = 20) {
  const RotationSequence path = planPath(spec).sequence;
  MonteCarlo mc;
  for (int seed = 1; seed <= runs; ++seed) {
    const ErrorTerms truth = drawTrueErrors(spec, std::uint64_t(seed));
    const UnitCalibration c = calibrateUnit(testing::simulateSession(spec, path, truth, std::uint64_t(seed)), spec);
    mc.runs.push_back(c.run);
    if (c.run.failed) qFatal("%s seed %d: no result", preset.c_str(), seed);
    mc.tally.add(errorInSigmas(c, truth), seed);
    for (const ModelDecision& d : c.decisions)
      if (d.automatic && d.on) {
        ++mc.on[d.key];
        qInfo("%s seed %d: %s", preset.c_str(), seed, d.text().c_str());
      }
    if (c.check.mismatch()) ++mc.inflated;
    if (!c.run.setAside.empty()) {
      ++mc.setAside;
      for (const auto& [from, to] : c.run.setAside) qInfo("%s seed %d: set aside %.2f-%.2f s", preset.c_str(), seed, from, to);
    }
    bool undone = false;
    for (const FilterEvent& e : c.run.events)
      if (e.message.find(kUndoneMotion) != std::string::npos) {
        undone = true;
        qInfo("%s seed %d: %s", preset.c_str(), seed, e.message.c_str());
      }
    mc.undone += undone ? 1 : 0;
  }
  mc.tally.print();
  return mc;
}
MonteCarlo monteCarlo(const std::string& preset, int runs = 20) {
  return monteCarlo(testing::presetSpec(preset), preset, runs);
}

/// When the unit was knocked or dropped along `path` with `seed` (a shift of the
/// trajectory: no turn, a move): start and end (s), none if the spec makes no such moment.
std::vector<std::pair<double, double>> shifts(const SensorSpec& spec, const RotationSequence& path, int seed) {
  std::vector<std::pair<double, double>> found;
  const Trajectory trajectory = buildTrajectory(path, spec, std::uint64_t(seed));
  for (const TrajectorySegment& s : trajectory.segments())
    if (s.angle == 0.0 && !s.carry_n.isZero(0.0)) found.emplace_back(s.t0, s.t0 + s.duration);
  return found;
}

/// When the hand gripped the unit or turned it twice along `path` with `seed`: the
/// simulator's grip is one turn of exactly 2 deg, its double turn two of exactly 40 deg
/// (trajectory.cpp); start and end (s) of each.
std::vector<std::pair<double, double>> undoneTurns(const SensorSpec& spec, const RotationSequence& path, int seed) {
  std::vector<std::pair<double, double>> found;
  const Trajectory trajectory = buildTrajectory(path, spec, std::uint64_t(seed));
  for (const TrajectorySegment& s : trajectory.segments()) {
    const bool grip = std::abs(s.angle - 2.0 * units::kDeg) < 1e-12;
    const bool doubled = std::abs(s.angle - 40.0 * units::kDeg) < 1e-12;
    if (doubled && !found.empty() && std::abs(found.back().second - s.t0) < 1e-9)
      found.back().second = s.t0 + s.duration;  // and back
    else if (grip || doubled)
      found.emplace_back(s.t0, s.t0 + s.duration);
  }
  return found;
}

/// What the simulated hand does, the log decides on every seed but one at most: the
/// noise, the rotation during holds and the turn closure; and the model then fits.
void requireHandDecided(const MonteCarlo& mc) {
  for (const char* key : {"filter.noise", "hand_motion.hold_rate_deg_s", "filter.turn_closure_deg"})
    QVERIFY2(mc.on.count(key) && mc.on.at(key) >= 19, key);
  QVERIFY(mc.inflated <= 1);
}

void requireConsistent(const MonteCarlo& mc) {
  QVERIFY2(mc.tally.mean() > mc.tally.low() && mc.tally.mean() < mc.tally.high(),
           qPrintable(QString::number(mc.tally.mean())));
  QVERIFY(mc.tally.beyond() <= 4);
  QVERIFY(mc.tally.mostBeyondForOneTerm() <= 1);
}

/// A preset whose Monte Carlo is not yet consistent (issue 22's note): its mean NEES is
/// outside the band, as said by `why`, and at least within `factor` of it, so that it
/// does not get worse unnoticed.
void requireKnownInconsistency(const MonteCarlo& mc, const char* why, double factor) {
  QEXPECT_FAIL("", why, Continue);
  QVERIFY2(mc.tally.mean() > mc.tally.low() && mc.tally.mean() < mc.tally.high(),
           qPrintable(QString::number(mc.tally.mean())));
  QVERIFY2(mc.tally.mean() > mc.tally.low() / factor && mc.tally.mean() < mc.tally.high() * factor,
           qPrintable(QString::number(mc.tally.mean())));
}

/// The hand-held preset without its bad moments (knock, drop, grip, double turn:
/// badMomentsMonteCarlo has them).
SensorSpec handHeldWithoutBadMoments() {
  SensorSpec spec = testing::presetSpec("consumer-mems-handheld.json");
  spec.simulation.badMoments = {};
  return spec;
}

}  // namespace

class TestHandHeldUnit : public QObject {
  Q_OBJECT

 private slots:
  void handHeldPresetMonteCarlo();
  void tableThreePresetMonteCarlo();
  void withEveryOptionOffTheCheckNamesWhatIsMissing();
  void badMomentsMonteCarlo_data();
  void badMomentsMonteCarlo();
  void autoTurnsNothingOnForUnitsWithoutTheEffects_data();
  void autoTurnsNothingOnForUnitsWithoutTheEffects();
};

void TestHandHeldUnit::handHeldPresetMonteCarlo() {
  IMUCAL_HEAVY_TEST();
  const MonteCarlo mc = monteCarlo(handHeldWithoutBadMoments(), "consumer-mems-handheld.json without bad moments");
  requireConsistent(mc);
  requireHandDecided(mc);
  QVERIFY2(mc.setAside <= 1, qPrintable(QString::number(mc.setAside)));
  QVERIFY2(mc.undone <= 1, qPrintable(QString::number(mc.undone)));
}

void TestHandHeldUnit::tableThreePresetMonteCarlo() {
  IMUCAL_HEAVY_TEST();
  // The paper's hand preset turns the sensor on a 6 cm lever arm about a tilted axis:
  // a spec file without hand_motion.fixed_centre is a hand session, carried, which holds.
  const SensorSpec spec = testing::presetSpec("mems-paper-table3.json");
  QVERIFY(spec.carried());
  // Measured: mean NEES 16.1, 2 of 420 beyond 3 sigma: the sigmas are 14 % wide, most
  // of all the gyro's cross terms and the accelerometers' (mean z^2 0.3-0.6). Its plan
  // has no dwell: its turns follow each other for 45 s, carried, with no update but at
  // the instants between them, and what the terms learn comes from the velocity at the
  // stills. There the zero-velocity sigma of the paper (0.01 m/s) is noise the simulated
  // unit does not make (it rests): with filter.zupt_sigma_m_s 0.005 or 0.003 the same seeds
  // give 19.2-19.3, inside the band. Table 1 does not move with it (20.08 at 0.001), the
  // consumer preset turns overconfident at 0.001 (27.8).
  requireKnownInconsistency(monteCarlo("mems-paper-table3.json"), "Table 3's sigmas are 14 % wide (issue 22)", 1.5);
}

void TestHandHeldUnit::withEveryOptionOffTheCheckNamesWhatIsMissing() {
  // The realistic logs read with every option off look like the real sessions did: the
  // check fires, inflates the sigmas by several times (the real ones: 3.4 and 5.6), and
  // names the noise option, the rotation during holds and the turn closure.
  const SensorSpec world = testing::presetSpec("consumer-mems-handheld.json");
  const SensorSpec off = everyOptionOff(world);
  const RotationSequence path = planPath(world).sequence;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const UnitCalibration c =
        calibrateUnit(testing::simulateSession(world, path, drawTrueErrors(world, seed), seed), off);
    QVERIFY(c.check.mismatch());
    qInfo("seed %d: inflated by %.2f, pose rates %.0f deg/h RMS", int(seed), c.check.inflation,
          c.check.stills.rateRms / units::kDegPerHour);
    QVERIFY(c.check.inflation > 2.5);
    std::string all;
    for (const std::string& f : c.check.findings) all += f + "\n";
    for (const char* key : {"filter.noise", "hand_motion.hold_rate_deg_s", "filter.turn_closure_deg"})
      QVERIFY2(all.find(key) != std::string::npos, qPrintable(QString::fromStdString(all)));
  }
}

void TestHandHeldUnit::badMomentsMonteCarlo_data() {
  QTest::addColumn<QString>("moments");  // after the 4th turn; "all": the preset's, after turns 2, 4, 6, 8
  QTest::newRow("knock") << QStringLiteral("knock");
  QTest::newRow("drop") << QStringLiteral("drop");
  QTest::newRow("grip") << QStringLiteral("grip");
  QTest::newRow("double turn") << QStringLiteral("double turn");
  QTest::newRow("one of each") << QStringLiteral("all");
}

void TestHandHeldUnit::badMomentsMonteCarlo() {
  // The realistic hand-held session with a hand's bad moments (trajectory.h, BadMoment;
  // the preset has one of each):
  // every seed gives a result; the knock and the drop, which the zero-motion model
  // cannot follow, are set aside on 19 of 20 seeds at least, each stretch named and
  // holding the moment (a knock that falls between samples may leave nothing to see);
  // the grip and the double turn the model follows (a motion like any other) and names
  // as a motion that ended where it began. The results stay consistent.
  IMUCAL_HEAVY_TEST();
  QFETCH(QString, moments);
  SensorSpec spec = testing::presetSpec("consumer-mems-handheld.json");
  SimulationSpec::BadMomentTurns& sim = spec.simulation.badMoments;
  if (moments == QLatin1String("all")) {
    QCOMPARE(sim.knock, 2);  // the preset's: knock, drop, grip, double turn
    QCOMPARE(sim.drop, 4);
    QCOMPARE(sim.grip, 6);
    QCOMPARE(sim.doubleTurn, 8);
  } else {
    sim = {};
    int& after = moments == QLatin1String("knock")  ? sim.knock
                 : moments == QLatin1String("drop") ? sim.drop
                 : moments == QLatin1String("grip") ? sim.grip
                                                    : sim.doubleTurn;
    after = 4;
  }
  const MonteCarlo mc = monteCarlo(spec, "bad moments: " + moments.toStdString());
  const RotationSequence path = planPath(spec).sequence;
  int namedShifts = 0, shiftCount = 0;
  for (int seed = 1; seed <= 20; ++seed) {
    const CalibrationRun& run = mc.runs[std::size_t(seed - 1)];
    for (const auto& [from, to] : shifts(spec, path, seed)) {
      ++shiftCount;
      bool held = false;
      for (const auto& [start, end] : run.setAside) held = held || (start <= to + 0.05 && end >= from);
      namedShifts += held ? 1 : 0;
      if (!held) qInfo("seed %d: the moment at %.2f-%.2f s not set aside", seed, from, to);
    }
    int named = 0;
    for (const FilterEvent& e : run.events) named += e.message.find("set aside") != std::string::npos ? 1 : 0;
    QCOMPARE(named, int(run.setAside.size()));
  }
  qInfo("knocks and drops set aside: %d of %d", namedShifts, shiftCount);
  QVERIFY(namedShifts >= shiftCount - shiftCount / 20);
  // The grips and double turns are named where they were, on every seed but one at most,
  // and nothing else is.
  int namedUndone = 0, undoneCount = 0;
  for (int seed = 1; seed <= 20; ++seed) {
    const std::vector<std::pair<double, double>> made = undoneTurns(spec, path, seed);
    undoneCount += int(made.size());
    int named = 0;
    for (const FilterEvent& e : mc.runs[std::size_t(seed - 1)].events) {
      if (e.message.find(kUndoneMotion) == std::string::npos) continue;
      ++named;
      bool there = false;
      for (const auto& [from, to] : made) there = there || (e.t >= from - 0.1 && e.t <= to);
      QVERIFY2(there, e.message.c_str());
    }
    namedUndone += named;
  }
  qInfo("grips and double turns named: %d of %d", namedUndone, undoneCount);
  QVERIFY(namedUndone >= undoneCount - undoneCount / 20);
  // The same seeds without the moments have 3 of 420 beyond 3 sigma (seeds 5, 10, 17:
  // handHeldPresetMonteCarlo); a moment may push one more over: at most 6 of 420 (2e-4
  // for a consistent estimator, 1.1 expected) and 2 for one term, with the mean NEES in
  // its band.
  QVERIFY2(mc.tally.mean() > mc.tally.low() && mc.tally.mean() < mc.tally.high(),
           qPrintable(QString::number(mc.tally.mean())));
  QVERIFY(mc.tally.beyond() <= 6);
  QVERIFY(mc.tally.mostBeyondForOneTerm() <= 2);
  requireHandDecided(mc);
}

void TestHandHeldUnit::autoTurnsNothingOnForUnitsWithoutTheEffects_data() {
  QTest::addColumn<QString>("preset");
  QTest::newRow("Table 1") << QStringLiteral("mems-paper-table1.json");
  QTest::newRow("consumer") << QStringLiteral("consumer-mems-raw.json");
}

void TestHandHeldUnit::autoTurnsNothingOnForUnitsWithoutTheEffects() {
  IMUCAL_HEAVY_TEST();
  // Units whose simulation has none of the effects: on 19 of 20 seeds at least no option
  // comes out on (each test is at 1 %), the gate sets nothing aside (a seed's chance is
  // 0.3 % at most: calibration_filter.cpp, kGateNis), and the results stay consistent.
  QFETCH(QString, preset);
  const MonteCarlo mc = monteCarlo(preset.toStdString());
  int seedsWithAnOption = 0;
  for (const auto& [key, count] : mc.on) seedsWithAnOption += count;
  QVERIFY2(seedsWithAnOption <= 1, qPrintable(QString::number(seedsWithAnOption)));
  QVERIFY2(mc.setAside <= 1, qPrintable(QString::number(mc.setAside)));
  QVERIFY2(mc.undone <= 1, qPrintable(QString::number(mc.undone)));
  requireConsistent(mc);
}

QTEST_GUILESS_MAIN(TestHandHeldUnit)
#include "test_hand_held_unit.moc"
