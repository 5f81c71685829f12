// Display units: each factor against its defining value, and SI round trips.
#include <QtTest>
#include <cmath>

#include "imucal/model/units.h"

using namespace imucal;

class TestUnits : public QObject {
  Q_OBJECT
 private slots:
  void factorMatchesDefinition_data();
  void factorMatchesDefinition();
  void roundTripIsExact_data();
  void roundTripIsExact();
  void unknownKeyIsRejected();
  void keysAreUnique();
};

void TestUnits::factorMatchesDefinition_data() {
  QTest::addColumn<QString>("key");
  QTest::addColumn<double>("siValueOfOne");
  // Reference values written out, not computed with the factors under test.
  QTest::newRow("deg/h") << "deg_h" << 4.8481368110953599e-06;
  QTest::newRow("deg/s") << "deg_s" << 1.7453292519943295e-02;
  QTest::newRow("mg") << "mg" << 9.80665e-03;
  QTest::newRow("ug") << "ug" << 9.80665e-06;
  QTest::newRow("g") << "g" << 9.80665;
  QTest::newRow("ppm") << "ppm" << 1e-06;
  QTest::newRow("arcsec") << "arcsec" << 4.8481368110953599e-06;
  QTest::newRow("arcmin") << "arcmin" << 2.9088820866572160e-04;
  QTest::newRow("deg/sqrt(h)") << "deg_sqrt_h" << 2.9088820866572160e-04;
  QTest::newRow("ug/sqrt(Hz)") << "ug_sqrt_hz" << 9.80665e-06;
  QTest::newRow("ms") << "ms" << 1e-3;
}

void TestUnits::factorMatchesDefinition() {
  QFETCH(QString, key);
  QFETCH(double, siValueOfOne);
  const auto unit = units::unitByKey(key.toStdString());
  QVERIFY(unit.has_value());
  QVERIFY2(std::abs(units::toSi(1.0, *unit) - siValueOfOne) <= 1e-15 * siValueOfOne,
           qPrintable(QString::number(units::toSi(1.0, *unit), 'g', 17)));
}

void TestUnits::roundTripIsExact_data() {
  QTest::addColumn<QString>("key");
  for (const auto& u : units::allUnits())
    QTest::newRow(std::string(u.key).c_str()) << QString::fromUtf8(u.key.data(), int(u.key.size()));
}

void TestUnits::roundTripIsExact() {
  // Display -> SI -> display gives back, to the last bit, every value with up to six
  // significant digits (what people type and tables print); for any double it gives
  // a value with the same SI value (toSi cannot tell them apart).
  QFETCH(QString, key);
  const units::Unit unit = *units::unitByKey(key.toStdString());
  for (int digits = -6; digits <= 6; ++digits)
    for (int mantissa = -999999; mantissa <= 999999; mantissa += 7919) {
      const double x = std::stod(std::to_string(mantissa) + "e" + std::to_string(digits - 5));
      const double back = units::fromSi(units::toSi(x, unit), unit);
      QVERIFY2(back == x, qPrintable(QStringLiteral("%1 -> %2").arg(x, 0, 'g', 17).arg(back, 0, 'g', 17)));
    }
  double x = 1e-3;
  for (int i = 0; i < 2000; ++i, x *= 1.0123) {
    const double si = units::toSi(x, unit);
    QCOMPARE(units::toSi(units::fromSi(si, unit), unit), si);
  }
}

void TestUnits::unknownKeyIsRejected() {
  QVERIFY(!units::unitByKey("furlong_fortnight").has_value());
  QVERIFY(!units::unitByKey("").has_value());
}

void TestUnits::keysAreUnique() {
  const auto& all = units::allUnits();
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j) QVERIFY(all[i].key != all[j].key);
}

QTEST_GUILESS_MAIN(TestUnits)
#include "test_units.moc"
