#pragma once
// Model text -> compiled Model, for unit tests that build small models inline.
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

}  // namespace flexdyn::test
