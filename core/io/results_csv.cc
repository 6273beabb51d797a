#include "core/io/results_csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace flexdyn::io {
namespace {

std::string_view Trim(std::string_view s) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// One CSV cell with the 1-based column where it starts. Results files hold plain numbers and
// names without embedded commas, so no quoting rules beyond stripping a surrounding "..." pair.
struct Cell {
  std::string_view text;
  int column = 1;
};

std::vector<Cell> SplitCells(std::string_view line) {
  std::vector<Cell> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    const size_t end = comma == std::string_view::npos ? line.size() : comma;
    std::string_view cell = Trim(line.substr(start, end - start));
    if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') {
      cell = cell.substr(1, cell.size() - 2);
    }
    cells.push_back({cell, static_cast<int>(start) + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

// Locale-independent number parsing; accepts a leading '+', nan and inf (any case).
bool ParseNumber(std::string_view s, double* value) {
  if (s.empty()) {
    *value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (s.front() == '+') s.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), *value);
  return ec == std::errc() && ptr == s.data() + s.size();
}

}  // namespace

ResultsTable::ResultsTable(std::vector<std::string> names, std::vector<std::vector<double>> columns)
    : names_(std::move(names)), columns_(std::move(columns)) {
  if (names_.size() != columns_.size()) {
    throw std::invalid_argument("ResultsTable: " + std::to_string(names_.size()) + " names but " +
                                std::to_string(columns_.size()) + " columns");
  }
  for (size_t j = 0; j < columns_.size(); ++j) {
    if (columns_[j].size() != columns_[0].size()) {
      throw std::invalid_argument("ResultsTable: column '" + names_[j] + "' has " +
                                  std::to_string(columns_[j].size()) + " rows, column '" +
                                  names_[0] + "' has " + std::to_string(columns_[0].size()));
    }
    for (size_t k = 0; k < j; ++k) {
      if (names_[k] == names_[j]) {
        throw std::invalid_argument("ResultsTable: column name '" + names_[j] + "' repeats");
      }
    }
  }
}

int ResultsTable::FindColumn(const std::string& name) const {
  for (size_t j = 0; j < names_.size(); ++j) {
    if (names_[j] == name) return static_cast<int>(j);
  }
  return -1;
}

const std::vector<double>& ResultsTable::column(const std::string& name) const {
  const int j = FindColumn(name);
  if (j < 0) throw std::out_of_range("results table has no column '" + name + "'");
  return columns_[j];
}

std::optional<ResultsTable> ParseResultsCsv(const std::string& text, const std::string& source_name,
                                            Diagnostics* diagnostics) {
  const int errors_before = diagnostics->num_errors();
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  bool have_header = false;

  std::string_view rest(text);
  int line_number = 0;
  while (!rest.empty()) {
    const size_t newline = rest.find('\n');
    const std::string_view raw =
        newline == std::string_view::npos ? rest : rest.substr(0, newline);
    rest = newline == std::string_view::npos ? std::string_view() : rest.substr(newline + 1);
    ++line_number;
    const std::string_view line = Trim(raw);
    if (line.empty() || line.front() == '#') continue;

    const std::vector<Cell> cells = SplitCells(raw);
    const SourceLoc loc{source_name, line_number, 1};
    if (!have_header) {
      have_header = true;
      for (const Cell& cell : cells) {
        const std::string name(cell.text);
        const SourceLoc cell_loc{source_name, line_number, cell.column};
        if (name.empty()) {
          diagnostics->Error(cell_loc, "header", "empty column name");
        } else {
          for (const std::string& other : names) {
            if (other == name) {
              diagnostics->Error(cell_loc, "header", "column name '" + name + "' repeats");
            }
          }
        }
        names.push_back(name);
      }
      columns.resize(names.size());
      continue;
    }
    if (cells.size() != names.size()) {
      diagnostics->Error(loc, "row",
                         "row has " + std::to_string(cells.size()) + " cells, header has " +
                             std::to_string(names.size()),
                         "a truncated last line usually means the run was interrupted");
      continue;
    }
    for (size_t j = 0; j < cells.size(); ++j) {
      double value = 0.0;
      if (!ParseNumber(cells[j].text, &value)) {
        diagnostics->Error({source_name, line_number, cells[j].column}, names[j],
                           "'" + std::string(cells[j].text) + "' is not a number");
        value = std::numeric_limits<double>::quiet_NaN();
      }
      columns[j].push_back(value);
    }
    // A file with millions of bad cells should not produce millions of diagnostics.
    if (diagnostics->num_errors() - errors_before > 20) {
      diagnostics->Error({source_name, line_number, 0}, "", "too many errors; stopped reading");
      return std::nullopt;
    }
  }
  if (!have_header) {
    diagnostics->Error({source_name, 0, 0}, "header", "no header row (file is empty)",
                       "a results file starts with a row of column names, e.g. t,H_x,H_y,...");
  }
  if (diagnostics->num_errors() > errors_before) return std::nullopt;
  return ResultsTable(std::move(names), std::move(columns));
}

std::optional<ResultsTable> ReadResultsCsv(const std::string& path, Diagnostics* diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics->Error({path, 0, 0}, "", "cannot open results file for reading");
    return std::nullopt;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return ParseResultsCsv(buffer.str(), path, diagnostics);
}

std::unique_ptr<integration::TimeHistory> ToTimeHistory(const ResultsTable& table) {
  auto history = std::make_unique<integration::TimeHistory>(table.names());
  Eigen::VectorXd row(table.num_columns());
  for (int i = 0; i < table.num_rows(); ++i) {
    for (int c = 0; c < table.num_columns(); ++c) row(c) = table.column(c)[i];
    history->AppendRow(row);
  }
  return history;
}

std::vector<double> CalcRowNorm(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& z) {
  if (x.size() != y.size() || x.size() != z.size()) {
    throw std::invalid_argument("CalcRowNorm: series lengths " + std::to_string(x.size()) + ", " +
                                std::to_string(y.size()) + ", " + std::to_string(z.size()) +
                                " differ");
  }
  std::vector<double> norm(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    norm[i] = std::sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
  }
  return norm;
}

double DriftScale(double y0, double absolute_floor, bool* relative) {
  const bool is_relative = std::abs(y0) > absolute_floor;
  if (relative != nullptr) *relative = is_relative;
  return is_relative ? 1.0 / std::abs(y0) : 1.0;
}

bool AppendScalarDrift(const std::vector<double>& y, size_t first, std::vector<double>* drift,
                       double absolute_floor) {
  drift->clear();
  if (y.empty()) return true;
  bool relative = true;
  const double scale = DriftScale(y.front(), absolute_floor, &relative);
  for (size_t i = first; i < y.size(); ++i) drift->push_back(std::abs(y[i] - y.front()) * scale);
  return relative;
}

bool AppendVectorDrift(const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& z, size_t first, std::vector<double>* norm,
                       std::vector<double>* norm_drift, std::vector<double>* vector_drift,
                       double absolute_floor) {
  if (x.size() != y.size() || x.size() != z.size())
    throw std::invalid_argument("AppendVectorDrift: the three series differ in length");
  norm->clear();
  norm_drift->clear();
  vector_drift->clear();
  if (x.empty()) return true;
  const double norm0 = std::sqrt(x[0] * x[0] + y[0] * y[0] + z[0] * z[0]);
  bool relative = true;
  const double scale = DriftScale(norm0, absolute_floor, &relative);
  for (size_t i = first; i < x.size(); ++i) {
    const double n = std::sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
    const double dx = x[i] - x[0], dy = y[i] - y[0], dz = z[i] - z[0];
    norm->push_back(n);
    norm_drift->push_back(std::abs(n - norm0) * scale);
    vector_drift->push_back(std::sqrt(dx * dx + dy * dy + dz * dz) * scale);
  }
  return relative;
}

ChangeFromInitial CalcChangeFromInitial(const std::vector<double>& y, double absolute_floor) {
  ChangeFromInitial change;
  if (y.empty()) return change;
  const double y0 = y.front();
  const double scale = DriftScale(y0, absolute_floor, &change.relative);
  change.values.resize(y.size());
  for (size_t i = 0; i < y.size(); ++i) change.values[i] = (y[i] - y0) * scale;
  return change;
}

ChangeFromInitial CalcVectorDriftFromInitial(const std::vector<double>& x,
                                             const std::vector<double>& y,
                                             const std::vector<double>& z, double absolute_floor) {
  const std::vector<double> norm = CalcRowNorm(x, y, z);
  ChangeFromInitial drift;
  if (norm.empty()) return drift;
  const double scale = DriftScale(norm.front(), absolute_floor, &drift.relative);
  drift.values.resize(norm.size());
  for (size_t i = 0; i < norm.size(); ++i) {
    const double dx = x[i] - x[0], dy = y[i] - y[0], dz = z[i] - z[0];
    drift.values[i] = std::sqrt(dx * dx + dy * dy + dz * dz) * scale;
  }
  return drift;
}

}  // namespace flexdyn::io
