#include "imucal/io/atomic_file.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <fcntl.h>
#include <mutex>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>
#include <utility>

namespace imucal::io {

namespace {

/// Bytes per write call: a large file takes several, each checked (and each a place
/// where a test injects a fault).
constexpr std::size_t kChunk = 64 * 1024;

std::mutex hookMutex;
WriteFaultHook faultHook;

/// The hook's verdict on `call`: 0 to run it.
int injected(FileCall call) {
  const std::lock_guard<std::mutex> lock(hookMutex);
  return faultHook ? faultHook(call) : 0;
}

/// The system's reason for `error`, as the rest of a sentence ("no space left on device").
std::string reasonOf(int error) {
  std::string text = std::generic_category().message(error);
  if (text.size() > 1 && std::isupper(static_cast<unsigned char>(text[0])) &&
      std::islower(static_cast<unsigned char>(text[1])))  // not "I/O error"
    text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  return text;
}

[[noreturn]] void fail(const std::string& path, int error) { throw WriteError(path, reasonOf(error)); }

/// Runs `call` through the hook: the injected error, or the call's own result.
template <typename Call>
long long checked(FileCall kind, Call&& call) {
  if (const int error = injected(kind); error > 0) {
    errno = error;
    return -1;
  }
  return static_cast<long long>(call());
}

/// Writes all of `bytes` at the end of `fd`, continuing short writes; `written` counts
/// what reached the file. Throws WriteError.
void writeAll(int fd, std::string_view bytes, const std::string& path, std::size_t& written) {
  while (written < bytes.size()) {
    std::size_t size = std::min(kChunk, bytes.size() - written);
    const int verdict = injected(FileCall::Write);
    if (verdict > 0) fail(path, verdict);
    if (verdict == kShortWrite) size = (size + 1) / 2;
    const ssize_t n = ::write(fd, bytes.data() + written, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(path, errno);
    if (n == 0) fail(path, EIO);  // a regular file takes at least one byte or says why
    written += static_cast<std::size_t>(n);
  }
}

void syncAll(int fd, const std::string& path) {
  if (checked(FileCall::Sync, [&] { return ::fsync(fd); }) != 0) fail(path, errno);
}

/// The file descriptor, or -1 with errno.
int openFile(const std::string& name, int flags) {
  for (;;) {
    const long long fd = checked(FileCall::Open, [&] { return ::open(name.c_str(), flags | O_CLOEXEC, 0666); });
    if (fd >= 0 || errno != EINTR) return static_cast<int>(fd);
  }
}

/// A name beside `path` that no other writer uses: ".NAME.PID-N.tmp".
std::string temporaryName(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const std::size_t slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return folder + "." + name + "." + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".tmp";
}

}  // namespace

WriteError::WriteError(std::string path, std::string reason)
    : std::runtime_error("cannot write " + path + ": " + reason), path_(std::move(path)), reason_(std::move(reason)) {}

void setWriteFaultHook(WriteFaultHook hook) {
  const std::lock_guard<std::mutex> lock(hookMutex);
  faultHook = std::move(hook);
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  std::string temporary;
  int fd = -1;
  for (int attempt = 0; fd < 0; ++attempt) {  // another process may hold the same name
    temporary = temporaryName(path);
    fd = openFile(temporary, O_WRONLY | O_CREAT | O_EXCL);
    if (fd < 0 && (errno != EEXIST || attempt > 100)) fail(path, errno);
  }
  struct stat old {};
  if (::stat(path.c_str(), &old) == 0) ::fchmod(fd, old.st_mode & 07777);  // the old file's permissions stay
  try {
    std::size_t written = 0;
    writeAll(fd, bytes, path, written);
    syncAll(fd, path);
    // close() may report a write the kernel deferred (NFS); on Linux the descriptor is
    // released whatever it returns, and EINTR is not a failure.
    const int verdict = injected(FileCall::Close);
    const int closed = ::close(fd);
    const int closeError = errno;
    fd = -1;
    if (verdict > 0) fail(path, verdict);
    if (closed != 0 && closeError != EINTR) fail(path, closeError);
    if (checked(FileCall::Rename, [&] { return ::rename(temporary.c_str(), path.c_str()); }) != 0) fail(path, errno);
  } catch (...) {
    if (fd >= 0) ::close(fd);
    ::unlink(temporary.c_str());
    throw;
  }
}

AppendedFile::AppendedFile(const std::string& path) : path_(path) {
  fd_ = openFile(path, O_WRONLY | O_CREAT | O_TRUNC | O_APPEND);
  if (fd_ < 0) fail(path, errno);
}

AppendedFile::~AppendedFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendedFile::appendAndSync(std::string& pending) {
  std::size_t written = 0;
  try {
    writeAll(fd_, pending, path_, written);
  } catch (const WriteError&) {
    pending.erase(0, written);
    throw;
  }
  pending.clear();
  syncAll(fd_, path_);
}

}  // namespace imucal::io
