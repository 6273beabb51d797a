#include "core/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <vector>

namespace flexdyn::io {
namespace {

constexpr size_t kBufferSize = 1 << 16;

std::string Quote(const std::string& path) { return "'" + path + "'"; }

// write(2) all of [data, data + size), retrying on EINTR and short writes; errno on failure.
bool WriteAll(int fd, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (n == 0) {
      errno = EIO;
      return false;
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

// fsync, where the file supports it (a device such as /dev/null does not: EINVAL).
bool SyncIfSupported(int fd) {
  if (::fsync(fd) == 0) return true;
  return errno == EINVAL || errno == ENOTSUP || errno == EROFS;
}

// The path a write replaces: symbolic links resolved (so the link itself survives), else as is.
std::string ResolveTarget(const std::string& path) {
  struct stat link {};
  if (::lstat(path.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) return path;
  char resolved[PATH_MAX];
  if (::realpath(path.c_str(), resolved) != nullptr) return resolved;
  // A dangling link: write where it points.
  std::vector<char> buffer(PATH_MAX);
  const ssize_t n = ::readlink(path.c_str(), buffer.data(), buffer.size() - 1);
  if (n <= 0) return path;
  const std::filesystem::path pointed(std::string(buffer.data(), static_cast<size_t>(n)));
  if (pointed.is_absolute()) return pointed.string();
  return (std::filesystem::path(path).parent_path() / pointed).string();
}

}  // namespace

AtomicFile::~AtomicFile() { Abort(); }

bool AtomicFile::Fail(const std::string& what, int error_number) {
  if (error_.empty()) error_ = what + ": " + std::strerror(error_number);
  return false;
}

bool AtomicFile::Open(const std::string& path, std::string* error) {
  Abort();
  path_ = path;
  error_.clear();
  buffer_.clear();
  auto fail = [&](const std::string& message) {
    if (error != nullptr) *error = message;
    return false;
  };
  if (path.empty()) return fail("no output file name given");
  target_ = ResolveTarget(path);
  struct stat existing {};
  const bool exists = ::stat(target_.c_str(), &existing) == 0;
  if (exists && S_ISDIR(existing.st_mode)) return fail(Quote(path) + " is a directory");
  if (exists && !S_ISREG(existing.st_mode)) {
    // A device or FIFO: never replaced, written in place.
    fd_ = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) return fail("cannot write " + Quote(path) + ": " + std::strerror(errno));
    direct_ = true;
    temp_ = target_;
    return true;
  }
  direct_ = false;
  std::filesystem::path dir = std::filesystem::path(target_).parent_path();
  const std::string name = std::filesystem::path(target_).filename().string();
  if (name.empty()) return fail(Quote(path) + " names a directory, not a file");
  std::string temp = (dir.empty() ? std::filesystem::path(name) : dir / name).string() +
                     ".XXXXXX.part";
  fd_ = ::mkstemps(temp.data(), 5);
  if (fd_ < 0) {
    const int e = errno;
    return fail("cannot write " + Quote(path) + ": cannot create a temporary file in " +
                Quote(dir.empty() ? std::string(".") : dir.string()) + ": " + std::strerror(e));
  }
  ::fcntl(fd_, F_SETFD, FD_CLOEXEC);
  temp_ = temp;
  // Keep the permissions of an existing file; otherwise the usual 0666 & ~umask.
  mode_t mode = 0;
  if (exists) {
    mode = existing.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  ::fchmod(fd_, mode);
  return true;
}

bool AtomicFile::Flush() {
  if (!error_.empty()) return false;
  if (buffer_.empty()) return true;
  if (!WriteAll(fd_, buffer_.data(), buffer_.size()))
    return Fail("cannot write " + Quote(direct_ ? path_ : temp_), errno);
  buffer_.clear();
  return true;
}

bool AtomicFile::Write(const char* data, size_t size) {
  if (fd_ < 0) {
    if (error_.empty()) error_ = "internal error: write to " + Quote(path_) + " before Open";
    return false;
  }
  if (!error_.empty()) return false;
  buffer_.append(data, size);
  if (buffer_.size() >= kBufferSize) return Flush();
  return true;
}

bool AtomicFile::Commit(std::string* error) {
  auto fail = [&]() {
    if (error != nullptr) *error = error_;
    Abort();
    return false;
  };
  if (fd_ < 0) {
    if (error_.empty()) error_ = "internal error: " + Quote(path_) + " is not open";
    return fail();
  }
  if (!Flush()) return fail();
  if (!SyncIfSupported(fd_)) {
    Fail("cannot write " + Quote(direct_ ? path_ : temp_), errno);
    return fail();
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    Fail("cannot write " + Quote(direct_ ? path_ : temp_), errno);
    if (!direct_) ::unlink(temp_.c_str());
    temp_.clear();
    if (error != nullptr) *error = error_;
    return false;
  }
  if (direct_) {
    temp_.clear();
    return true;
  }
  if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
    Fail("cannot rename " + Quote(temp_) + " to " + Quote(path_), errno);
    ::unlink(temp_.c_str());
    temp_.clear();
    if (error != nullptr) *error = error_;
    return false;
  }
  temp_.clear();
  // Make the rename itself durable.
  std::filesystem::path dir = std::filesystem::path(target_).parent_path();
  if (dir.empty()) dir = ".";
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
  return true;
}

void AtomicFile::Abort() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  if (!direct_ && !temp_.empty()) ::unlink(temp_.c_str());
  temp_.clear();
  buffer_.clear();
}

bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error) {
  AtomicFile file;
  if (!file.Open(path, error)) return false;
  file.Write(text);
  return file.Commit(error);
}

bool WriteFileAtomicallyWith(
    const std::string& path,
    const std::function<bool(const std::string& temp_path, std::string* error)>& write,
    std::string* error) {
  AtomicFile file;
  if (!file.Open(path, error)) return false;
  auto run_writer = [&](const std::string& where) {
    std::string message;
    bool ok = false;
    try {
      ok = write(where, &message);
    } catch (const std::exception& e) {
      message = e.what();
    }
    if (!ok && error != nullptr)
      *error = message.empty() ? "cannot write '" + path + "'" : message;
    return ok;
  };
  if (!file.direct()) {
    // The writer (re)writes the .part by name; it is then synced and renamed.
    if (!run_writer(file.temp_path())) return false;  // ~AtomicFile removes the .part
    const int fd = ::open(file.temp_path().c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || !SyncIfSupported(fd)) {
      if (error != nullptr) *error = "cannot write '" + file.temp_path() + "': " + std::strerror(errno);
      if (fd >= 0) ::close(fd);
      return false;
    }
    ::close(fd);
    return file.Commit(error);
  }
  // A device/FIFO: the writer writes a scratch file, which is then copied in, checked.
  std::error_code ec;
  std::string scratch =
      (std::filesystem::temp_directory_path(ec) / "flexdyn-out.XXXXXX.part").string();
  const int scratch_fd = ::mkstemps(scratch.data(), 5);
  if (scratch_fd < 0) {
    if (error != nullptr) *error = std::string("cannot create a scratch file: ") + std::strerror(errno);
    return false;
  }
  ::close(scratch_fd);
  struct Remove {
    std::string p;
    ~Remove() { ::unlink(p.c_str()); }
  } remove{scratch};
  if (!run_writer(scratch)) return false;
  const int in = ::open(scratch.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) {
    if (error != nullptr) *error = "cannot read back '" + scratch + "': " + std::strerror(errno);
    return false;
  }
  std::vector<char> buffer(kBufferSize);
  for (;;) {
    const ssize_t n = ::read(in, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    if (!file.Write(buffer.data(), static_cast<size_t>(n))) break;
  }
  ::close(in);
  return file.Commit(error);
}

}  // namespace flexdyn::io
