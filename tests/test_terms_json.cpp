// Result, truth and discrete-calibration files (DESIGN.md section 9).

#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>
#include <limits>
#include <random>

#include "imucal/io/terms_json.h"
#include "test_support.h"

using imucal::kBaseTermCount;
using imucal::kGSensitivityOffset;
using imucal::kTermCount;
using imucal::kTermNames;
using imucal::TermVector;
using namespace imucal::io;

namespace {

QByteArray termName(int i) {
  return QByteArray(kTermNames[i].data(), static_cast<int>(kTermNames[i].size()));
}

/// A terms file with one member per line: line 2 is "units", line 3 "terms", term i on
/// line 4 + i. `entry` replaces the line of term `index` (empty: leave the term out).
QByteArray termsFileText(int index = -1, const QByteArray& entry = {},
                         const QByteArray& units = "\"units\": \"SI\",", int count = kBaseTermCount) {
  QByteArrayList entries;
  for (int i = 0; i < count; ++i) {
    const QByteArray line =
        i == index ? entry
                   : "\"" + termName(i) + "\": {\"value\": " + QByteArray::number(i + 1) +
                         "e-4, \"sigma\": " + QByteArray::number(i + 1) + "e-6}";
    if (!line.isEmpty()) entries << "    " + line;
  }
  return "{\n  " + units + "\n  \"terms\": {\n" + entries.join(",\n") + "\n  }\n}\n";
}

}  // namespace

class TestTermsJson : public QObject {
  Q_OBJECT

 private:
  imucal::io::testing::FixtureFolder dir_;


  static TermsFile randomTerms(bool withSigma) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    TermsFile terms;
    for (int i = 0; i < kBaseTermCount; ++i)
      terms.value(i) = uniform(random) * std::pow(10.0, -2 - i % 5);
    if (withSigma) terms.sigma = terms.value.cwiseAbs() / 3.0;
    return terms;
  }

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void readsAWellFormedFile() {
    const TermsFile terms = readTermsFile(dir_.write(QStringLiteral("good.json"), termsFileText()));
    QVERIFY(terms.sigma.has_value());
    for (int i = 0; i < kBaseTermCount; ++i) {
      QCOMPARE(terms.value(i), (i + 1) * 1e-4);
      QCOMPARE((*terms.sigma)(i), (i + 1) * 1e-6);
    }
    QVERIFY(terms.extra.isEmpty());
  }

  void readsTermsInAnyOrderWithExtraKeys() {
    QByteArray text = "{\"log\": \"session.csv\", \"terms\": {";
    for (int i = kBaseTermCount - 1; i >= 0; --i)
      text += "\"" + termName(i) + "\": {\"value\": " + QByteArray::number(i) + "}" +
              (i > 0 ? "," : "");
    text += "}, \"units\": \"SI\", \"samples\": 42}";
    const TermsFile terms = readTermsFile(dir_.write(QStringLiteral("any-order.json"), text));
    QVERIFY(!terms.sigma.has_value());
    for (int i = 0; i < kBaseTermCount; ++i) QCOMPARE(terms.value(i), static_cast<double>(i));
    QCOMPARE(terms.extra.value(QStringLiteral("log")).toString(), QStringLiteral("session.csv"));
    QCOMPARE(terms.extra.value(QStringLiteral("samples")).toInt(), 42);
    QCOMPARE(terms.extra.size(), 2);
  }

  void rejectsMalformedFiles_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("reason");
    QTest::newRow("missing term") << termsFileText(13) << 3 << "terms.Kgyz"
                                  << "missing term";
    QTest::newRow("units not SI") << termsFileText(-1, {}, "\"units\": \"deg\",") << 2 << "units"
                                  << "must be \"SI\"";
    QTest::newRow("units missing") << termsFileText(-1, {}, "") << 0 << "units"
                                   << "must be \"SI\"";
    QTest::newRow("NaN") << termsFileText(4, "\"Bay\": {\"value\": NaN}") << 8 << ""
                         << "JSON syntax error";
    QTest::newRow("null value") << termsFileText(4, "\"Bay\": {\"value\": null}") << 8
                                << "terms.Bay.value"
                                << "must be a finite number";
    QTest::newRow("text value") << termsFileText(4, "\"Bay\": {\"value\": \"1e-3\"}") << 8
                                << "terms.Bay.value"
                                << "must be a finite number";
    QTest::newRow("value missing")
        << termsFileText(20, "\"Kazz\": {\"sigma\": 1e-6}") << 24 << "terms.Kazz.value"
        << "missing";
    QTest::newRow("negative sigma")
        << termsFileText(0, "\"Bgx\": {\"value\": 1e-5, \"sigma\": -1e-6}") << 4
        << "terms.Bgx.sigma"
        << "must not be negative";
    QTest::newRow("sigma on some terms only")
        << termsFileText(9, "\"Kgxy\": {\"value\": 1e-5}") << 13 << "terms.Kgxy.sigma"
        << "give a sigma for all terms or none";
    QTest::newRow("term not an object") << termsFileText(1, "\"Bgy\": 1e-5") << 5 << "terms.Bgy"
                                        << "must be an object";
    QTest::newRow("unknown term") << termsFileText(2, "\"Bgq\": {\"value\": 1e-5, \"sigma\": 1e-6}")
                                  << 6 << "terms.Bgq"
                                  << "unknown term 'Bgq'; the terms are Bgx Bgy Bgz";
    QTest::newRow("some g-sensitivity terms only")
        << termsFileText(26, {}, "\"units\": \"SI\",", kTermCount) << 3 << "terms.Gzy"
        << "missing, while Gzz is given: give all nine g-sensitivity terms (Gxx ... Gzz) or none";
    QTest::newRow("terms not an object")
        << QByteArray("{\n\"units\": \"SI\",\n\"terms\": [1, 2]\n}") << 3 << "terms"
        << "must be an object";
  }

  void rejectsMalformedFiles() {
    QFETCH(QByteArray, content);
    QFETCH(int, line);
    QFETCH(QString, field);
    QFETCH(QString, reason);
    IMUCAL_VERIFY_INPUT_ERROR(readTermsFile(dir_.write(QStringLiteral("bad.json"), content)), line,
                              field, reason);
  }

  void roundTripsAResult() {
    TermsFile terms = randomTerms(true);
    terms.extra.insert(QStringLiteral("log"), QStringLiteral("session \"1\".csv"));
    terms.extra.insert(QStringLiteral("filter"),
                       QJsonObject{{QStringLiteral("diverged"), false},
                                   {QStringLiteral("nis"), QJsonArray{1.25, 3.5}}});
    const std::string path = dir_.path(QStringLiteral("result.json"));
    writeTermsFile(path, terms);
    const TermsFile read = readTermsFile(path);
    QCOMPARE(read.value, terms.value);  // shortest round-trip form: the same doubles
    QVERIFY(read.sigma.has_value());
    QCOMPARE(*read.sigma, *terms.sigma);
    QCOMPARE(read.extra, terms.extra);
  }

  void roundTripsGSensitivity() {
    // 30 terms where G is not zero; the file then has all nine and reads back as 30.
    TermsFile terms = randomTerms(true);
    for (int i = kGSensitivityOffset; i < kTermCount; ++i) {
      terms.value(i) = 1e-4 * (i - 25);
      (*terms.sigma)(i) = 3e-5;
    }
    const std::string path = dir_.path(QStringLiteral("g.json"));
    writeTermsFile(path, terms);
    const TermsFile read = readTermsFile(path);
    QCOMPARE(read.termCount, kTermCount);
    QCOMPARE(read.value, terms.value);
    QCOMPARE(*read.sigma, *terms.sigma);
    // Without G the file is as it was: 21 terms, no G key.
    writeTermsFile(path, randomTerms(true));
    QCOMPARE(readTermsFile(path).termCount, kBaseTermCount);
    QFile file(QString::fromStdString(path));
    QVERIFY(file.open(QIODevice::ReadOnly));
    QVERIFY(!file.readAll().contains("Gxx"));
  }

  void roundTripsATruthWithoutSigma() {
    const TermsFile terms = randomTerms(false);
    const std::string path = dir_.path(QStringLiteral("truth.json"));
    writeTermsFile(path, terms);
    const TermsFile read = readTermsFile(path);
    QCOMPARE(read.value, terms.value);
    QVERIFY(!read.sigma.has_value());
  }

  void writesTermsInStateOrder() {
    const std::string path = dir_.path(QStringLiteral("ordered.json"));
    writeTermsFile(path, randomTerms(true));
    QFile file(QString::fromStdString(path));
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray text = file.readAll();
    QVERIFY(text.startsWith(
        "{\n    \"units\": \"SI\",\n    \"terms\": {\n        \"Bgx\": {\"value\": "));
    qsizetype previous = -1;
    for (int i = 0; i < kBaseTermCount; ++i) {
      const QByteArray quoted = "\"" + termName(i) + "\"";
      const qsizetype at = text.indexOf(quoted);
      QVERIFY2(at > previous, kTermNames[i].data());
      previous = at;
    }
  }

  void refusesToWriteANonFiniteValue() {
    TermsFile terms = randomTerms(true);
    terms.value(5) = std::numeric_limits<double>::quiet_NaN();
    const std::string path = dir_.path(QStringLiteral("nan.json"));
    IMUCAL_VERIFY_INPUT_ERROR(writeTermsFile(path, terms), 0, "terms.Baz.value",
                              "not a finite number");
    QVERIFY(!QFile::exists(QString::fromStdString(path)));
  }

  void rejectsAMissingFile() {
    IMUCAL_VERIFY_INPUT_ERROR(
        readTermsFile(dir_.path(QStringLiteral("none.json"))), 0, "",
        "cannot read");
  }
};

QTEST_GUILESS_MAIN(TestTermsJson)
#include "test_terms_json.moc"
