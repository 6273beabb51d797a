#pragma once
// Reading and compiling the model file a subcommand is given, shared by simulate, pose and
// inspect (the linear commands go through app/linear_source).

#include <memory>
#include <string>

#include "core/model/diagnostics.h"
#include "core/model/model.h"

namespace flexdyn::cli {

/// Reads and compiles the model file `path`; nullptr with the reasons in *diags on failure.
std::shared_ptr<const Model> ReadAndCompileModel(const std::string& path,
                                                 const CompileOptions& options, Diagnostics* diags);

/// ReadAndCompileModel, printing the diagnostics to stderr (notes only if `print_notes`).
std::shared_ptr<const Model> LoadModel(const std::string& path, const CompileOptions& options,
                                       bool print_notes);

}  // namespace flexdyn::cli
