#include "widgets/run_series.h"

#include "core/io/results_csv.h"

#include <cmath>
#include <stdexcept>

namespace flexdyn::widgets {
namespace {

// Below this an initial value counts as zero and drifts are absolute (io::CalcChangeFromInitial's
// default absolute_floor).
constexpr double kZeroInitialValue = 1e-12;

}  // namespace

void ColumnRange::add(double v) {
  if (!std::isfinite(v)) return;
  if (empty()) {
    min = max = v;
  } else {
    if (v < min) min = v;
    if (v > max) max = v;
  }
  if (v > 0.0 && (min_positive == 0.0 || v < min_positive)) min_positive = v;
}

RunSeries::RunSeries(std::shared_ptr<const integration::TimeHistory> history)
    : history_(std::move(history)) {
  if (!history_) throw std::invalid_argument("RunSeries: null history");
  names_ = history_->columns();
  num_history_columns_ = static_cast<int>(names_.size());
  const char* kAxes[] = {"_x", "_y", "_z"};
  bool have_h = true, have_l = true;
  for (int i = 0; i < 3; ++i) {
    h_columns_[i] = history_->ColumnIndex(std::string("H") + kAxes[i]);
    l_columns_[i] = history_->ColumnIndex(std::string("L") + kAxes[i]);
    have_h = have_h && h_columns_[i] >= 0;
    have_l = have_l && l_columns_[i] >= 0;
  }
  if (!have_h) h_columns_[0] = -1;
  if (!have_l) l_columns_[0] = -1;
  energy_column_ = history_->ColumnIndex("energy");
  if (have_h) names_.insert(names_.end(), {kHNormColumn, kHNormDriftColumn, kHDriftColumn});
  if (have_l) names_.push_back(kLNormColumn);
  if (energy_column_ >= 0) names_.push_back(kEnergyDriftColumn);
  values_.resize(names_.size());
  ranges_.resize(names_.size());
  for (ColumnRange& r : ranges_) r.clear();
  update();
}

int RunSeries::columnIndex(const std::string& name) const {
  for (size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<int>(i);
  return -1;
}

bool RunSeries::driftIsRelative(const std::string& drift_column) const {
  if (drift_column == kEnergyDriftColumn) return energy_relative_;
  return h_relative_;
}

void RunSeries::appendValue(int index, double v) {
  values_[index].push_back(v);
  ranges_[index].add(v);
}

int RunSeries::update() {
  const Eigen::MatrixXd rows = history_->RowsFrom(row_count_);
  const int n = static_cast<int>(rows.rows());
  if (n == 0) return 0;
  const int first_row = row_count_;
  for (int c = 0; c < num_history_columns_; ++c) {
    for (int i = 0; i < n; ++i) appendValue(c, rows(i, c));  // column-major: contiguous
  }
  row_count_ += n;
  appendMonitorRows(first_row);
  return n;
}

void RunSeries::appendMonitorRows(int first_row) {
  // The drifts are the core's (io::AppendVectorDrift / AppendScalarDrift: flexdyn-plot's
  // convention); this only appends them to the cached columns.
  int next = num_history_columns_;  // monitor columns in the order the constructor named them
  const size_t first = static_cast<size_t>(first_row);
  std::vector<double> norm, norm_drift, vector_drift;
  if (h_columns_[0] >= 0) {
    const int norm_column = next++, norm_drift_column = next++, vector_drift_column = next++;
    h_relative_ = io::AppendVectorDrift(values_[h_columns_[0]], values_[h_columns_[1]],
                                        values_[h_columns_[2]], first, &norm, &norm_drift,
                                        &vector_drift, kZeroInitialValue);
    for (size_t i = 0; i < norm.size(); ++i) {
      appendValue(norm_column, norm[i]);
      appendValue(norm_drift_column, norm_drift[i]);
      appendValue(vector_drift_column, vector_drift[i]);
    }
  }
  if (l_columns_[0] >= 0) {
    const int norm_column = next++;
    io::AppendVectorDrift(values_[l_columns_[0]], values_[l_columns_[1]], values_[l_columns_[2]],
                          first, &norm, &norm_drift, &vector_drift, kZeroInitialValue);
    for (double v : norm) appendValue(norm_column, v);
  }
  if (energy_column_ >= 0) {
    const int drift_column = next++;
    std::vector<double> drift;
    energy_relative_ = io::AppendScalarDrift(values_[energy_column_], first, &drift, kZeroInitialValue);
    for (double v : drift) appendValue(drift_column, v);
  }
}

}  // namespace flexdyn::widgets
