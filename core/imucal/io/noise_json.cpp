#include "imucal/io/noise_json.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <limits>
#include <vector>

#include "imucal/io/json_source.h"
#include "imucal/model/number_text.h"
#include "imucal/model/units.h"

namespace imucal::io {

namespace {

using SensorUnits = NoiseDisplayUnits;

const SensorUnits kSensors[2] = {
    {"gyro", "arw_deg_sqrt_h", "bias_instability_deg_h", "random_walk_deg_h_sqrt_h", "deg_h", units::kDegPerHour,
     units::kDegPerSqrtHour, units::kDegPerHour, units::kDegPerHour / 60.0},
    {"accel", "vrw_ug_sqrt_hz", "bias_instability_ug", "random_walk_ug_sqrt_s", "ug", units::kMicroG,
     units::kMicroGPerSqrtHz, units::kMicroG, units::kMicroG}};

const char* const kAxes[3] = {"x", "y", "z"};

QString statusName(NoiseFigure::Status status) {
  switch (status) {
    case NoiseFigure::Status::Measured: return QStringLiteral("measured");
    case NoiseFigure::Status::UpperBound: return QStringLiteral("upper_bound");
    case NoiseFigure::Status::NotAvailable: break;
  }
  return QStringLiteral("not_available");
}

QJsonObject figureJson(const NoiseFigure& f, double unit) {
  return QJsonObject{{QStringLiteral("value"), f.value / unit},
                     {QStringLiteral("lower"), f.lower / unit},
                     {QStringLiteral("upper"), std::isfinite(f.upper) ? QJsonValue(f.upper / unit) : QJsonValue()},
                     {QStringLiteral("status"), statusName(f.status)},
                     {QStringLiteral("tau_s"), QJsonArray{f.tauFrom, f.tauTo}}};
}

QJsonObject curveJson(const AllanCurve& curve, const SensorUnits& u) {
  QJsonArray tau, adev, lower, upper;
  for (const AllanPoint& p : curve.points) {
    tau.append(p.tau);
    adev.append(p.adev / u.adev);
    lower.append(p.lower / u.adev);
    upper.append(std::isfinite(p.upper) ? QJsonValue(p.upper / u.adev) : QJsonValue());
  }
  return QJsonObject{{QStringLiteral("tau_s"), tau},
                     {QString::fromLatin1(u.adevKey), adev},
                     {QStringLiteral("lower"), lower},
                     {QStringLiteral("upper"), upper}};
}

/// RMS over a sensor's axes of one figure; whether every axis measured it.
double rmsOver(const NoiseReport& report, int sensor, NoiseFigure ChannelNoise::*figure, bool& allMeasured) {
  double sum = 0.0;
  allMeasured = true;
  for (int axis = 0; axis < 3; ++axis) {
    const NoiseFigure& f = report.channels[std::size_t(3 * sensor + axis)].*figure;
    allMeasured = allMeasured && f.measured();
    sum += f.value * f.value;
  }
  return std::sqrt(sum / 3.0);
}

/// The spec's keys of one sensor's noise.
QJsonObject specNoise(const NoiseReport& report, int sensor) {
  const SensorUnits& u = kSensors[sensor];
  bool white = false, floors = false;
  const double density = rmsOver(report, sensor, &ChannelNoise::white, white);
  QJsonObject out;
  if (white) out.insert(QString::fromLatin1(u.whiteKey), density / u.white);
  rmsOver(report, sensor, &ChannelNoise::instability, floors);
  if (!floors) return out;
  // The Gauss-Markov bias whose peak is each axis's floor: RMS of sigma, mean of T in log.
  double sigma2 = 0.0, logTime = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const ChannelNoise& c = report.channels[std::size_t(3 * sensor + axis)];
    const GaussMarkov process = gaussMarkovWithPeak(c.instability.value * kFlickerFloor, c.floorTau);
    sigma2 += process.sigma * process.sigma / 3.0;
    logTime += std::log(process.correlationTime) / 3.0;
  }
  out.insert(QString::fromLatin1(u.instabilityKey), std::sqrt(sigma2) / u.instability);
  out.insert(QStringLiteral("bias_correlation_s"), std::exp(logTime));
  return out;
}


// ---------------------------------------------------------------------------------
// Reading a noise file back

using KeyPath = std::vector<std::string>;

/// The object at `path` from the root.
QJsonObject objectAt(const JsonSource& source, const KeyPath& path) {
  QJsonObject object = source.root();
  for (std::size_t k = 0; k < path.size(); ++k) {
    const QJsonValue v = object.value(QString::fromStdString(path[k]));
    if (!v.isObject()) source.fail(KeyPath(path.begin(), path.begin() + long(k) + 1), "must be an object");
    object = v.toObject();
  }
  return object;
}

/// A number >= 0 at `key` of the object at `path`; a JSON null reads as `null` where
/// that is given (an unbounded interval's end), else is refused.
double numberAt(const JsonSource& source, const QJsonObject& object, KeyPath path, const char* key,
                std::optional<double> null = std::nullopt) {
  const QJsonValue v = object.value(QString::fromLatin1(key));
  path.push_back(key);
  if (v.isNull() && null) return *null;
  if (!v.isDouble() || !std::isfinite(v.toDouble()) || v.toDouble() < 0.0) source.fail(path, "must be a number >= 0");
  return v.toDouble();
}

/// A whole number >= 0 at `key` of the root, at most 2^53 (a double counts exactly).
long long countAt(const JsonSource& source, const char* key) {
  const double count = numberAt(source, source.root(), {}, key);
  if (count != std::floor(count) || count > 9007199254740992.0) source.fail({key}, "must be a whole number >= 0");
  return static_cast<long long>(count);
}

std::vector<double> numbersAt(const JsonSource& source, const QJsonObject& object, KeyPath path, const char* key,
                              std::optional<double> null = std::nullopt) {
  const QJsonValue v = object.value(QString::fromLatin1(key));
  path.push_back(key);
  if (!v.isArray()) source.fail(path, "must be an array of numbers");
  std::vector<double> out;
  for (const QJsonValue& item : v.toArray()) {
    if (item.isNull() && null) {
      out.push_back(*null);
      continue;
    }
    if (!item.isDouble() || !std::isfinite(item.toDouble()) || item.toDouble() < 0.0)
      source.fail(path, "must be an array of numbers >= 0");
    out.push_back(item.toDouble());
  }
  return out;
}

NoiseFigure readFigure(const JsonSource& source, const KeyPath& path, double unit) {
  const QJsonObject o = objectAt(source, path);
  const double infinity = std::numeric_limits<double>::infinity();
  NoiseFigure f;
  const QString status = o.value(QStringLiteral("status")).toString();
  if (status == statusName(NoiseFigure::Status::Measured)) f.status = NoiseFigure::Status::Measured;
  else if (status == statusName(NoiseFigure::Status::UpperBound)) f.status = NoiseFigure::Status::UpperBound;
  else if (status != statusName(NoiseFigure::Status::NotAvailable)) {
    KeyPath at = path;
    at.push_back("status");
    source.fail(at, "must be \"measured\", \"upper_bound\" or \"not_available\"");
  }
  f.value = numberAt(source, o, path, "value") * unit;
  f.lower = numberAt(source, o, path, "lower") * unit;
  f.upper = numberAt(source, o, path, "upper", infinity) * unit;
  const std::vector<double> tau = numbersAt(source, o, path, "tau_s");
  if (tau.size() != 2) {
    KeyPath at = path;
    at.push_back("tau_s");
    source.fail(at, "must be [from, to]");
  }
  f.tauFrom = tau[0];
  f.tauTo = tau[1];
  return f;
}

AllanCurve readCurve(const JsonSource& source, const KeyPath& path, const SensorUnits& u, double samples) {
  const QJsonObject o = objectAt(source, path);
  const double infinity = std::numeric_limits<double>::infinity();
  const std::vector<double> tau = numbersAt(source, o, path, "tau_s"), adev = numbersAt(source, o, path, u.adevKey),
                            lower = numbersAt(source, o, path, "lower"),
                            upper = numbersAt(source, o, path, "upper", infinity);
  if (adev.size() != tau.size() || lower.size() != tau.size() || upper.size() != tau.size())
    source.fail(path, "its arrays must be as long as tau_s (" + std::to_string(tau.size()) + ")");
  AllanCurve curve;
  curve.samples = samples;
  for (std::size_t k = 0; k < tau.size(); ++k) {
    AllanPoint p;
    p.tau = tau[k];
    p.adev = adev[k] * u.adev;
    p.lower = lower[k] * u.adev;
    p.upper = upper[k] * u.adev;
    curve.points.push_back(p);
  }
  return curve;
}

}  // namespace

const NoiseDisplayUnits& noiseDisplayUnits(int sensor) { return kSensors[sensor]; }

KalibrNoise kalibrNoiseOf(const NoiseReport& report) {
  KalibrNoise noise;
  bool gyroWhite = false, accelWhite = false, gyroWalk = false, accelWalk = false;
  noise.gyroNoiseDensity = rmsOver(report, 0, &ChannelNoise::white, gyroWhite);
  noise.accelNoiseDensity = rmsOver(report, 1, &ChannelNoise::white, accelWhite);
  noise.gyroRandomWalk = rmsOver(report, 0, &ChannelNoise::randomWalk, gyroWalk);
  noise.accelRandomWalk = rmsOver(report, 1, &ChannelNoise::randomWalk, accelWalk);
  noise.updateRate = report.sampleRate;
  noise.notes.push_back("imucal noise: " + std::to_string(report.samples) + " samples, " +
                        numberText(report.duration, "%.1f") + " s at " + numberText(report.sampleRate, "%.6g") +
                        " Hz; each value the RMS over the three axes");
  if (!gyroWalk || !accelWalk)
    noise.notes.push_back(std::string("the ") + (!gyroWalk && !accelWalk ? "gyroscope's and accelerometer's random walks are"
                                                 : !gyroWalk             ? "gyroscope's random walk is"
                                                                         : "accelerometer's random walk is") +
                          " only an upper bound: the log is too short to show it (hours of still are needed)");
  return noise;
}

QByteArray noiseReportJson(const NoiseReport& report, const NoiseSource& source) {
  QJsonObject root{{QStringLiteral("generator"), QStringLiteral("imucal noise")},
                   {QStringLiteral("log"), QString::fromStdString(source.log)},
                   {QStringLiteral("spec"), QString::fromStdString(source.spec)},
                   {QStringLiteral("samples"), double(report.samples)},
                   {QStringLiteral("duration_s"), report.duration},
                   {QStringLiteral("sample_rate_hz"), report.sampleRate},
                   {QStringLiteral("gaps"), double(report.gaps)}};
  if (source.stillPeriod)
    root.insert(QStringLiteral("first_still_s"), QJsonArray{source.stillPeriod->first, source.stillPeriod->second});
  for (int sensor = 0; sensor < 2; ++sensor) {
    const SensorUnits& u = kSensors[sensor];
    QJsonObject axes;
    for (int axis = 0; axis < 3; ++axis) {
      const ChannelNoise& c = report.channels[std::size_t(3 * sensor + axis)];
      axes.insert(QString::fromLatin1(kAxes[axis]),
                  QJsonObject{{QString::fromLatin1(u.whiteKey), figureJson(c.white, u.white)},
                              {QString::fromLatin1(u.instabilityKey), figureJson(c.instability, u.instability)},
                              {QString::fromLatin1(u.walkKey), figureJson(c.randomWalk, u.walk)},
                              {QStringLiteral("floor_tau_s"), c.floorTau},
                              {QStringLiteral("allan_deviation"), curveJson(c.curve, u)}});
    }
    root.insert(QString::fromLatin1(u.name), axes);
  }
  root.insert(QStringLiteral("spec_noise"), QJsonObject{{QStringLiteral("gyro"), specNoise(report, 0)},
                                                        {QStringLiteral("accel"), specNoise(report, 1)}});
  const KalibrNoise kalibr = kalibrNoiseOf(report);
  QJsonArray notes;
  for (const std::string& n : kalibr.notes) notes.append(QString::fromStdString(n));
  root.insert(QStringLiteral("kalibr"), QJsonObject{{QStringLiteral("gyroscope_noise_density"), kalibr.gyroNoiseDensity},
                                                    {QStringLiteral("gyroscope_random_walk"), kalibr.gyroRandomWalk},
                                                    {QStringLiteral("accelerometer_noise_density"), kalibr.accelNoiseDensity},
                                                    {QStringLiteral("accelerometer_random_walk"), kalibr.accelRandomWalk},
                                                    {QStringLiteral("notes"), notes}});
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

NoiseFile readNoiseFile(const std::string& path) {
  const JsonSource source = JsonSource::fromFile(path);
  const QJsonObject& root = source.root();
  if (root.value(QStringLiteral("generator")).toString() != QStringLiteral("imucal noise"))
    source.fail({"generator"}, "must be \"imucal noise\": not a noise file of imucal noise");
  NoiseFile file;
  NoiseReport& report = file.report;
  report.samples = static_cast<std::size_t>(countAt(source, "samples"));
  report.duration = numberAt(source, root, {}, "duration_s");
  report.sampleRate = numberAt(source, root, {}, "sample_rate_hz");
  report.gaps = countAt(source, "gaps");
  file.source.log = root.value(QStringLiteral("log")).toString().toStdString();
  file.source.spec = root.value(QStringLiteral("spec")).toString().toStdString();
  if (root.contains(QStringLiteral("first_still_s"))) {
    const std::vector<double> still = numbersAt(source, root, {}, "first_still_s");
    if (still.size() != 2 || still[1] < still[0]) source.fail({"first_still_s"}, "must be [from, to] in s");
    file.source.stillPeriod = std::make_pair(still[0], still[1]);
  }
  for (int sensor = 0; sensor < 2; ++sensor) {
    const SensorUnits& u = kSensors[sensor];
    for (int axis = 0; axis < 3; ++axis) {
      const KeyPath at = {u.name, kAxes[axis]};
      const QJsonObject o = objectAt(source, at);
      ChannelNoise& c = report.channels[std::size_t(3 * sensor + axis)];
      c.white = readFigure(source, {u.name, kAxes[axis], u.whiteKey}, u.white);
      c.instability = readFigure(source, {u.name, kAxes[axis], u.instabilityKey}, u.instability);
      c.randomWalk = readFigure(source, {u.name, kAxes[axis], u.walkKey}, u.walk);
      c.floorTau = numberAt(source, o, at, "floor_tau_s");
      c.curve = readCurve(source, {u.name, kAxes[axis], "allan_deviation"}, u, double(report.samples));
    }
  }
  return file;
}

KalibrNoise readKalibrNoise(const std::string& path) {
  const JsonSource source = JsonSource::fromFile(path);
  const QJsonValue block = source.root().value(QStringLiteral("kalibr"));
  if (!block.isObject()) source.fail({"kalibr"}, "missing: not a noise file of imucal noise");
  const QJsonObject k = block.toObject();
  const auto value = [&](const char* key) { return numberAt(source, k, {"kalibr"}, key); };
  KalibrNoise noise;
  noise.gyroNoiseDensity = value("gyroscope_noise_density");
  noise.gyroRandomWalk = value("gyroscope_random_walk");
  noise.accelNoiseDensity = value("accelerometer_noise_density");
  noise.accelRandomWalk = value("accelerometer_random_walk");
  const QJsonValue rate = source.root().value(QStringLiteral("sample_rate_hz"));
  if (!rate.isDouble() || !(rate.toDouble() > 0.0) || !std::isfinite(rate.toDouble()))
    source.fail({"sample_rate_hz"}, "must be a number > 0");
  noise.updateRate = rate.toDouble();
  for (const QJsonValue& n : k.value(QStringLiteral("notes")).toArray()) noise.notes.push_back(n.toString().toStdString());
  noise.notes.push_back("noise from " + path);
  return noise;
}

}  // namespace imucal::io
