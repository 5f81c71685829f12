#pragma once
// Writing files so that nothing is ever half-written: the bytes go to a temporary file
// beside the target, which is renamed over it only when everything was written.

#include <string>
#include <string_view>

namespace imucal::io {

/// Writes `bytes` to `path` atomically; throws InputError (with the path and the
/// system's reason) when the file cannot be written. A failed write leaves no file.
void writeFileAtomically(const std::string& path, std::string_view bytes);

}  // namespace imucal::io
