#pragma once
// Results of a run: named columns, one row per output time. Rows are appended by the running
// simulation and may be read from another thread meanwhile (the GUI plots a run as it goes).
// The columns are set before the rows (SetColumns) and not changed while another thread reads.

#include <Eigen/Core>
#include <mutex>
#include <string>
#include <vector>

namespace flexdyn::integration {

class TimeHistory {
 public:
  TimeHistory() = default;
  explicit TimeHistory(std::vector<std::string> columns) : columns_(std::move(columns)) {}

  void SetColumns(std::vector<std::string> columns);
  const std::vector<std::string>& columns() const { return columns_; }
  /// Index of a column by name, -1 if absent.
  int ColumnIndex(const std::string& name) const;

  void AppendRow(const Eigen::VectorXd& row);
  int num_rows() const;
  Eigen::VectorXd Row(int i) const;
  /// The last row whose time (column 0) is <= t_s: what a playback at time t_s shows (row 0
  /// before the first time; -1 when there are no rows). Rows are in time order.
  int RowAtOrBefore(double t_s) const;
  /// One column's values over all rows so far.
  std::vector<double> Column(const std::string& name) const;
  /// Consistent copy of all rows appended so far (rows x columns).
  Eigen::MatrixXd Snapshot() const;
  /// Copy of the rows from `first_row` (0-based) to the last appended so far (rows x columns;
  /// no rows if first_row >= num_rows()): what a live plot appends since its last update.
  Eigen::MatrixXd RowsFrom(int first_row) const;

 private:
  std::vector<std::string> columns_;
  mutable std::mutex mutex_;
  std::vector<Eigen::VectorXd> rows_;
};

}  // namespace flexdyn::integration
