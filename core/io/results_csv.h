#pragma once
// Reader for the CSV results files written by `flexdyn-cli simulate` (one header row of column
// names such as t, H_x, H_y, H_z, L_x, L_y, L_z, energy, closure_error, hinge.<name>.theta1, ...,
// then one numeric row per output time). Columns are looked up by name, so extra or reordered
// columns are fine. Plus the small post-processing steps the plot tool needs (norms, drift), kept
// here so they are Qt-free and unit-tested.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/integration/time_history.h"
#include "core/model/diagnostics.h"

namespace flexdyn::io {

/// A results table: num_columns() named columns of num_rows() values each, in file order.
class ResultsTable {
 public:
  ResultsTable() = default;
  /// Throws std::invalid_argument if the sizes differ or a name repeats.
  ResultsTable(std::vector<std::string> names, std::vector<std::vector<double>> columns);

  int num_rows() const { return columns_.empty() ? 0 : static_cast<int>(columns_[0].size()); }
  int num_columns() const { return static_cast<int>(names_.size()); }
  const std::vector<std::string>& names() const { return names_; }

  /// Index of the column called `name`, or -1.
  int FindColumn(const std::string& name) const;
  bool HasColumn(const std::string& name) const { return FindColumn(name) >= 0; }
  /// Column `name` (num_rows values); throws std::out_of_range naming the column if absent.
  const std::vector<double>& column(const std::string& name) const;
  const std::vector<double>& column(int index) const { return columns_.at(index); }

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

/// Parses CSV text. Blank lines and lines starting with '#' are skipped; the first other line is
/// the header. Cells are trimmed; "nan"/"inf" are accepted; an empty cell is NaN. Numbers are read
/// locale-independently (std::from_chars), so a GUI's setlocale() cannot turn '.' into ','.
/// Problems (no header, a non-numeric cell, a row with the wrong number of cells, a repeated
/// column name) are added to *diagnostics with file `source_name` and their line/column; the
/// result is std::nullopt if there was an error.
std::optional<ResultsTable> ParseResultsCsv(const std::string& text, const std::string& source_name,
                                            Diagnostics* diagnostics);

/// Reads and parses the file at `path` (see ParseResultsCsv); an unreadable file is an error.
std::optional<ResultsTable> ReadResultsCsv(const std::string& path, Diagnostics* diagnostics);

/// The table as a run's TimeHistory (same columns, one row per table row), e.g. to show a saved
/// run like a fresh one.
std::unique_ptr<integration::TimeHistory> ToTimeHistory(const ResultsTable& table);

/// Row-wise Euclidean norm sqrt(x^2 + y^2 + z^2) of three equally long series.
/// Throws std::invalid_argument if the lengths differ.
std::vector<double> CalcRowNorm(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& z);

/// Change of a monitored quantity from its first value, for drift plots.
struct ChangeFromInitial {
  std::vector<double> values;  ///< relative: (y - y0) / |y0|; absolute: y - y0 (units of y)
  bool relative = true;        ///< false when |y0| <= absolute_floor (relative change undefined)
};

/// Relative change (y - y0)/|y0| of `y`, or the absolute change y - y0 if |y0| <= absolute_floor
/// (e.g. a body at rest has zero momentum, where a relative drift means nothing). Empty in, empty out.
ChangeFromInitial CalcChangeFromInitial(const std::vector<double>& y, double absolute_floor = 1e-12);

/// The drift convention of every monitor (flexdyn-plot and the workbench's live monitors): the
/// factor that turns a change from the initial value into a drift, 1/|y0|, or 1 (the absolute
/// change) when |y0| <= absolute_floor; *relative (optional) says which.
double DriftScale(double y0, double absolute_floor = 1e-12, bool* relative = nullptr);

/// Magnitudes of the drifts of rows [first, size) of growing series, for plots that append as a
/// run goes (rows before `first` are not recomputed; y0 is always row 0). Each output is cleared
/// and gets one value per new row:
///   scalar: |y - y0| s;   vector v = (x, y, z): |v|, ||v| - |v0|| s and |v - v0| s,
/// with s = DriftScale of |y0| or |v0|. Returns whether the drift is relative.
bool AppendScalarDrift(const std::vector<double>& y, size_t first, std::vector<double>* drift,
                       double absolute_floor = 1e-12);
bool AppendVectorDrift(const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& z, size_t first, std::vector<double>* norm,
                       std::vector<double>* norm_drift, std::vector<double>* vector_drift,
                       double absolute_floor = 1e-12);

/// Drift of a vector series v = (x, y, z) from its first sample: |v - v0| / |v0|, or the absolute
/// |v - v0| if |v0| <= absolute_floor. Catches direction errors that the drift of |v| misses (a
/// conserved inertial momentum vector must keep its direction too). Throws std::invalid_argument
/// if the lengths differ.
ChangeFromInitial CalcVectorDriftFromInitial(const std::vector<double>& x,
                                             const std::vector<double>& y,
                                             const std::vector<double>& z,
                                             double absolute_floor = 1e-12);

}  // namespace flexdyn::io
