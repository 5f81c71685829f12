#pragma once
// Every file the programs write goes through here, so that nothing is ever lost or
// half-written (DESIGN.md section 11). writeFileAtomically puts the bytes in a temporary
// file beside the target, checks every write (a short write is continued, a failed one
// is an error), syncs it to the disk, and only then renames it over the target: a full
// disk, a failed write or a failed sync leaves the old file as it was. AppendedFile
// appends through the same checked calls (a session's imu.csv).
//
// Tests inject a failure into any of those system calls in turn (SQLite's test VFS
// idea, without LD_PRELOAD or root): setWriteFaultHook.

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace imucal::io {

/// A file that could not be written: "cannot write PATH: REASON", the reason in the
/// system's words ("no space left on device"). Not bad input: the job failed.
class WriteError : public std::runtime_error {
 public:
  WriteError(std::string path, std::string reason);

  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string path_;
  std::string reason_;
};

/// Writes `bytes` to `path` atomically: the file appears, or replaces the old one, only
/// when complete and on the disk. Throws WriteError; the old file, if any, is then
/// unchanged and no temporary file is left.
void writeFileAtomically(const std::string& path, std::string_view bytes);

/// A file written as data arrive (a session's imu.csv): created or emptied when opened,
/// then appended to and synced.
class AppendedFile {
 public:
  /// Creates or empties `path`. Throws WriteError.
  explicit AppendedFile(const std::string& path);
  ~AppendedFile();
  AppendedFile(const AppendedFile&) = delete;
  AppendedFile& operator=(const AppendedFile&) = delete;

  /// Writes `pending` to the end of the file and syncs it to the disk. What reached the
  /// file is taken off the front of `pending`, also when it throws WriteError, so a
  /// later call writes the rest and no byte twice.
  void appendAndSync(std::string& pending);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

/// The system calls a write makes, as a fault hook sees them.
enum class FileCall { Open, Write, Sync, Close, Rename };

/// What a fault hook makes of a call: 0 runs it; an errno value (ENOSPC, EIO, ...) fails
/// it with that error; kShortWrite makes a write write half its bytes, as a kernel may.
using WriteFaultHook = std::function<int(FileCall call)>;
inline constexpr int kShortWrite = -1;

/// For tests: the hook every write of this process asks before each of its system calls
/// (an empty function removes it).
void setWriteFaultHook(WriteFaultHook hook);

}  // namespace imucal::io
