#pragma once
// Model text (or file) -> compiled Model, for tests that build small models inline or hand a
// sample to the in-memory core entry points.
#include <memory>
#include <string>

#include "core/io/model_file.h"
#include "core/model/model.h"

namespace flexdyn::test {

/// Reads `text` as the model file `path` and compiles it; nullptr with the reasons in *diagnostics
/// when reading or compiling fails.
inline std::shared_ptr<const Model> CompileModelText(const std::string& text, Diagnostics* diagnostics,
                                                     const std::string& path = "test.yaml") {
  const ModelSpec spec = io::ReadModelText(text, path, diagnostics);
  if (diagnostics->has_errors()) return nullptr;
  return Compile(spec, CompileOptions{}, diagnostics);
}

/// Reads the model file `path` and compiles it; nullptr with the reasons in *diagnostics when
/// reading or compiling fails.
inline std::shared_ptr<const Model> CompileModelFile(const std::string& path, Diagnostics* diagnostics) {
  const ModelSpec spec = io::ReadModelFile(path, diagnostics);
  if (diagnostics->has_errors()) return nullptr;
  return Compile(spec, CompileOptions{}, diagnostics);
}

}  // namespace flexdyn::test
