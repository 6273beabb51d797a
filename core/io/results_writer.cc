#include "core/io/results_writer.h"

#include <cstdio>
#include <filesystem>

namespace flexdyn::io {

bool OpenResultsFile(const std::string& path, AtomicFile* file, std::string* error) {
  const std::filesystem::path target(path);
  std::error_code ec;
  if (target.has_parent_path() && !std::filesystem::exists(target.parent_path(), ec))
    std::filesystem::create_directories(target.parent_path(), ec);
  return file->Open(path, error);
}

bool WriteResultsCsv(const integration::TimeHistory& history, AtomicFile* file,
                     std::string* error) {
  const std::vector<std::string>& columns = history.columns();
  std::string line;
  for (size_t i = 0; i < columns.size(); ++i) line += (i ? "," : "") + columns[i];
  line += "\n";
  file->Write(line);
  const Eigen::MatrixXd rows = history.Snapshot();
  char number[32];
  for (int r = 0; r < rows.rows(); ++r) {
    line.clear();
    for (int c = 0; c < rows.cols(); ++c) {
      // %.17g: the round-trip format (as std::setprecision(17) before).
      std::snprintf(number, sizeof(number), "%.17g", rows(r, c));
      if (c) line += ',';
      line += number;
    }
    line += '\n';
    if (!file->Write(line)) break;  // the error is reported by Commit
  }
  return file->Commit(error);
}

bool WriteResultsCsv(const integration::TimeHistory& history, const std::string& path,
                     std::string* error) {
  AtomicFile file;
  if (!OpenResultsFile(path, &file, error)) return false;
  return WriteResultsCsv(history, &file, error);
}

}  // namespace flexdyn::io
