#pragma once
// State files: one model state in the side-file matrix format (core/io/matrix_file.h), one row
// or one column, as `flexdyn-cli linearize/eig/tf/... MODEL --state FILE` reads it
// (docs/linear-analysis.md "FlexDyn models as plants").

#include <Eigen/Core>
#include <string>

#include "core/model/diagnostics.h"

namespace flexdyn::io {

/// Reads a model state of `num_states` values (SI, rad; the order of the `flexdyn-cli simulate`
/// columns after t, quaternions as q_w..q_z) from `path` into *state (num_states). `path` is
/// read by ReadMatrixFile, so a relative path is resolved against the directory of
/// where_referenced.file (the CLI passes the model file). Problems go to *diagnostics under
/// `field`: an unreadable file at where_referenced, bad numbers at the state file's line:column,
/// a wrong shape or count at SourceLoc{path}. Returns false (and *state unchanged) on error.
bool ReadStateFile(const std::string& path, int num_states, const SourceLoc& where_referenced,
                   const std::string& field, Eigen::VectorXd* state, Diagnostics* diagnostics);

}  // namespace flexdyn::io
