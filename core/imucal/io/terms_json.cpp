#include "imucal/io/terms_json.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QString>
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "imucal/io/atomic_file.h"
#include "imucal/io/input_error.h"
#include "imucal/io/json_source.h"

namespace imucal::io {

QString termKey(int i) { return QString::fromLatin1(kTermNames[i].data(), int(kTermNames[i].size())); }

namespace {

const QString kUnitsKey = QStringLiteral("units");
const QString kTermsKey = QStringLiteral("terms");
const QString kValueKey = QStringLiteral("value");
const QString kSigmaKey = QStringLiteral("sigma");
const QString kSi = QStringLiteral("SI");

QString qs(std::string_view text) {
  return QString::fromUtf8(text.data(), static_cast<int>(text.size()));
}

std::string termList() {
  std::string list;
  for (std::string_view name : kTermNames) list += (list.empty() ? "" : " ") + std::string(name);
  return list;
}

class TermsReader {
 public:
  explicit TermsReader(const JsonSource& source) : source_(source) {}

  TermsFile read() const {
    if (source_.root().value(kUnitsKey) != QJsonValue(kSi))
      source_.fail({"units"}, "must be \"SI\"");
    const QJsonValue terms = source_.root().value(kTermsKey);
    if (!terms.isObject()) source_.fail({"terms"}, "must be an object {\"Bgx\": {...}, ...}");
    requireKnownTerms(terms.toObject());
    const int count = termsGiven(terms.toObject());
    TermsFile file;
    file.termCount = count;
    TermVector sigma = TermVector::Zero();
    int sigmaCount = 0;
    std::string firstWithoutSigma;
    for (int i = 0; i < count; ++i) {
      const std::string name(kTermNames[i]);
      if (const auto s = readTerm(terms.toObject(), name, file.value(i))) {
        sigma(i) = *s;
        ++sigmaCount;
      } else if (firstWithoutSigma.empty()) {
        firstWithoutSigma = name;
      }
    }
    if (sigmaCount == count) file.sigma = sigma;
    if (sigmaCount > 0 && sigmaCount < count)
      source_.fail({"terms", firstWithoutSigma, "sigma"},
                   "missing, while other terms have one: give a sigma for all terms or none");
    for (auto it = source_.root().begin(); it != source_.root().end(); ++it)
      if (it.key() != kUnitsKey && it.key() != kTermsKey) file.extra.insert(it.key(), it.value());
    return file;
  }

 private:
  /// Reads terms[name] into `value`; returns its sigma if it has one.
  std::optional<double> readTerm(const QJsonObject& terms, const std::string& name,
                                 double& value) const {
    const QJsonValue entry = terms.value(qs(name));
    if (!entry.isObject())
      source_.fail({"terms", name},
                   entry.isUndefined() ? "missing term" : "must be an object {\"value\": v, ...}");
    value = number(entry.toObject().value(kValueKey), {"terms", name, "value"});
    const QJsonValue sigma = entry.toObject().value(kSigmaKey);
    if (sigma.isUndefined()) return std::nullopt;
    const double s = number(sigma, {"terms", name, "sigma"});
    if (s < 0.0) source_.fail({"terms", name, "sigma"}, "must not be negative");
    return s;
  }

  double number(const QJsonValue& value, const std::vector<std::string>& path) const {
    // JSON has no NaN or infinity, so every number Qt parsed is finite.
    if (!value.isDouble())
      source_.fail(path, value.isUndefined() ? "missing" : "must be a finite number");
    return value.toDouble();
  }

  /// 21, or 30 where the file has the g-sensitivity terms: all nine of them or none.
  int termsGiven(const QJsonObject& terms) const {
    std::string present, missing;
    for (int i = kGSensitivityOffset; i < kTermCount; ++i)
      (terms.contains(termKey(i)) ? present : missing) = std::string(kTermNames[i]);
    if (present.empty()) return kBaseTermCount;
    if (!missing.empty())
      source_.fail({"terms", missing}, "missing, while " + present +
                                           " is given: give all nine g-sensitivity terms (Gxx ... Gzz) or none");
    return kTermCount;
  }

  void requireKnownTerms(const QJsonObject& terms) const {
    for (auto it = terms.begin(); it != terms.end(); ++it)
      if (!termIndex(it.key().toStdString()))
        source_.fail({"terms", it.key().toStdString()},
                     "unknown term '" + it.key().toStdString() + "'; the terms are " + termList());
  }

  const JsonSource& source_;
};

/// A JSON value as compact text ("1.5e-06", "\"x\"", "[1,2]").
std::string compactJson(const QJsonValue& value) {
  const QByteArray array = QJsonDocument(QJsonArray{value}).toJson(QJsonDocument::Compact);
  return array.mid(1, array.size() - 2).toStdString();  // without the [ ]
}

std::string finiteNumberJson(const std::string& path, double value, const std::string& field) {
  if (!std::isfinite(value))
    throw InputError(path, 0, field, "not a finite number; nothing written");
  return compactJson(value);
}

/// The file's text with the terms in state order (QJsonObject would sort them).
std::string termsFileText(const std::string& path, const TermsFile& terms) {
  std::string text = "{\n    \"units\": \"SI\",\n    \"terms\": {\n";
  const int count = writtenTermCount(terms);
  for (int i = 0; i < count; ++i) {
    const std::string name(kTermNames[i]);
    text += "        \"" + name +
            "\": {\"value\": " + finiteNumberJson(path, terms.value(i), "terms." + name + ".value");
    if (terms.sigma)
      text +=
          ", \"sigma\": " + finiteNumberJson(path, (*terms.sigma)(i), "terms." + name + ".sigma");
    text += i + 1 < count ? "},\n" : "}\n";
  }
  text += "    }";
  // One line per extra key: scalars and small objects stay readable, and long series (a
  // result's history) do not take a line per number.
  std::map<QString, std::string> members = terms.extraJson;
  for (auto it = terms.extra.begin(); it != terms.extra.end(); ++it) members.emplace(it.key(), compactJson(it.value()));
  for (const auto& [key, json] : members)
    if (key != kUnitsKey && key != kTermsKey) text += ",\n    " + compactJson(key) + ": " + json;
  return text + "\n}\n";
}

}  // namespace

int writtenTermCount(const TermsFile& terms) {
  return std::max(termCountOf(terms.value), terms.sigma ? termCountOf(*terms.sigma) : 0);
}

TermsFile readTermsFile(const std::string& path) { return readTermsFile(JsonSource::fromFile(path)); }

TermsFile readTermsFile(const JsonSource& source) { return TermsReader(source).read(); }

void writeTermsFile(const std::string& path, const TermsFile& terms) {
  writeFileAtomically(path, termsFileText(path, terms));
}

}  // namespace imucal::io
