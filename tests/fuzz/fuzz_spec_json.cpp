// libFuzzer target: the sensor spec reader. An accepted spec is finite and its JSON
// reads back to the same JSON.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdint>

#include "fuzz_support.h"
#include "imucal/io/sensor_spec_json.h"

using namespace imucal;

namespace {

bool allFinite(const QJsonValue& value) {
  if (value.isNull() || value.isUndefined()) return false;  // how QJsonDocument writes NaN and infinity
  if (value.isDouble()) return std::isfinite(value.toDouble());
  if (value.isArray()) {
    for (const QJsonValue& v : value.toArray())
      if (!allFinite(v)) return false;
  }
  if (value.isObject()) {
    const QJsonObject object = value.toObject();
    for (auto it = object.begin(); it != object.end(); ++it)
      if (!allFinite(it.value())) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string name = "spec.json";
  const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<int>(size));
  SensorSpec spec;
  if (!fuzz::accepts(name, [&] { spec = io::parseSensorSpec(bytes, name); })) return 0;
  const QByteArray json = io::sensorSpecToJson(spec);
  fuzz::require(allFinite(QJsonDocument::fromJson(json).object()), "a number that is not finite: " + json.toStdString());
  SensorSpec back;
  fuzz::require(fuzz::accepts(name, [&] { back = io::parseSensorSpec(json, name); }), "the spec written back is refused");
  fuzz::require(io::sensorSpecToJson(back) == json, "the spec read back differs");
  return 0;
}
