#include "core/io/results_mat.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace flexdyn::io {

bool IsMatPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".mat";
}

bool WriteResultsMat(const integration::TimeHistory& history, const std::string& path,
                     std::string* error, MatVersion version) {
  const Eigen::MatrixXd results = history.Snapshot();  // rows x columns, column-major
  const std::vector<std::string>& columns = history.columns();
  if (results.rows() > 0 && results.cols() != static_cast<Eigen::Index>(columns.size())) {
    *error = "cannot write '" + path + "': " + std::to_string(results.cols()) + " values per row for " +
             std::to_string(columns.size()) + " column names";
    return false;
  }
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  const Eigen::MatrixXd shaped =
      results.rows() == 0 ? Eigen::MatrixXd(0, static_cast<Eigen::Index>(columns.size())) : results;
  MatFileWriter writer(path, version);
  return writer.Open(error) && writer.WriteNumeric("results", shaped, error) &&
         writer.WriteCellStrings("columns", columns, error) &&
         writer.WriteCharMatrix("column_names", columns, error) &&
         writer.Commit(error);
}

}  // namespace flexdyn::io
