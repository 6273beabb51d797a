#include "core/io/state_file.h"

#include "core/io/matrix_file.h"

namespace flexdyn::io {

bool ReadStateFile(const std::string& path, int num_states, const SourceLoc& where_referenced,
                   const std::string& field, Eigen::VectorXd* state, Diagnostics* diagnostics) {
  const int errors_before = diagnostics->num_errors();
  const Eigen::MatrixXd x = ReadMatrixFile(path, diagnostics, where_referenced, field);
  if (diagnostics->num_errors() > errors_before) return false;
  if (x.size() != num_states || (x.rows() != 1 && x.cols() != 1)) {
    diagnostics->Error(SourceLoc{path}, field,
                       "needs one row or column of " + std::to_string(num_states) +
                           " values (the model's states, in the order of the `flexdyn-cli "
                           "simulate` columns after t), got " + std::to_string(x.rows()) + " x " +
                           std::to_string(x.cols()));
    return false;
  }
  *state = Eigen::Map<const Eigen::VectorXd>(x.data(), x.size());
  return true;
}

}  // namespace flexdyn::io
