#pragma once
// The range of every number of the spec file, in the file's units (README, "Limits"):
// the reader refuses a spec whose numbers validateSpec() accepts but lie beyond these.

#include <optional>
#include <string_view>

namespace imucal::io {

struct SpecLimit {
  double low;
  double high;
  bool zeroAllowed = false;  ///< 0 ("none") is accepted below `low`
};

/// The range of the key "section.name" ("sample_rate_hz" at the top level); nullopt for
/// a key with no range of its own.
std::optional<SpecLimit> specLimit(std::string_view key);

}  // namespace imucal::io
