#include "imucal/io/calibration_file.h"

#include <Eigen/LU>
#include <QJsonArray>
#include <cmath>

#include "imucal/io/json_source.h"
#include "imucal/io/terms_json.h"

namespace imucal::io {

namespace {

/// Relative agreement asked of the compensation block: it is written with 17 digits.
constexpr double kAgreement = 1e-9;
/// A matrix term this large is not a sensor error but a mistake (a unit, a sign).
constexpr double kLargestMatrixTerm = 0.5;

class CompensationCheck {
 public:
  CompensationCheck(const JsonSource& source, const QJsonObject& block) : source_(source), block_(block) {}

  void vector(const char* key, const Eigen::Vector3d& expected) const {
    const QJsonArray a = value(key, 3);
    for (int i = 0; i < 3; ++i) agree(key, number(key, a[i]), expected(i), expected.norm());
  }

  void matrix(const char* key, const Eigen::Matrix3d& expected) const {
    const QJsonArray rows = value(key, 3);
    for (int r = 0; r < 3; ++r) {
      if (!rows[r].isArray() || rows[r].toArray().size() != 3)
        fail(key, "must be three rows of three numbers");
      for (int c = 0; c < 3; ++c) agree(key, number(key, rows[r].toArray()[c]), expected(r, c), 1.0);
    }
  }

 private:
  [[noreturn]] void fail(const char* key, const std::string& reason) const {
    source_.fail({"compensation", key}, reason);
  }

  QJsonArray value(const char* key, int size) const {
    const QJsonValue v = block_.value(QString::fromLatin1(key));
    if (!v.isArray() || v.toArray().size() != size)
      fail(key, v.isUndefined() ? "missing" : "must be an array of " + std::to_string(size));
    return v.toArray();
  }

  double number(const char* key, const QJsonValue& v) const {
    if (!v.isDouble()) fail(key, "must hold numbers only");
    return v.toDouble();
  }

  void agree(const char* key, double written, double expected, double scale) const {
    if (std::abs(written - expected) > kAgreement * std::max(scale, 1e-300))
      fail(key, "does not agree with the terms (" + std::to_string(written) + " written, " +
                    std::to_string(expected) + " from the terms): the file was edited by hand?");
  }

  const JsonSource& source_;
  const QJsonObject& block_;
};

}  // namespace

CalibrationFile readCalibrationFile(const std::string& path) {
  const JsonSource source = JsonSource::fromFile(path);
  const TermsFile file = readTermsFile(source);
  CalibrationFile cal;
  cal.terms = ErrorTerms::fromVector(file.value);
  cal.generator = file.extra.value(QStringLiteral("generator")).toString().toStdString();
  for (int i = 6; i < kTermCount; ++i)
    if (!(std::abs(file.value(i)) < kLargestMatrixTerm))
      source.fail({"terms", std::string(kTermNames[i]), "value"},
                  "a scale factor or misalignment of " + std::to_string(file.value(i)) +
                      " is not a calibration (SI: a ratio, rad)");

  // The terms the calibration's own log left not observable (a result of calibrate).
  const QJsonValue notObservable = file.extra.value(QStringLiteral("status")).toObject().value(QStringLiteral("not_observable"));
  if (!notObservable.isUndefined() && !notObservable.isArray())
    source.fail({"status", "not_observable"}, "must be an array of term names");
  for (const QJsonValue& name : notObservable.toArray()) {
    const std::optional<int> term = termIndex(name.toString().toStdString());
    if (!name.isString() || !term)
      source.fail({"status", "not_observable"}, "'" + name.toString().toStdString() + "' is not a term name");
    cal.notObservable.push_back(*term);
  }

  const QJsonValue compensation = file.extra.value(QStringLiteral("compensation"));
  if (compensation.isUndefined()) return cal;
  if (!compensation.isObject()) source.fail({"compensation"}, "must be an object");
  const QJsonObject block = compensation.toObject();
  const CompensationCheck check(source, block);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  check.vector("gyro_bias_rad_s", cal.terms.gyroBias);
  check.matrix("gyro_correction", (I + cal.terms.gyroMatrix).inverse());
  check.vector("accel_bias_m_s2", cal.terms.accelBias);
  check.matrix("accel_correction", (I + cal.terms.accelMatrix).inverse());
  if (!cal.terms.gSensitivity.isZero(0.0)) check.matrix("g_sensitivity_rad_s_per_m_s2", cal.terms.gSensitivity);
  return cal;
}

}  // namespace imucal::io
