#pragma once
// Result, truth and discrete-calibration files (DESIGN.md section 9):
//   {"units": "SI", "terms": {"Bgx": {"value": v, "sigma": s}, ...}, ...more keys}
// sigma is absent in truth files. The nine g-sensitivity terms (Gxx ... Gzz) are
// written where any of them is not 0 and read where the file has them (all or none).

#include <QJsonObject>
#include <map>
#include <optional>
#include <string>

#include "imucal/model/error_model.h"

namespace imucal::io {

class JsonSource;

/// Term i's name as a JSON key ("Bgx", ...).
QString termKey(int i);

struct TermsFile {
  TermVector value = TermVector::Zero();
  std::optional<TermVector> sigma;  ///< present when every term has one
  QJsonObject extra;                ///< the keys other than "units" and "terms"
  /// Written beside `extra`'s keys (not read): members whose value is JSON text already,
  /// for the long series (a result's history) that QJsonValue formats slowly.
  std::map<QString, std::string> extraJson;
  int termCount = kBaseTermCount;   ///< read: 21, or 30 where the file has G
};

/// Reads a terms file. Throws InputError for a missing term, a units other than "SI",
/// a value that is not a finite number, a negative sigma, or sigma on some terms only.
TermsFile readTermsFile(const std::string& path);
/// The same from a file already parsed, for readers that need more of it.
TermsFile readTermsFile(const JsonSource& source);

/// The terms a file of `terms` holds: 30 where any G value or sigma is not 0, else 21.
int writtenTermCount(const TermsFile& terms);

/// Writes one atomically: units, terms (with sigma where given), then the keys of `extra`
/// and `extraJson` in sorted order.
void writeTermsFile(const std::string& path, const TermsFile& terms);

}  // namespace imucal::io
