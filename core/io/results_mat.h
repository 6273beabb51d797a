#pragma once
// Writes a run's time history as a MAT-file (docs/model-format.md "Results files"), for MATLAB,
// Octave and Python (scipy.io.loadmat) users. No structs, so every reader sees plain arrays:
//   results   double, rows x columns: one row per output time, the CSV's columns in its order
//             (column 1 is t, s; SI units as in the CSV)
//   columns   1 x columns cell array of strings: the CSV header (MATLAB S.columns{k};
//             SciPy [c[0] for c in S["columns"][0]])
//   column_names  columns x width char matrix of the same names, blank-padded (MATLAB
//             cellstr(S.column_names); SciPy [s.rstrip() for s in S["column_names"]])
// Level 5 with compressed variables by default (MATLAB `save -v7`), v7.3 (HDF5) on request.
// Written to a temporary beside `path`, then renamed: an existing file is replaced only whole.

#include <string>

#include "core/integration/time_history.h"
#include "core/io/mat_file.h"

namespace flexdyn::io {

/// Writes `history` to `path`. False with *error (naming the file) if it cannot be written; an
/// existing file at `path` is then left as it was.
bool WriteResultsMat(const integration::TimeHistory& history, const std::string& path,
                     std::string* error, MatVersion version = MatVersion::kV5);

/// True if `path` ends in ".mat" (any case): the results go to a MAT-file rather than a CSV.
bool IsMatPath(const std::string& path);

}  // namespace flexdyn::io
