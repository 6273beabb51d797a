#include "widgets/run_series.h"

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
  int next = num_history_columns_;  // monitor columns in the order the constructor named them
  if (h_columns_[0] >= 0) {
    const int norm = next++, norm_drift = next++, vector_drift = next++;
    const std::vector<double>& hx = values_[h_columns_[0]];
    const std::vector<double>& hy = values_[h_columns_[1]];
    const std::vector<double>& hz = values_[h_columns_[2]];
    for (int i = first_row; i < row_count_; ++i) {
      appendValue(norm, std::sqrt(hx[i] * hx[i] + hy[i] * hy[i] + hz[i] * hz[i]));
    }
    const double h0 = values_[norm].front();
    h_relative_ = std::abs(h0) > kZeroInitialValue;
    const double scale = h_relative_ ? 1.0 / std::abs(h0) : 1.0;
    for (int i = first_row; i < row_count_; ++i) {
      appendValue(norm_drift, std::abs(values_[norm][i] - h0) * scale);
      const double dx = hx[i] - hx[0], dy = hy[i] - hy[0], dz = hz[i] - hz[0];
      appendValue(vector_drift, std::sqrt(dx * dx + dy * dy + dz * dz) * scale);
    }
  }
  if (l_columns_[0] >= 0) {
    const int norm = next++;
    const std::vector<double>& lx = values_[l_columns_[0]];
    const std::vector<double>& ly = values_[l_columns_[1]];
    const std::vector<double>& lz = values_[l_columns_[2]];
    for (int i = first_row; i < row_count_; ++i) {
      appendValue(norm, std::sqrt(lx[i] * lx[i] + ly[i] * ly[i] + lz[i] * lz[i]));
    }
  }
  if (energy_column_ >= 0) {
    const int drift = next++;
    const std::vector<double>& energy = values_[energy_column_];
    const double e0 = energy.front();
    energy_relative_ = std::abs(e0) > kZeroInitialValue;
    const double scale = energy_relative_ ? 1.0 / std::abs(e0) : 1.0;
    for (int i = first_row; i < row_count_; ++i) appendValue(drift, std::abs(energy[i] - e0) * scale);
  }
}

}  // namespace flexdyn::widgets
