// The noise file of `imucal noise` (io/noise_json.h): every figure in the spec's units,
// the spec's fields ready to merge, Kalibr's four numbers and their reading back with
// the errors it gives; and on the two real sessions' first still periods, the figures
// beside the model check's own reading at 1 s (the figures themselves against closed
// forms: test_noise_figures).
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <functional>

#include "imucal/calibration/unit_calibration.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/input_error.h"
#include "imucal/io/noise_json.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/model/units.h"
#include "imucal/signal/still_noise.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/sim/trajectory.h"
#include "shared_data.h"

using namespace imucal;

namespace {

/// 20 min of a still consumer unit at 100 Hz, its noise the spec's.
NoiseReport simulatedStillNoise() {
  SensorSpec spec = SensorSpec::defaults();
  spec.gyro.arw = 0.3 * units::kDegPerSqrtHour;
  spec.accel.vrw = 300.0 * units::kMicroGPerSqrtHz;
  Trajectory still(siteOf(spec), levelAttitude(0.0));
  still.addStill(1200.0);
  SimulationOptions options;
  options.seed = 4;
  NoiseAnalyzer analyzer;
  for (const ImuSample& s : ImuSimulator(still, spec, ErrorTerms{}, options).remaining()) analyzer.push(s);
  return analyzer.finish();
}

QString writeText(const QTemporaryDir& dir, const char* name, const QByteArray& text) {
  const QString path = dir.filePath(QLatin1String(name));
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(path));
  f.write(text);
  return path;
}

}  // namespace

class TestNoiseJson : public QObject {
  Q_OBJECT
 private slots:
  void figuresInTheSpecsUnits();
  void kalibrNoiseReadsBack();
  void badNoiseFileIsRefused();
  void wholeFileReadsBack();
  void badWholeFileIsRefused();
  void realSessionsFirstStills_data();
  void realSessionsFirstStills();
};

void TestNoiseJson::figuresInTheSpecsUnits() {
  const NoiseReport report = simulatedStillNoise();
  const QJsonObject o =
      QJsonDocument::fromJson(io::noiseReportJson(report, {"still.csv", "consumer", std::nullopt})).object();
  QCOMPARE(o.value(QStringLiteral("generator")).toString(), QStringLiteral("imucal noise"));
  QCOMPARE(o.value(QStringLiteral("samples")).toDouble(), double(report.samples));
  // Each axis's figure as the report has it, in the spec's unit; white noise measured.
  const QJsonObject gx = o.value(QStringLiteral("gyro")).toObject().value(QStringLiteral("x")).toObject();
  const QJsonObject arw = gx.value(QStringLiteral("arw_deg_sqrt_h")).toObject();
  QCOMPARE(arw.value(QStringLiteral("status")).toString(), QStringLiteral("measured"));
  QCOMPARE(arw.value(QStringLiteral("value")).toDouble(), report.channels[0].white.value / units::kDegPerSqrtHour);
  QVERIFY(std::abs(arw.value(QStringLiteral("value")).toDouble() - 0.3) < 0.05);
  const QJsonObject az = o.value(QStringLiteral("accel")).toObject().value(QStringLiteral("z")).toObject();
  QCOMPARE(az.value(QStringLiteral("vrw_ug_sqrt_hz")).toObject().value(QStringLiteral("value")).toDouble(),
           report.channels[5].white.value / units::kMicroGPerSqrtHz);
  QVERIFY(gx.value(QStringLiteral("allan_deviation")).toObject().value(QStringLiteral("deg_h")).toArray().size() > 20);
  // The spec's keys, RMS over the axes; Kalibr's in SI.
  const QJsonObject spec = o.value(QStringLiteral("spec_noise")).toObject();
  QCOMPARE(spec.value(QStringLiteral("gyro")).toObject().value(QStringLiteral("arw_deg_sqrt_h")).toDouble(),
           report.whiteRms(0) / units::kDegPerSqrtHour);
  const QJsonObject kalibr = o.value(QStringLiteral("kalibr")).toObject();
  QCOMPARE(kalibr.value(QStringLiteral("gyroscope_noise_density")).toDouble(), report.whiteRms(0));
  QCOMPARE(kalibr.value(QStringLiteral("accelerometer_noise_density")).toDouble(), report.whiteRms(1));
}

void TestNoiseJson::kalibrNoiseReadsBack() {
  const NoiseReport report = simulatedStillNoise();
  QTemporaryDir dir;
  const QString path = writeText(dir, "n.json", io::noiseReportJson(report, {"still.csv", "consumer", std::nullopt}));
  const io::KalibrNoise written = io::kalibrNoiseOf(report);
  const io::KalibrNoise read = io::readKalibrNoise(path.toStdString());
  QCOMPARE(read.gyroNoiseDensity, written.gyroNoiseDensity);
  QCOMPARE(read.gyroRandomWalk, written.gyroRandomWalk);
  QCOMPARE(read.accelNoiseDensity, written.accelNoiseDensity);
  QCOMPARE(read.accelRandomWalk, written.accelRandomWalk);
  QCOMPARE(read.updateRate, report.sampleRate);
  QVERIFY(std::abs(read.updateRate - 100.0) < 1e-9);
}

void TestNoiseJson::badNoiseFileIsRefused() {
  QTemporaryDir dir;
  const struct {
    const char* text;
    const char* says;
  } cases[] = {
      {"{\"generator\": \"imucal calibrate\"}", "kalibr: missing: not a noise file of imucal noise"},
      {"{\"sample_rate_hz\": 100,\n \"kalibr\": {\"gyroscope_noise_density\": -1}}",
       "kalibr.gyroscope_noise_density: must be a number >= 0"},
  };
  for (const auto& c : cases) {
    const QString path = writeText(dir, "bad.json", c.text);
    try {
      io::readKalibrNoise(path.toStdString());
      QFAIL(c.text);
    } catch (const io::InputError& e) {
      QVERIFY2(QString::fromUtf8(e.what()).contains(QLatin1String(c.says)), e.what());
      QVERIFY2(QString::fromUtf8(e.what()).contains(path), e.what());
    }
  }
}

/// Whether two figures agree to `tolerance` of their size.
void compareFigure(const NoiseFigure& read, const NoiseFigure& written, double tolerance) {
  QCOMPARE(int(read.status), int(written.status));
  for (const auto& [r, w] : {std::pair{read.value, written.value}, std::pair{read.lower, written.lower},
                             std::pair{read.upper, written.upper}, std::pair{read.tauFrom, written.tauFrom},
                             std::pair{read.tauTo, written.tauTo}})
    QVERIFY2(std::isinf(w) ? r == w : std::abs(r - w) <= tolerance * std::abs(w), qPrintable(QString::number(r)));
}

void TestNoiseJson::wholeFileReadsBack() {
  const NoiseReport report = simulatedStillNoise();
  QTemporaryDir dir;
  const QString path = writeText(dir, "n.json",
                                 io::noiseReportJson(report, {"log.csv", "consumer", std::make_pair(1.5, 61.25)}));
  const io::NoiseFile file = io::readNoiseFile(path.toStdString());
  QCOMPARE(file.report.samples, report.samples);
  QCOMPARE(file.report.gaps, report.gaps);
  QCOMPARE(file.report.sampleRate, report.sampleRate);
  QCOMPARE(file.report.duration, report.duration);
  QCOMPARE(file.source.log, std::string("log.csv"));
  QVERIFY(file.source.stillPeriod && file.source.stillPeriod->first == 1.5 && file.source.stillPeriod->second == 61.25);
  // Written in the spec's units, read back in SI: to a few roundings of the unit.
  const double tolerance = 1e-14;
  for (std::size_t ch = 0; ch < 6; ++ch) {
    const ChannelNoise &r = file.report.channels[ch], &w = report.channels[ch];
    compareFigure(r.white, w.white, tolerance);
    compareFigure(r.instability, w.instability, tolerance);
    compareFigure(r.randomWalk, w.randomWalk, tolerance);
    QCOMPARE(r.floorTau, w.floorTau);
    QCOMPARE(r.curve.points.size(), w.curve.points.size());
    for (std::size_t k = 0; k < w.curve.points.size(); ++k) {
      const AllanPoint &a = r.curve.points[k], &b = w.curve.points[k];
      QCOMPARE(a.tau, b.tau);
      QVERIFY(std::abs(a.adev - b.adev) <= tolerance * b.adev);
      QVERIFY(std::abs(a.lower - b.lower) <= tolerance * b.lower);
      QVERIFY(std::isinf(b.upper) ? std::isinf(a.upper) : std::abs(a.upper - b.upper) <= tolerance * b.upper);
    }
  }
  QCOMPARE(file.report.whiteRms(0), report.whiteRms(0));
}

void TestNoiseJson::badWholeFileIsRefused() {
  QTemporaryDir dir;
  const NoiseReport report = simulatedStillNoise();
  const QJsonObject good =
      QJsonDocument::fromJson(io::noiseReportJson(report, {"still.csv", "consumer", std::nullopt})).object();
  // Each case changes one key of a good file.
  const auto edited = [&](const std::function<void(QJsonObject&)>& edit) {
    QJsonObject o = good;
    edit(o);
    return QJsonDocument(o).toJson();
  };
  const auto axis = [](QJsonObject& o, const char* sensor, const std::function<void(QJsonObject&)>& edit) {
    QJsonObject s = o.value(QLatin1String(sensor)).toObject(), x = s.value(QStringLiteral("x")).toObject();
    edit(x);
    s.insert(QStringLiteral("x"), x);
    o.insert(QLatin1String(sensor), s);
  };
  const struct {
    QByteArray text;
    const char* says;
  } cases[] = {
      {edited([](QJsonObject& o) { o.insert(QStringLiteral("generator"), QStringLiteral("imucal calibrate")); }),
       "generator: must be \"imucal noise\""},
      {edited([](QJsonObject& o) { o.insert(QStringLiteral("samples"), 2.5); }), "samples: must be a whole number"},
      {edited([&](QJsonObject& o) {
         axis(o, "gyro", [](QJsonObject& x) {
           QJsonObject f = x.value(QStringLiteral("arw_deg_sqrt_h")).toObject();
           f.insert(QStringLiteral("status"), QStringLiteral("guessed"));
           x.insert(QStringLiteral("arw_deg_sqrt_h"), f);
         });
       }),
       "gyro.x.arw_deg_sqrt_h.status: must be \"measured\""},
      {edited([&](QJsonObject& o) {
         axis(o, "accel", [](QJsonObject& x) {
           QJsonObject c = x.value(QStringLiteral("allan_deviation")).toObject();
           QJsonArray ug = c.value(QStringLiteral("ug")).toArray();
           ug.removeLast();
           c.insert(QStringLiteral("ug"), ug);
           x.insert(QStringLiteral("allan_deviation"), c);
         });
       }),
       "accel.x.allan_deviation: its arrays must be as long as tau_s"},
      {edited([&](QJsonObject& o) { axis(o, "accel", [](QJsonObject& x) { x.remove(QStringLiteral("floor_tau_s")); }); }),
       "accel.x.floor_tau_s: must be a number >= 0"},
  };
  for (const auto& c : cases) {
    const QString path = writeText(dir, "bad.json", c.text);
    try {
      io::readNoiseFile(path.toStdString());
      QFAIL(c.says);
    } catch (const io::InputError& e) {
      QVERIFY2(QString::fromUtf8(e.what()).contains(QLatin1String(c.says)), e.what());
      QVERIFY2(QString::fromUtf8(e.what()).contains(path), e.what());
    }
  }
}

void TestNoiseJson::realSessionsFirstStills_data() {
  QTest::addColumn<QString>("folder");
  QTest::addColumn<QString>("log");
  QTest::addColumn<QString>("spec");
  QTest::newRow("Ferraris") << "imucal-ferraris-session" << "example_ferraris_session.csv"
                            << "ferraris-session-spec.json";
  QTest::newRow("MPU-6050") << "mpu6050-free-poses" << "example_data_calibration.csv" << "mpu6050-session-spec.json";
}

void TestNoiseJson::realSessionsFirstStills() {
  // The figures of the still where the filter starts, and the model check's reading of
  // the same samples (the Allan deviation at 1 s alone, where the white figure is the
  // -1/2 line over the decade around it): that reading lies within the axes' 95 %
  // intervals, RMS over the axes.
  QFETCH(QString, folder);
  QFETCH(QString, log);
  QFETCH(QString, spec);
  IMUCAL_REQUIRE_SHARED_DATA("imucal-ferraris-session");
  IMUCAL_REQUIRE_SHARED_DATA("mpu6050-free-poses");
  const SensorSpec s = io::readSensorSpec(QStringLiteral(IMUCAL_TEST_DATA_DIR "/%1").arg(spec).toStdString());
  const io::ImuLog l =
      io::readImuLog(QStringLiteral(IMUCAL_SHARED_DATA_DIR "/%1/%2").arg(folder, log).toStdString(), s);
  const StillPeriod still = filterStartPeriod(l.samples, s);
  const NoiseReport report = noiseOfSamples(l.samples, still.first, still.last + 1);
  const StillNoise check = measureStillNoise(l.samples, still.first, still.last + 1);
  QVERIFY(check.measured);
  for (int sensor = 0; sensor < 2; ++sensor) {
    double lower = 0.0, upper = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      const NoiseFigure& white = report.channels[std::size_t(3 * sensor + axis)].white;
      QVERIFY(white.measured());
      lower += white.lower * white.lower / 3.0;
      upper += white.upper * white.upper / 3.0;
    }
    const double reading = sensor == 0 ? check.gyroDensity : check.accelDensity;
    const double unit = sensor == 0 ? units::kDegPerSqrtHour : units::kMicroGPerSqrtHz;
    qInfo("%s %s: white %.4g [%.4g, %.4g], the model check's reading %.4g (%s)", qPrintable(folder),
          sensor == 0 ? "gyro" : "accel", report.whiteRms(sensor) / unit, std::sqrt(lower) / unit,
          std::sqrt(upper) / unit, reading / unit, sensor == 0 ? "deg/sqrt(h)" : "ug/sqrt(Hz)");
    QVERIFY(reading > std::sqrt(lower) && reading < std::sqrt(upper));
  }
}

QTEST_GUILESS_MAIN(TestNoiseJson)
#include "test_noise_json.moc"
