#pragma once
// What the libFuzzer targets share: the input as a file (the readers read paths), and
// the readers' contract (DESIGN.md section 11): bad input throws InputError naming the
// file it came from, nothing else; a break of the contract aborts, which libFuzzer
// reports as a crash with the input that caused it.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "imucal/io/imu_log_csv.h"
#include "imucal/io/input_error.h"

namespace imucal::fuzz {

[[noreturn]] inline void contractBroken(const std::string& what) {
  std::fprintf(stderr, "reader contract broken: %s\n", what.c_str());
  std::abort();
}

inline void require(bool holds, const std::string& what) {
  if (!holds) contractBroken(what);
}

/// A file of this process's own in the temporary folder, named `name`.
inline std::string scratchPath(const std::string& name) {
  const char* folder = std::getenv("TMPDIR");
  return std::string(folder && *folder ? folder : "/tmp") + "/imucal-fuzz-" + std::to_string(getpid()) + "-" + name;
}

/// Writes the fuzzer's input to `path`.
inline void writeInput(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  require(file != nullptr, "cannot write the scratch file " + path);
  const bool written = std::fwrite(data, 1, size, file) == size;
  require(std::fclose(file) == 0 && written, "cannot write the scratch file " + path);
}

/// Runs `read` on input from `file`: returns whether it accepted the input. An
/// InputError must name `file`; any other exception breaks the contract.
template <typename Read>
bool accepts(const std::string& file, Read&& read) {
  try {
    read();
    return true;
  } catch (const io::InputError& e) {
    require(e.file() == file, "an InputError names '" + e.file() + "', not '" + file + "': " + e.what());
    require(!e.reason().empty(), std::string("an InputError without a reason: ") + e.what());
  } catch (const std::exception& e) {
    contractBroken(std::string("not an InputError: ") + e.what());
  }
  return false;
}

/// A value read back after writing: the same, or within a few rounding steps where a
/// unit conversion stands between (relative 1e-12).
inline bool same(double a, double b) {
  return a == b || std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
}

/// What a log that any reader accepted holds: samples at a finite rate, each finite, in
/// rising time.
inline void requireSoundLog(const io::ImuLog& log) {
  require(!log.samples.empty() && log.sampleRate > 0.0 && std::isfinite(log.sampleRate), "no samples or rate");
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    const ImuSample& s = log.samples[i];
    require(std::isfinite(s.t) && s.gyro.allFinite() && s.accel.allFinite(), "a sample that is not finite");
    require(i == 0 || s.t > log.samples[i - 1].t, "times out of order");
  }
}

}  // namespace imucal::fuzz
