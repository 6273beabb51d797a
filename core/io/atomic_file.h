#pragma once
// Writing an output file so that it is never lost or half-written: the content goes to a
// temporary `<target>.XXXXXX.part` in the target's directory, is fsync'ed, then renamed over the
// target (and the directory fsync'ed). On any failure the `.part` is removed and the target is
// left as it was. A target that exists and is not a regular file (a device such as /dev/null or
// /dev/full, a FIFO) is never replaced: it is written directly and every write is checked. A
// symbolic link is followed (the file it points to is replaced, the link kept).

#include <functional>
#include <string>

namespace flexdyn::io {

/// One output file being written. Open() before the work that produces the content (so that an
/// unwritable target is known early), Write() the content, Commit() to put it in place. An
/// AtomicFile destroyed without a successful Commit() removes its temporary file.
class AtomicFile {
 public:
  AtomicFile() = default;
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Creates the temporary file next to `path` (or opens a non-regular target for writing).
  /// False with *error ("cannot write 'out/x.csv': Permission denied") if it cannot.
  bool Open(const std::string& path, std::string* error);
  /// Appends bytes (buffered). False, once and for good, after a write error (see Commit).
  bool Write(const char* data, size_t size);
  bool Write(const std::string& text) { return Write(text.data(), text.size()); }
  /// Flushes, fsyncs and renames over the target. False with *error on any failure (the
  /// first write error included: "cannot write '/dev/full': No space left on device"); the
  /// temporary file is removed then.
  bool Commit(std::string* error);
  /// Removes the temporary file (nothing is written to the target). Idempotent.
  void Abort();

  bool is_open() const { return fd_ >= 0; }
  const std::string& target() const { return target_; }
  /// The file the content goes to: the `.part`, or the target itself when it is not regular.
  const std::string& temp_path() const { return temp_; }
  /// True when the target is a device/FIFO written in place.
  bool direct() const { return direct_; }

 private:
  bool Flush();
  bool Fail(const std::string& what, int error_number);

  int fd_ = -1;
  bool direct_ = false;
  std::string path_;    // as given, for messages
  std::string target_;  // the file replaced (symbolic links resolved)
  std::string temp_;
  std::string buffer_;
  std::string error_;  // first failure, reported by Commit
};

/// Writes `text` to `path` through an AtomicFile.
bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error);

/// For writers that need a file name (they open and write it themselves): `write(temp_path)`
/// writes the complete file at temp_path (returning false with *error, or throwing, on failure),
/// then it is fsync'ed and renamed over `path`. A non-regular target gets a copy of what was
/// written, with every write checked. The temporary file is removed on any failure.
bool WriteFileAtomicallyWith(const std::string& path,
                             const std::function<bool(const std::string& temp_path,
                                                      std::string* error)>& write,
                             std::string* error);

}  // namespace flexdyn::io
