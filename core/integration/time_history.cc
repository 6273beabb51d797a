#include "core/integration/time_history.h"

#include <algorithm>
#include <stdexcept>

namespace flexdyn::integration {

void TimeHistory::SetColumns(std::vector<std::string> columns) {
  std::lock_guard<std::mutex> lock(mutex_);
  columns_ = std::move(columns);
  rows_.clear();
}

int TimeHistory::ColumnIndex(const std::string& name) const {
  for (size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == name) return static_cast<int>(i);
  return -1;
}

void TimeHistory::AppendRow(const Eigen::VectorXd& row) {
  if (row.size() != static_cast<int>(columns_.size()))
    throw std::invalid_argument("TimeHistory::AppendRow: row has " + std::to_string(row.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  std::lock_guard<std::mutex> lock(mutex_);
  rows_.push_back(row);
}

Eigen::MatrixXd TimeHistory::RowsFrom(int first_row) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const int first = std::max(0, first_row);
  const int n = std::max(0, static_cast<int>(rows_.size()) - first);
  Eigen::MatrixXd rows(n, static_cast<Eigen::Index>(columns_.size()));
  for (int i = 0; i < n; ++i) rows.row(i) = rows_[first + i].transpose();
  return rows;
}

int TimeHistory::RowAtOrBefore(double t_s) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (rows_.empty()) return -1;
  const auto after = std::upper_bound(rows_.begin(), rows_.end(), t_s,
                                      [](double t, const Eigen::VectorXd& row) { return t < row(0); });
  return std::max(0, static_cast<int>(after - rows_.begin()) - 1);
}

int TimeHistory::num_rows() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(rows_.size());
}

Eigen::VectorXd TimeHistory::Row(int i) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rows_.at(i);
}

std::vector<double> TimeHistory::Column(const std::string& name) const {
  const int c = ColumnIndex(name);
  if (c < 0) throw std::invalid_argument("TimeHistory: no column '" + name + "'");
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<double> values;
  values.reserve(rows_.size());
  for (const Eigen::VectorXd& r : rows_) values.push_back(r(c));
  return values;
}

Eigen::MatrixXd TimeHistory::Snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  Eigen::MatrixXd all(rows_.size(), columns_.size());
  for (size_t i = 0; i < rows_.size(); ++i) all.row(i) = rows_[i].transpose();
  return all;
}

}  // namespace flexdyn::integration
