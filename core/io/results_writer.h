#pragma once
// Writes a run's time history as CSV: a header row of column names, then one row per output
// time, full double precision. Written atomically (core/io/atomic_file.h: temporary file in the
// target's directory, fsync, rename; a device such as /dev/null is written in place, checked).

#include <string>

#include "core/integration/time_history.h"
#include "core/io/atomic_file.h"

namespace flexdyn::io {

/// Writes `history` to `path` (missing parent directories are created). False with *error if
/// the file cannot be written; an existing file at `path` is then left as it was.
bool WriteResultsCsv(const integration::TimeHistory& history, const std::string& path,
                     std::string* error);

/// The same into a file opened beforehand (AtomicFile::Open, e.g. before a run, so that an
/// unwritable output is reported before the work): writes and commits it.
bool WriteResultsCsv(const integration::TimeHistory& history, AtomicFile* file,
                     std::string* error);

/// Creates the missing parent directories of `path` and opens it (AtomicFile::Open).
bool OpenResultsFile(const std::string& path, AtomicFile* file, std::string* error);

}  // namespace flexdyn::io
