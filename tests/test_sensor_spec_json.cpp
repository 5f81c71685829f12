// The sensor spec file (DESIGN.md section 9): units in keys, defaults, bad input.

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <functional>

#include "imucal/io/sensor_spec_json.h"
#include "imucal/model/units.h"
#include "test_support.h"

using imucal::SensorSpec;
using namespace imucal::io;
namespace units = imucal::units;

using SpecField = std::function<double(const SensorSpec&)>;
Q_DECLARE_METATYPE(SpecField)

namespace {

SensorSpec parse(const QByteArray& json) { return parseSensorSpec(json, "spec.json"); }

std::string presetPath(const char* name) {
  return std::string(IMUCAL_SOURCE_DIR) + "/resources/presets/" + name;
}

/// Every number of a spec, named, for comparing two specs.
std::vector<std::pair<QString, double>> numbersOf(const SensorSpec& s) {
  std::vector<std::pair<QString, double>> n = {
      {QStringLiteral("gyro.bias"), s.gyro.bias},
      {QStringLiteral("gyro.scale"), s.gyro.scale},
      {QStringLiteral("gyro.nonorth"), s.gyro.nonorth},
      {QStringLiteral("gyro.arw"), s.gyro.arw},
      {QStringLiteral("gyro.biasInstability"), s.gyro.biasInstability},
      {QStringLiteral("gyro.biasCorrelationTime"), s.gyro.biasCorrelationTime},
      {QStringLiteral("gyro.quantization"), s.gyro.quantization},
      {QStringLiteral("gyro.range"), s.gyro.range},
      {QStringLiteral("accel.bias"), s.accel.bias},
      {QStringLiteral("accel.scale"), s.accel.scale},
      {QStringLiteral("accel.nonorth"), s.accel.nonorth},
      {QStringLiteral("accel.vrw"), s.accel.vrw},
      {QStringLiteral("accel.biasInstability"), s.accel.biasInstability},
      {QStringLiteral("accel.biasCorrelationTime"), s.accel.biasCorrelationTime},
      {QStringLiteral("accel.quantization"), s.accel.quantization},
      {QStringLiteral("accel.range"), s.accel.range},
      {QStringLiteral("sampleRate"), s.sampleRate},
      {QStringLiteral("site.latitude"), s.site.latitude},
      {QStringLiteral("site.height"), s.site.height},
      {QStringLiteral("site.heading"), s.site.heading},
      {QStringLiteral("filter.zuptSigma"), s.filter.zuptSigma},
      {QStringLiteral("filter.positionSigma"), s.filter.positionSigma},
      {QStringLiteral("filter.turningSigmaFactor"), s.filter.turningSigmaFactor},
      {QStringLiteral("plan.rotationRate"), s.plan.rotationRate},
      {QStringLiteral("plan.rotationAngle"), s.plan.rotationAngle},
      {QStringLiteral("plan.dwell"), s.plan.dwell},
      {QStringLiteral("plan.initialStill"), s.plan.initialStill},
      {QStringLiteral("plan.finalStill"), s.plan.finalStill},
      {QStringLiteral("plan.targetObservability"), s.plan.targetObservability},
      {QStringLiteral("plan.maxRotations"), s.plan.maxRotations},
      {QStringLiteral("handMotion.axisError"), s.handMotion.axisError},
      {QStringLiteral("handMotion.rateUnevenness"), s.handMotion.rateUnevenness},
      {QStringLiteral("plan.targetSigma.gyroBias"), s.plan.targetSigma.gyroBias},
      {QStringLiteral("plan.targetSigma.gyroScale"), s.plan.targetSigma.gyroScale},
      {QStringLiteral("plan.targetSigma.gyroNonorth"), s.plan.targetSigma.gyroNonorth},
      {QStringLiteral("plan.targetSigma.accelBias"), s.plan.targetSigma.accelBias},
      {QStringLiteral("plan.targetSigma.accelScale"), s.plan.targetSigma.accelScale},
      {QStringLiteral("plan.targetSigma.accelNonorth"), s.plan.targetSigma.accelNonorth},
  };
  const std::vector<std::pair<QString, Eigen::Vector3d>> vectors = {
      {QStringLiteral("filter.attitudeSigma"), s.filter.attitudeSigma},
      {QStringLiteral("raw.gyroScale"), s.raw.gyroScale},
      {QStringLiteral("raw.gyroOffset"), s.raw.gyroOffset},
      {QStringLiteral("raw.accelScale"), s.raw.accelScale},
      {QStringLiteral("raw.accelOffset"), s.raw.accelOffset},
      {QStringLiteral("handMotion.leverArm"), s.handMotion.leverArm},
  };
  for (const auto& [name, v] : vectors)
    for (int i = 0; i < 3; ++i)
      n.emplace_back(name + QLatin1Char('[') + QString::number(i) + QLatin1Char(']'), v(i));
  return n;
}

/// The first number that differs by more than 1e-12 relative, or an empty string.
QString firstDifference(const SensorSpec& a, const SensorSpec& b) {
  const auto na = numbersOf(a);
  const auto nb = numbersOf(b);
  for (std::size_t i = 0; i < na.size(); ++i)
    if (std::abs(na[i].second - nb[i].second) > 1e-12 * std::max(1e-300, std::abs(na[i].second)))
      return na[i].first + QStringLiteral(": %1 vs %2")
                               .arg(na[i].second, 0, 'g', 17)
                               .arg(nb[i].second, 0, 'g', 17);
  return {};
}

}  // namespace

class TestSensorSpecJson : public QObject {
  Q_OBJECT

 private slots:
  void formatsInputErrors_data() {
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("expected");
    QTest::newRow("line and field") << 3 << "gyro.bias_deg_h"
                                    << "s.json:3: gyro.bias_deg_h: bad";
    QTest::newRow("no line") << 0 << "gyro"
                             << "s.json: gyro: bad";
    QTest::newRow("no field") << 7 << ""
                              << "s.json:7: bad";
    QTest::newRow("neither") << 0 << ""
                             << "s.json: bad";
  }

  void formatsInputErrors() {
    QFETCH(int, line);
    QFETCH(QString, field);
    QFETCH(QString, expected);
    const InputError error("s.json", line, field.toStdString(), "bad");
    QCOMPARE(QString::fromUtf8(error.what()), expected);
    QCOMPARE(error.line(), line);
    QCOMPARE(QString::fromStdString(error.reason()), QStringLiteral("bad"));
  }

  void readsThePaperTable1Preset() {
    const SensorSpec spec = readSensorSpec(presetPath("mems-paper-table1.json"));
    QCOMPARE(QString::fromStdString(spec.name), QStringLiteral("MEMS simulation (paper Table 1)"));
    // DESIGN.md section 9's example is also the defaults.
    QCOMPARE(firstDifference(spec, SensorSpec::defaults()), QString());
  }

  void readsThePaperTable3Preset() {
    const SensorSpec spec = readSensorSpec(presetPath("mems-paper-table3.json"));
    QCOMPARE(QString::fromStdString(spec.name),
             QStringLiteral("MEMS hand calibration (paper Table 3)"));
    QCOMPARE(spec.gyro.bias, 40.0 * units::kDegPerHour);
    QCOMPARE(spec.accel.bias, SensorSpec::defaults().accel.bias);
    QCOMPARE(spec.sampleRate, 400.0);
    QCOMPARE(spec.plan.rotationRate, 30.0 * units::kDegPerSecond);
    QCOMPARE(spec.plan.initialStill, 90.0);
    QCOMPARE(spec.plan.finalStill, 90.0);
    QCOMPARE(spec.plan.maxRotations, 50);
    QCOMPARE(spec.filter.turningSigmaFactor, 10.0);
    QCOMPARE(spec.handMotion.axisError, 3.0 * units::kDeg);
    QCOMPARE(spec.handMotion.rateUnevenness, 0.2);
    QCOMPARE(spec.handMotion.leverArm, Eigen::Vector3d(0.05, 0.03, 0.02));
  }

  void missingKeysTakeTheDefaults() {
    const SensorSpec spec = parse("{\"gyro\": {\"bias_deg_h\": 5}}");
    SensorSpec expected = SensorSpec::defaults();
    expected.gyro.bias = 5.0 * units::kDegPerHour;
    QCOMPARE(firstDifference(spec, expected), QString());
    QCOMPARE(spec.name, expected.name);
    QVERIFY(spec.log.columns.empty());
  }

  void convertsDisplayUnits_data() {
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<SpecField>("field");
    QTest::addColumn<double>("expected");
    QTest::newRow("gyro bias deg/h")
        << QByteArray("{\"gyro\": {\"bias_deg_h\": 36}}")
        << SpecField([](const SensorSpec& s) { return s.gyro.bias; }) << 36.0 * units::kDegPerHour;
    QTest::newRow("gyro non-orthogonality arcsec")
        << QByteArray("{\"gyro\": {\"nonorth_arcsec\": 3600}}")
        << SpecField([](const SensorSpec& s) { return s.gyro.nonorth; }) << units::kDeg;
    QTest::newRow("ARW deg/sqrt(h)") << QByteArray("{\"gyro\": {\"arw_deg_sqrt_h\": 0.6}}")
                                     << SpecField([](const SensorSpec& s) { return s.gyro.arw; })
                                     << 0.6 * units::kDegPerSqrtHour;
    QTest::newRow("gyro range deg/s") << QByteArray("{\"gyro\": {\"range_deg_s\": 2000}}")
                                      << SpecField([](const SensorSpec& s) { return s.gyro.range; })
                                      << 2000.0 * units::kDegPerSecond;
    QTest::newRow("accel scale ppm")
        << QByteArray("{\"accel\": {\"scale_ppm\": 150}}")
        << SpecField([](const SensorSpec& s) { return s.accel.scale; }) << 150e-6;
    QTest::newRow("VRW ug/sqrt(Hz)")
        << QByteArray("{\"accel\": {\"vrw_ug_sqrt_hz\": 60}}")
        << SpecField([](const SensorSpec& s) { return s.accel.vrw; }) << 60.0 * units::kMicroG;
    QTest::newRow("accel bias instability ug")
        << QByteArray("{\"accel\": {\"bias_instability_ug\": 40}}")
        << SpecField([](const SensorSpec& s) { return s.accel.biasInstability; })
        << 40.0 * units::kMicroG;
    QTest::newRow("accel range g")
        << QByteArray("{\"accel\": {\"range_g\": 16}}")
        << SpecField([](const SensorSpec& s) { return s.accel.range; }) << 16.0 * units::kG;
    QTest::newRow("latitude deg") << QByteArray("{\"site\": {\"latitude_deg\": -33.9}}")
                                  << SpecField([](const SensorSpec& s) { return s.site.latitude; })
                                  << -33.9 * units::kDeg;
    QTest::newRow("heading sigma arcmin")
        << QByteArray("{\"filter\": {\"attitude_sigma_arcmin\": [5, 5, 600]}}")
        << SpecField([](const SensorSpec& s) { return s.filter.attitudeSigma.z(); })
        << 10.0 * units::kDeg;
    QTest::newRow("raw gyro scale, one number")
        << QByteArray("{\"raw\": {\"gyro_deg_s_per_count\": 0.00875}}")
        << SpecField([](const SensorSpec& s) { return s.raw.gyroScale.y(); })
        << 0.00875 * units::kDegPerSecond;
    QTest::newRow("raw accel scale, per axis")
        << QByteArray("{\"raw\": {\"accel_mg_per_count\": [0.061, 0.062, 0.063]}}")
        << SpecField([](const SensorSpec& s) { return s.raw.accelScale.y(); })
        << 0.062 * units::kMilliG;
    QTest::newRow("raw accel offset counts")
        << QByteArray("{\"raw\": {\"accel_offset_counts\": [1, -2, 3]}}")
        << SpecField([](const SensorSpec& s) { return s.raw.accelOffset.y(); }) << -2.0;
    QTest::newRow("lever arm m") << QByteArray("{\"hand_motion\": {\"lever_arm_m\": [0.1, 0, 0]}}")
                                 << SpecField([](const SensorSpec& s) {
                                      return s.handMotion.leverArm.x();
                                    })
                                 << 0.1;
    QTest::newRow("rotation rate deg/s")
        << QByteArray("{\"plan\": {\"rotation_rate_deg_s\": 30}}")
        << SpecField([](const SensorSpec& s) { return s.plan.rotationRate; })
        << 30.0 * units::kDegPerSecond;
    QTest::newRow("sample rate Hz")
        << QByteArray("{\"sample_rate_hz\": 102.4}")
        << SpecField([](const SensorSpec& s) { return s.sampleRate; }) << 102.4;
  }

  void convertsDisplayUnits() {
    QFETCH(QByteArray, json);
    QFETCH(SpecField, field);
    QFETCH(double, expected);
    QCOMPARE(field(parse(json)), expected);
  }

  void readsLogColumns() {
    const SensorSpec spec =
        parse("{\"log\": {\"columns\": {\"n_samples\": \"sample\", \"gyr_x\": \"gx_deg_s\"}}}");
    auto columns = spec.log.columns;
    std::sort(columns.begin(), columns.end());
    QCOMPARE(columns, (imucal::ColumnMap{{"gyr_x", "gx_deg_s"}, {"n_samples", "sample"}}));
  }

  void rejectsMalformedSpecs_data() {
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("reason");
    QTest::newRow("syntax: trailing comma")
        << QByteArray("{\n  \"gyro\": {\n    \"bias_deg_h\": 20,\n  }\n}\n") << 4 << ""
        << "JSON syntax error";
    QTest::newRow("syntax: missing comma")
        << QByteArray("{\n  \"name\": \"x\"\n  \"sample_rate_hz\": 100\n}\n") << 3 << ""
        << "JSON syntax error";
    QTest::newRow("top level not an object") << QByteArray("\n[1, 2]\n") << 2 << ""
                                             << "the top level must be a JSON object";
    QTest::newRow("negative noise")
        << QByteArray(
               "{\n  \"gyro\": {\"bias_deg_h\": 20,\n           \"arw_deg_sqrt_h\": -0.1}\n}")
        << 3 << "gyro.arw_deg_sqrt_h"
        << "must not be negative";
    QTest::newRow("negative value in the second section of the same key")
        << QByteArray("{\n  \"accel\": {\"scale_ppm\": 100},\n  \"gyro\": {\"scale_ppm\": -1}\n}")
        << 3 << "gyro.scale_ppm"
        << "must not be negative";
    QTest::newRow("unknown top-level key")
        << QByteArray("{\n  \"name\": \"x\",\n  \"gyros\": {}\n}") << 3 << "gyros"
        << "unknown key 'gyros'; allowed: name, sample_rate_hz, gyro, accel, site, filter, plan, "
           "raw, hand_motion, simulation, log";
    QTest::newRow("unknown nested key")
        << QByteArray("{\n  \"gyro\": {\n    \"scale_ppm\": 20,\n    \"bias_deg_hr\": 20\n  }\n}")
        << 4 << "gyro.bias_deg_hr"
        << "unknown key 'bias_deg_hr'; allowed: bias_deg_h, scale_ppm";
    QTest::newRow("unknown key in log")
        << QByteArray("{\n  \"log\": {\"colums\": {}}\n}") << 2 << "log.colums"
        << "unknown key 'colums'; allowed: preamble_lines, columns, time";
    QTest::newRow("text for a number")
        << QByteArray("{\n  \"accel\": {\n    \"bias_mg\": \"2\"\n  }\n}") << 3 << "accel.bias_mg"
        << "must be a number";
    QTest::newRow("array for a number")
        << QByteArray("{\"sample_rate_hz\": [100]}") << 1 << "sample_rate_hz"
        << "must be a number";
    QTest::newRow("two numbers for three")
        << QByteArray("{\n\"filter\": {\n\"attitude_sigma_arcmin\": [5, 5]}}") << 3
        << "filter.attitude_sigma_arcmin"
        << "must be an array of 3 numbers";
    QTest::newRow("one number for three")
        << QByteArray("{\"hand_motion\": {\"lever_arm_m\": 0.1}}") << 1 << "hand_motion.lever_arm_m"
        << "must be an array of 3 numbers";
    QTest::newRow("text in a raw scale")
        << QByteArray("{\"raw\": {\"gyro_deg_s_per_count\": [1, \"2\", 3]}}") << 1
        << "raw.gyro_deg_s_per_count"
        << "must be a number or an array of 3 numbers";
    QTest::newRow("section not an object") << QByteArray("{\n\n  \"site\": 40\n}") << 3 << "site"
                                           << "must be an object";
    QTest::newRow("name not a string") << QByteArray("{\"name\": 7}") << 1 << "name"
                                       << "must be a string";
    QTest::newRow("fractional max rotations")
        << QByteArray("{\"plan\": {\"max_rotations\": 2.5}}") << 1 << "plan.max_rotations"
        << "must be a whole number";
    QTest::newRow("log time neither column nor rows")
        << QByteArray("{\"log\": {\n\"time\": \"row\"}}") << 2 << "log.time"
        << "must be \"column\" (a time or sample counter column) or \"rows\"";
    QTest::newRow("negative preamble")
        << QByteArray("{\"log\": {\"preamble_lines\": -1}}") << 1 << "log.preamble_lines" << "out of range";
    QTest::newRow("fractional passes")
        << QByteArray("{\"filter\": {\"max_passes\": 2.5}}") << 1 << "filter.max_passes"
        << "must be a whole number";
    QTest::newRow("column name not a string")
        << QByteArray("{\"log\": {\"columns\": {\n  \"gyr_x\": 3\n}}}") << 2 << "log.columns.gyr_x"
        << "must be a canonical column name";
    QTest::newRow("latitude out of range")
        << QByteArray("{\"site\": {\n\"latitude_deg\": 95}}") << 2 << "site.latitude_deg"
        << "must lie between -89.99 and 89.99";
    QTest::newRow("zero sample rate")
        << QByteArray("{\n\"sample_rate_hz\": 0}") << 2 << "sample_rate_hz"
        << "must be greater than 0";
    QTest::newRow("turning factor below 1")
        << QByteArray("{\"filter\": {\"turning_sigma_factor\": 0.5}}") << 1
        << "filter.turning_sigma_factor"
        << "must be at least 1";
    QTest::newRow("duplicate section")
        << QByteArray("{\n  \"gyro\": {\"bias_deg_h\": 20},\n  \"gyro\": {\"bias_deg_h\": 30}\n}") << 3 << "gyro"
        << "duplicate key: it stands on line 2 and again on this line";
    QTest::newRow("duplicate key in a section")
        << QByteArray("{\"gyro\": {\n\"scale_ppm\": 1,\n\"bias_deg_h\": 20,\n\"scale_ppm\": 2}}") << 4
        << "gyro.scale_ppm"
        << "duplicate key: it stands on line 2 and again on this line";
    QTest::newRow("duplicate key written with an escape")
        << QByteArray("{\"name\": \"a\",\n\"n\\u0061me\": \"b\"}") << 2 << "name"
        << "duplicate key: it stands on line 1";
    QTest::newRow("duplicate key in log columns")
        << QByteArray("{\"log\": {\"columns\": {\"x\": \"gx_deg_s\",\n \"x\": \"gy_deg_s\"}}}") << 2
        << "log.columns.x"
        << "duplicate key: it stands on line 1";
    QTest::newRow("byte-order mark keeps the lines")
        << QByteArray("\xEF\xBB\xBF{\n  \"gyro\": {\n    \"arw_deg_sqrt_h\": -0.25\n  }\n}\n") << 3
        << "gyro.arw_deg_sqrt_h"
        << "must not be negative";
    QTest::newRow("byte-order mark before a syntax error")
        << QByteArray("\xEF\xBB\xBF{\n  \"name\": \"x\"\n  \"sample_rate_hz\": 100\n}\n") << 3 << ""
        << "JSON syntax error";
    QTest::newRow("rotation rate below 0.01 deg/s")
        << QByteArray("{\"plan\": {\n\"rotation_rate_deg_s\": 1e-300}}") << 2 << "plan.rotation_rate_deg_s"
        << "out of range: must lie between 0.01 and 2000, or be 0";
    QTest::newRow("turn of more than 3600 deg")
        << QByteArray("{\"plan\": {\"rotation_angle_deg\": 3600.5}}") << 1 << "plan.rotation_angle_deg"
        << "out of range: must lie between 0 and 3600";
    QTest::newRow("dwell of more than a day")
        << QByteArray("{\"plan\": {\"dwell_s\": 1e9}}") << 1 << "plan.dwell_s"
        << "out of range: must lie between 0 and 86400";
    QTest::newRow("tiny sample rate") << QByteArray("{\"sample_rate_hz\": 1e-300}") << 1 << "sample_rate_hz"
                                      << "out of range: must lie between 1 and 100000";
    QTest::newRow("huge bias") << QByteArray("{\"gyro\": {\"bias_deg_h\": 1e300}}") << 1 << "gyro.bias_deg_h"
                               << "out of range: must lie between 0 and 1e+06";
    QTest::newRow("huge attitude sigma")
        << QByteArray("{\"filter\": {\"attitude_sigma_arcmin\": [5, 5, 1e300]}}") << 1
        << "filter.attitude_sigma_arcmin"
        << "out of range: must lie between 0 and 10800";
    QTest::newRow("too many rotations") << QByteArray("{\"plan\": {\"max_rotations\": 10001}}") << 1
                                        << "plan.max_rotations"
                                        << "out of range: must lie between 0 and 10000";
    QTest::newRow("target sigma not an object")
        << QByteArray("{\"plan\": {\n\"target_sigma\": 3}}") << 2 << "plan.target_sigma" << "must be an object";
    QTest::newRow("unknown target sigma key")
        << QByteArray("{\"plan\": {\"target_sigma\": {\n\"gyro_bias_mg\": 3}}}") << 2
        << "plan.target_sigma.gyro_bias_mg" << "unknown key 'gyro_bias_mg'; allowed: gyro_bias_deg_h";
    QTest::newRow("negative target sigma")
        << QByteArray("{\"plan\": {\"target_sigma\": {\n\"accel_bias_ug\": -1}}}") << 2
        << "plan.target_sigma.accel_bias_ug" << "must not be negative";
    QTest::newRow("long lever arm") << QByteArray("{\"hand_motion\": {\"lever_arm_m\": [2, 0, 0]}}")
                                    << 1 << "hand_motion.lever_arm_m"
                                    << "shorter than 1 m";
  }

  void rejectsMalformedSpecs() {
    QFETCH(QByteArray, json);
    QFETCH(int, line);
    QFETCH(QString, field);
    QFETCH(QString, reason);
    IMUCAL_VERIFY_INPUT_ERROR(parse(json), line, field, reason);
  }

  void readsTargetSigmaInDisplayUnits() {
    const SensorSpec spec = parse(
        "{\"plan\": {\"target_observability\": 0, \"target_sigma\": {\"gyro_bias_deg_h\": 2, "
        "\"gyro_scale_ppm\": 300, \"gyro_nonorth_arcsec\": 40, \"accel_bias_ug\": 1000, \"accel_scale_ppm\": 500, "
        "\"accel_nonorth_arcsec\": 60}}}");
    QCOMPARE(spec.plan.targetObservability, 0.0);
    QCOMPARE(spec.plan.targetSigma.gyroBias, 2.0 * units::kDegPerHour);
    QCOMPARE(spec.plan.targetSigma.gyroScale, 300.0 * units::kPpm);
    QCOMPARE(spec.plan.targetSigma.gyroNonorth, 40.0 * units::kArcsec);
    QCOMPARE(spec.plan.targetSigma.accelBias, 1000.0 * units::kMicroG);
    QCOMPARE(spec.plan.targetSigma.accelScale, 500.0 * units::kPpm);
    QCOMPARE(spec.plan.targetSigma.accelNonorth, 60.0 * units::kArcsec);
    QCOMPARE(parse("{}").plan.targetSigma.gyroBias, 0.0);  // absent: no target
  }

  void acceptsTheLimits() {
    const SensorSpec spec = parse(
        "\xEF\xBB\xBF{\"plan\": {\"rotation_rate_deg_s\": 2000, \"rotation_angle_deg\": 3600, \"dwell_s\": 86400},\n"
        " \"sample_rate_hz\": 100000, \"site\": {\"heading_deg\": -360}}");
    QCOMPARE(spec.plan.rotationRate, 2000.0 * units::kDegPerSecond);
    QCOMPARE(spec.plan.dwell, 86400.0);
    QCOMPARE(spec.sampleRate, 1e5);
    QCOMPARE(parse("{\"plan\": {\"rotation_rate_deg_s\": 0}}").plan.rotationRate, 0.0);  // 0: none
  }

  // Each number of the spec, set far beyond any real unit, is refused at its key (a key
  // added without a range in spec_limits.cpp fails here).
  void everyNumberHasARange_data() {
    QTest::addColumn<QString>("section");
    QTest::addColumn<QString>("key");
    const QJsonObject root = QJsonDocument::fromJson(sensorSpecToJson(SensorSpec::defaults())).object();
    for (auto it = root.begin(); it != root.end(); ++it) {
      if (it.value().isDouble()) QTest::newRow(qPrintable(it.key())) << QString() << it.key();
      if (!it.value().isObject()) continue;
      const QJsonObject section = it.value().toObject();
      for (auto key = section.begin(); key != section.end(); ++key) {
        if (key.value().isDouble() || key.value().isArray())
          QTest::newRow(qPrintable(it.key() + QLatin1Char('.') + key.key())) << it.key() << key.key();
        const QJsonObject inner = key.value().toObject();  // plan.target_sigma
        for (auto k = inner.begin(); k != inner.end(); ++k) {
          const QString path = it.key() + QLatin1Char('.') + key.key();
          QTest::newRow(qPrintable(path + QLatin1Char('.') + k.key())) << path << k.key();
        }
      }
    }
  }

  void everyNumberHasARange() {
    QFETCH(QString, section);
    QFETCH(QString, key);
    QJsonObject root = QJsonDocument::fromJson(sensorSpecToJson(SensorSpec::defaults())).object();
    const QJsonValue huge = 1e300;
    const QStringList path = section.isEmpty() ? QStringList() : section.split(QLatin1Char('.'));
    if (path.isEmpty()) {
      root.insert(key, huge);
    } else if (path.size() == 1) {
      QJsonObject object = root.value(section).toObject();
      object.insert(key, object.value(key).isArray() ? QJsonValue(QJsonArray{huge, huge, huge}) : huge);
      root.insert(section, object);
    } else {  // a section inside a section
      QJsonObject outer = root.value(path[0]).toObject();
      QJsonObject inner = outer.value(path[1]).toObject();
      inner.insert(key, huge);
      outer.insert(path[1], inner);
      root.insert(path[0], outer);
    }
    const auto error = imucal::io::testing::inputErrorOf([&] { parse(QJsonDocument(root).toJson()); });
    QVERIFY2(error.has_value(), "accepted");
    QCOMPARE(QString::fromStdString(error->field()), section.isEmpty() ? key : section + QLatin1Char('.') + key);
    QVERIFY(error->line() > 0);
  }

  void rejectsAMissingFile() {
    IMUCAL_VERIFY_INPUT_ERROR(readSensorSpec("/nonexistent/spec.json"), 0, "", "cannot read");
  }

  void roundTrips() {
    SensorSpec spec = SensorSpec::defaults();
    spec.name = "round trip \"quoted\" \xc3\xa9";
    spec.gyro.bias = 1.0 / 3.0 * units::kDegPerHour;
    spec.gyro.biasInstability = 0.7e-6;
    spec.gyro.biasCorrelationTime = 321.5;
    spec.gyro.quantization = 1e-9;
    spec.gyro.range = 2000.0 * units::kDegPerSecond;
    spec.accel.vrw = 7.77e-5;
    spec.accel.biasInstability = 3e-5;
    spec.accel.quantization = 1.2e-4;
    spec.accel.range = 8.0 * units::kG;
    spec.sampleRate = 102.4;
    spec.site = {-0.5, 1234.5, 2.0};
    spec.filter.attitudeSigma = Eigen::Vector3d(1e-4, 2e-4, 0.17);
    spec.filter.turningSigmaFactor = 7.5;
    spec.plan.dwell = 2.5;
    spec.plan.maxRotations = 17;
    spec.raw.gyroScale = Eigen::Vector3d(1e-4, 1.1e-4, 1.2e-4);
    spec.raw.gyroOffset = Eigen::Vector3d(-3, 4, 5.5);
    spec.raw.accelScale = Eigen::Vector3d::Constant(5.9855e-4);
    spec.handMotion = {0.05, 0.3, Eigen::Vector3d(0.05, -0.03, 0.02)};
    spec.log.columns = {{"acc_x", "ax_m_s2"}, {"n", "sample"}};
    spec.log.preambleLines = 4;
    spec.log.timeFromRows = true;
    spec.filter.maxPasses = 7;
    spec.plan.targetSigma = {2.0 * units::kDegPerHour, 300e-6, 0.0, 1000.0 * units::kMicroG, 0.0, 50.0 * units::kArcsec};

    const SensorSpec read = parse(sensorSpecToJson(spec));
    QCOMPARE(firstDifference(read, spec), QString());
    QCOMPARE(read.name, spec.name);
    QCOMPARE(read.log.columns, spec.log.columns);
    QCOMPARE(read.log.preambleLines, 4);
    QVERIFY(read.log.timeFromRows);
    QCOMPARE(read.filter.maxPasses, 7);

    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("spec.json")).toStdString();
    writeSensorSpec(path, spec);
    QCOMPARE(firstDifference(readSensorSpec(path), spec), QString());
  }

  void writesEveryKey() {
    const QByteArray json = sensorSpecToJson(SensorSpec::defaults());
    for (const char* key :
         {"\"bias_deg_h\": 20", "\"vrw_ug_sqrt_hz\": 100", "\"attitude_sigma_arcmin\"",
          "\"range_g\": 0", "\"gyro_offset_counts\"", "\"lever_arm_m\"", "\"max_rotations\": 50",
          "\"columns\": {", "\"sample_rate_hz\": 100"})
      QVERIFY2(json.contains(key), key);
  }
};

QTEST_GUILESS_MAIN(TestSensorSpecJson)
#include "test_sensor_spec_json.moc"
