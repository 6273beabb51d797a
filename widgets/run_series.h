#pragma once
// RunSeries: the GUI thread's copy of one run's TimeHistory, column by column, so that every plot
// of the run (monitor panel, channel browser) reads the same arrays and each row is copied once.
// update() appends the rows the simulation thread wrote since the last call.
//
// Besides the history's columns it carries the monitor quantities of CR-144020 appendix D that
// the drift plots show (the same quantities flexdyn-plot draws, app/plot/figures.cc, as
// magnitudes so that they fit a log axis):
//   H_norm, L_norm      |H| [N m s], |L| [N s]
//   H_norm_drift        | |H| - |H0| | / |H0|        (io::CalcChangeFromInitial of |H|)
//   H_drift             |H - H0| / |H0|             (io::CalcVectorDriftFromInitial)
//   energy_drift        |E - E0| / |E0|             (io::CalcChangeFromInitial of E)
// each absolute (not divided) when the initial value is <= 1e-12, as the io helpers do.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/integration/time_history.h"

namespace flexdyn::widgets {

inline constexpr const char* kTimeColumn = "t";
inline constexpr const char* kHNormColumn = "H_norm";
inline constexpr const char* kLNormColumn = "L_norm";
inline constexpr const char* kHNormDriftColumn = "H_norm_drift";
inline constexpr const char* kHDriftColumn = "H_drift";
inline constexpr const char* kEnergyDriftColumn = "energy_drift";

/// Range of the finite values of one column so far (for autoscaling without a pass over the data).
struct ColumnRange {
  double min = 0.0, max = 0.0;  ///< meaningless while empty()
  double min_positive = 0.0;    ///< smallest value > 0 (log axes); 0 if there is none
  bool empty() const { return !(min <= max); }
  void clear() { min = 1.0; max = -1.0; min_positive = 0.0; }
  void add(double v);
};

class RunSeries {
 public:
  /// Takes the history's columns as they are now (they must be set: see TimeHistory) and the
  /// rows present so far. Throws std::invalid_argument on a null history.
  explicit RunSeries(std::shared_ptr<const integration::TimeHistory> history);

  /// Appends the rows written since the last update; returns how many. GUI thread only.
  int update();

  /// History columns, then the monitor columns above (those whose inputs exist).
  const std::vector<std::string>& columns() const { return names_; }
  int numHistoryColumns() const { return num_history_columns_; }
  /// Index into columns() of `name`, -1 if absent.
  int columnIndex(const std::string& name) const;
  bool hasColumn(const std::string& name) const { return columnIndex(name) >= 0; }

  int rowCount() const { return row_count_; }
  /// rowCount() values of column `index` (0 <= index < columns().size()).
  const std::vector<double>& values(int index) const { return values_.at(index); }
  const ColumnRange& range(int index) const { return ranges_.at(index); }

  /// Whether a drift column (kHNormDriftColumn, ...) is relative to the initial value (true) or
  /// absolute because the initial value is ~0 (false). True before the first row.
  bool driftIsRelative(const std::string& drift_column) const;

  const integration::TimeHistory& history() const { return *history_; }

 private:
  void appendMonitorRows(int first_row);
  void appendValue(int index, double v);

  std::shared_ptr<const integration::TimeHistory> history_;
  std::vector<std::string> names_;
  int num_history_columns_ = 0;
  int row_count_ = 0;
  std::vector<std::vector<double>> values_;  // (columns) x (rows)
  std::vector<ColumnRange> ranges_;
  // History indices of H_x H_y H_z, L_x L_y L_z and energy; -1 if absent.
  int h_columns_[3] = {-1, -1, -1}, l_columns_[3] = {-1, -1, -1};
  int energy_column_ = -1;
  bool h_relative_ = true, energy_relative_ = true;
};

}  // namespace flexdyn::widgets
