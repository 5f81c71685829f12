// The exports (io/calibration_export.h) round trip: each file is read back by a reader
// written here from its format's own documentation (OpenVINS's kalibr model, imu_tk's
// CalibratedTriad, mad-lab-fau/imucal's FerrarisCalibrationInfo, and the C header
// compiled and run), applied to raw samples, and compared with what `imucal apply` does
// (SampleCompensation) to 1e-9.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <Eigen/LU>
#include <random>

#include "imucal/io/calibration_export.h"
#include "imucal/model/units.h"

using namespace imucal;

namespace {

/// A consumer unit's terms, G included or not (imu_tk has none).
ErrorTerms someTerms(bool withG) {
  ErrorTerms t;
  t.gyroBias << 0.03, -0.02, 0.05;
  t.accelBias << 0.4, -0.2, 0.9;
  t.gyroMatrix << 0.021, -0.004, 0.007, 0.003, -0.015, 0.006, -0.008, 0.002, 0.031;
  t.accelMatrix << -0.012, 0.0, 0.0, 0.004, 0.018, 0.0, -0.006, 0.003, 0.025;  // lower triangular
  if (withG) t.gSensitivity << 2e-4, -1e-4, 5e-5, 3e-5, 1.5e-4, -2e-5, -6e-5, 4e-5, -1e-4;
  return t;
}

/// Raw samples of every size a hand makes: rates to 5 rad/s, forces to 2 g.
std::vector<ImuSample> rawSamples() {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<ImuSample> samples(200);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    samples[k].t = 0.01 * double(k);
    samples[k].gyro = 5.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    samples[k].accel = 20.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  }
  return samples;
}

/// Every number of a text, in order.
std::vector<double> numbersIn(const QString& text) {
  std::vector<double> out;
  static const QRegularExpression number(QStringLiteral("[-+]?[0-9]+\\.?[0-9]*(?:[eE][-+]?[0-9]+)?"));
  auto it = number.globalMatch(text);
  while (it.hasNext()) out.push_back(it.next().captured().toDouble());
  return out;
}

Eigen::Matrix3d matrixOf(const std::vector<double>& v, std::size_t at) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = v.at(at + std::size_t(3 * r + c));
  return m;
}

Eigen::Vector3d vectorOf(const std::vector<double>& v, std::size_t at) { return {v.at(at), v.at(at + 1), v.at(at + 2)}; }

/// A YAML key's value in an OpenVINS imu chain file: the 3x3 matrix (three "- [a, b, c]"
/// rows after "  key:"), or the 3-vector "key: [a, b, c]".
QString yamlBlock(const QString& yaml, const QString& key, int lines) {
  const QStringList all = yaml.split(QLatin1Char('\n'));
  for (int i = 0; i < all.size(); ++i)
    if (all[i].trimmed().startsWith(key + QLatin1Char(':')))
      return all.mid(i, lines + 1).join(QLatin1Char('\n')).section(QLatin1Char(':'), 1);
  return {};
}

/// Largest difference of two compensated logs (SI).
double largestDifference(const std::vector<ImuSample>& a, const std::vector<ImuSample>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    d = std::max({d, (a[k].gyro - b[k].gyro).cwiseAbs().maxCoeff(), (a[k].accel - b[k].accel).cwiseAbs().maxCoeff()});
  return d;
}

std::vector<ImuSample> applied(const ErrorTerms& terms, const std::vector<ImuSample>& raw) {
  const SampleCompensation compensate(terms);
  std::vector<ImuSample> out;
  for (const ImuSample& s : raw) out.push_back(compensate(s));
  return out;
}

std::vector<io::ExportedFile> exported(io::ExportFormat format, const ErrorTerms& terms) {
  io::ExportContext context;
  context.source = "R.json";
  context.noise = {1.7e-4, 2e-6, 2e-3, 3e-5, 200.0, {}};
  return io::exportCalibration(format, terms, context, "out/imu.calib");
}

}  // namespace

class TestCalibrationExport : public QObject {
  Q_OBJECT
 private slots:
  void kalibrAsOpenVinsReadsIt();
  void imuTkAsCalibratedTriadReadsIt();
  void imuTkRefusesGSensitivity();
  void imucalJsonAsFerrarisCalibrationInfoReadsIt();
  void cHeaderCompiledAndRun();
};

void TestCalibrationExport::kalibrAsOpenVinsReadsIt() {
  // OpenVINS (ov_msckf, "kalibr" IMU model): a = R_ACCtoIMU Da (a_m - b_a), w =
  // R_GYROtoIMU Dw (w_m - b_g - Tg a), with Dw = Tw^-1, Da = Ta^-1 lower triangular and
  // R_xToIMU = R_IMUtox'. The biases are our keys (OpenVINS estimates its own).
  const ErrorTerms terms = someTerms(true);
  const std::vector<io::ExportedFile> files = exported(io::ExportFormat::Kalibr, terms);
  QCOMPARE(int(files.size()), 1);
  QCOMPARE(QString::fromStdString(files[0].path), QStringLiteral("out/imu.calib"));
  const QString yaml = QString::fromStdString(files[0].bytes);
  QVERIFY(yaml.startsWith(QStringLiteral("%YAML:1.0\n")));  // OpenCV's FileStorage needs it first
  QVERIFY(yaml.contains(QStringLiteral("\nimu0:\n")));
  QVERIFY(yaml.contains(QStringLiteral("  model: \"kalibr\"\n")));
  QCOMPARE(numbersIn(yamlBlock(yaml, QStringLiteral("gyroscope_noise_density"), 0)).front(), 1.7e-4);
  QCOMPARE(numbersIn(yamlBlock(yaml, QStringLiteral("accelerometer_random_walk"), 0)).front(), 3e-5);
  QCOMPARE(numbersIn(yamlBlock(yaml, QStringLiteral("update_rate"), 0)).front(), 200.0);
  const auto matrix = [&](const char* key) { return matrixOf(numbersIn(yamlBlock(yaml, QLatin1String(key), 3)), 0); };
  const auto vector = [&](const char* key) { return vectorOf(numbersIn(yamlBlock(yaml, QLatin1String(key), 0)), 0); };
  const Eigen::Matrix3d Tw = matrix("Tw"), Ta = matrix("Ta"), Tg = matrix("Tg");
  const Eigen::Matrix3d R_IMUtoGYRO = matrix("R_IMUtoGYRO"), R_IMUtoACC = matrix("R_IMUtoACC");
  const Eigen::Vector3d b_g = vector("imucal_gyroscope_bias"), b_a = vector("imucal_accelerometer_bias");
  // The kalibr model's shapes: D lower triangular, R a rotation.
  const Eigen::Matrix3d Dw = Tw.inverse(), Da = Ta.inverse();
  QVERIFY(Dw.triangularView<Eigen::StrictlyUpper>().toDenseMatrix().cwiseAbs().maxCoeff() < 1e-15);
  QVERIFY(Da.triangularView<Eigen::StrictlyUpper>().toDenseMatrix().cwiseAbs().maxCoeff() < 1e-15);
  QVERIFY((R_IMUtoGYRO * R_IMUtoGYRO.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-14);
  QVERIFY(std::abs(R_IMUtoGYRO.determinant() - 1.0) < 1e-14);

  const std::vector<ImuSample> raw = rawSamples();
  std::vector<ImuSample> theirs;
  for (const ImuSample& s : raw) {
    ImuSample c = s;
    c.accel = R_IMUtoACC.transpose() * Da * (s.accel - b_a);
    c.gyro = R_IMUtoGYRO.transpose() * Dw * (s.gyro - b_g - Tg * c.accel);
    theirs.push_back(c);
  }
  const double d = largestDifference(theirs, applied(terms, raw));
  qInfo("kalibr: largest difference %.2e (SI)", d);
  QVERIFY(d < 1e-9);
}

void TestCalibrationExport::imuTkAsCalibratedTriadReadsIt() {
  // imu_tk's CalibratedTriad::load reads 9 numbers of the misalignment T (unit
  // diagonal), 9 of the scale K (diagonal) and 3 of the bias B, and unbiasNormalize
  // applies X' = T K (X - B); the gyro's file has no G.
  const ErrorTerms terms = someTerms(false);
  const std::vector<io::ExportedFile> files = exported(io::ExportFormat::ImuTk, terms);
  QCOMPARE(int(files.size()), 2);
  QCOMPARE(QString::fromStdString(files[0].path), QStringLiteral("out/imu_acc.calib"));
  QCOMPARE(QString::fromStdString(files[1].path), QStringLiteral("out/imu_gyro.calib"));
  struct Triad {
    Eigen::Matrix3d TK;
    Eigen::Vector3d B;
  };
  std::vector<Triad> triads;
  for (const io::ExportedFile& f : files) {
    const std::vector<double> v = numbersIn(QString::fromStdString(f.bytes));
    QCOMPARE(int(v.size()), 21);
    const Eigen::Matrix3d T = matrixOf(v, 0), K = matrixOf(v, 9);
    QVERIFY(T.diagonal().isOnes(0.0));
    QVERIFY((K - Eigen::Matrix3d(K.diagonal().asDiagonal())).isZero(0.0));
    triads.push_back({T * K, vectorOf(v, 18)});
  }
  const std::vector<ImuSample> raw = rawSamples();
  std::vector<ImuSample> theirs;
  for (const ImuSample& s : raw) {
    ImuSample c = s;
    c.accel = triads[0].TK * (s.accel - triads[0].B);
    c.gyro = triads[1].TK * (s.gyro - triads[1].B);
    theirs.push_back(c);
  }
  const double d = largestDifference(theirs, applied(terms, raw));
  qInfo("imutk: largest difference %.2e (SI)", d);
  QVERIFY(d < 1e-9);
}

void TestCalibrationExport::imuTkRefusesGSensitivity() {
  try {
    exported(io::ExportFormat::ImuTk, someTerms(true));
    QFAIL("a calibration with G exported as imutk");
  } catch (const std::invalid_argument& e) {
    QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("g-sensitivity")), e.what());
  }
}

void TestCalibrationExport::imucalJsonAsFerrarisCalibrationInfoReadsIt() {
  // mad-lab-fau/imucal (format 2.0.0): CalibrationInfo.from_json passes every key but
  // cal_type and _format_version to FerrarisCalibrationInfo, which takes exactly these;
  // acc = R_a^-1 K_a^-1 (acc - b_a) in m/s^2, gyr = R_g^-1 K_g^-1 (gyr - K_ga acc - b_g)
  // in deg/s, the calibrated acc in K_ga's product.
  const ErrorTerms terms = someTerms(true);
  const std::vector<io::ExportedFile> files = exported(io::ExportFormat::ImucalJson, terms);
  QCOMPARE(int(files.size()), 1);
  QJsonParseError error;
  const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(files[0].bytes), &error).object();
  QCOMPARE(error.error, QJsonParseError::NoError);
  QStringList keys = o.keys();
  keys.sort();
  QCOMPARE(keys, QStringList({QStringLiteral("K_a"), QStringLiteral("K_g"), QStringLiteral("K_ga"),
                              QStringLiteral("R_a"), QStringLiteral("R_g"), QStringLiteral("_format_version"),
                              QStringLiteral("acc_unit"), QStringLiteral("b_a"), QStringLiteral("b_g"),
                              QStringLiteral("cal_type"), QStringLiteral("comment"), QStringLiteral("from_acc_unit"),
                              QStringLiteral("from_gyr_unit"), QStringLiteral("gyr_unit")}));
  QCOMPARE(o.value(QStringLiteral("cal_type")).toString(), QStringLiteral("Ferraris"));
  QCOMPARE(o.value(QStringLiteral("_format_version")).toString(), QStringLiteral("2.0.0"));
  QCOMPARE(o.value(QStringLiteral("from_gyr_unit")).toString(), QStringLiteral("deg/s"));
  QCOMPARE(o.value(QStringLiteral("from_acc_unit")).toString(), QStringLiteral("m/s^2"));
  const auto matrix = [&](const char* key) {
    Eigen::Matrix3d m;
    const QJsonArray rows = o.value(QLatin1String(key)).toArray();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m(r, c) = rows.at(r).toArray().at(c).toDouble();
    return m;
  };
  const auto vector = [&](const char* key) {
    const QJsonArray v = o.value(QLatin1String(key)).toArray();
    return Eigen::Vector3d(v.at(0).toDouble(), v.at(1).toDouble(), v.at(2).toDouble());
  };
  const Eigen::Matrix3d acc = matrix("R_a").inverse() * matrix("K_a").inverse();
  const Eigen::Matrix3d gyr = matrix("R_g").inverse() * matrix("K_g").inverse();
  const Eigen::Matrix3d K_ga = matrix("K_ga");
  const Eigen::Vector3d b_a = vector("b_a"), b_g = vector("b_g");
  const double deg = units::kDegPerSecond;
  const std::vector<ImuSample> raw = rawSamples();
  std::vector<ImuSample> theirs;
  for (const ImuSample& s : raw) {
    ImuSample c = s;
    c.accel = acc * (s.accel - b_a);
    c.gyro = deg * (gyr * (s.gyro / deg - K_ga * c.accel - b_g));
    theirs.push_back(c);
  }
  const double d = largestDifference(theirs, applied(terms, raw));
  qInfo("imucal-json: largest difference %.2e (SI)", d);
  QVERIFY(d < 1e-9);
}

void TestCalibrationExport::cHeaderCompiledAndRun() {
  // The header as firmware uses it: compiled as C89 with every warning an error, its
  // imucal_compensate() run on the raw samples.
  const QString cc = QStandardPaths::findExecutable(QStringLiteral("cc"));
  if (cc.isEmpty()) QSKIP("no C compiler (cc) on this machine");
  const ErrorTerms terms = someTerms(true);
  const std::vector<io::ExportedFile> files = exported(io::ExportFormat::CHeader, terms);
  QCOMPARE(int(files.size()), 1);
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  QFile header(dir.filePath(QStringLiteral("imucal_calibration.h")));
  QVERIFY(header.open(QIODevice::WriteOnly));
  header.write(QByteArray::fromStdString(files[0].bytes));
  header.close();
  QFile program(dir.filePath(QStringLiteral("main.c")));
  QVERIFY(program.open(QIODevice::WriteOnly));
  program.write(
      "#include <stdio.h>\n#include \"imucal_calibration.h\"\n"
      "int main(void) {\n  double a[3], g[3], f[3], w[3];\n"
      "  while (scanf(\"%lf %lf %lf %lf %lf %lf\", &a[0], &a[1], &a[2], &g[0], &g[1], &g[2]) == 6) {\n"
      "    imucal_compensate(a, g, f, w);\n"
      "    printf(\"%.17g %.17g %.17g %.17g %.17g %.17g\\n\", f[0], f[1], f[2], w[0], w[1], w[2]);\n  }\n"
      "  return 0;\n}\n");
  program.close();
  QProcess compile;
  compile.start(cc, {QStringLiteral("-std=c89"), QStringLiteral("-pedantic"), QStringLiteral("-Wall"),
                     QStringLiteral("-Wextra"), QStringLiteral("-Werror"), program.fileName(), QStringLiteral("-o"),
                     dir.filePath(QStringLiteral("compensate"))});
  QVERIFY(compile.waitForFinished(60000));
  QVERIFY2(compile.exitCode() == 0, compile.readAllStandardError().constData());
  QProcess c99;  // and as C99, where it is inline
  c99.start(cc, {QStringLiteral("-std=c99"), QStringLiteral("-pedantic"), QStringLiteral("-Wall"),
                 QStringLiteral("-Wextra"), QStringLiteral("-Werror"), QStringLiteral("-fsyntax-only"),
                 program.fileName()});
  QVERIFY(c99.waitForFinished(60000));
  QVERIFY2(c99.exitCode() == 0, c99.readAllStandardError().constData());

  const std::vector<ImuSample> raw = rawSamples();
  QByteArray input;
  for (const ImuSample& s : raw)
    input += QByteArray::fromStdString(QString::asprintf("%.17g %.17g %.17g %.17g %.17g %.17g\n", s.accel.x(),
                                                         s.accel.y(), s.accel.z(), s.gyro.x(), s.gyro.y(), s.gyro.z())
                                           .toStdString());
  QProcess run;
  run.start(dir.filePath(QStringLiteral("compensate")), QStringList());
  QVERIFY(run.waitForStarted());
  run.write(input);
  run.closeWriteChannel();
  QVERIFY(run.waitForFinished(60000));
  const std::vector<double> out = numbersIn(QString::fromLatin1(run.readAllStandardOutput()));
  QCOMPARE(out.size(), 6 * raw.size());
  std::vector<ImuSample> theirs = raw;
  for (std::size_t k = 0; k < raw.size(); ++k) {
    theirs[k].accel = vectorOf(out, 6 * k);
    theirs[k].gyro = vectorOf(out, 6 * k + 3);
  }
  const double d = largestDifference(theirs, applied(terms, raw));
  qInfo("c-header: largest difference %.2e (SI)", d);
  QVERIFY(d < 1e-9);
}

QTEST_GUILESS_MAIN(TestCalibrationExport)
#include "test_calibration_export.moc"
