#include "app/cli/model_loading.h"

#include <iostream>

#include "core/io/model_file.h"

namespace flexdyn::cli {

std::shared_ptr<const Model> ReadAndCompileModel(const std::string& path,
                                                 const CompileOptions& options, Diagnostics* diags) {
  const ModelSpec spec = io::ReadModelFile(path, diags);
  if (diags->has_errors()) return nullptr;
  std::shared_ptr<const Model> model = Compile(spec, options, diags);
  return diags->has_errors() ? nullptr : model;
}

std::shared_ptr<const Model> LoadModel(const std::string& path, const CompileOptions& options,
                                       bool print_notes) {
  Diagnostics diags;
  std::shared_ptr<const Model> model = ReadAndCompileModel(path, options, &diags);
  for (const Diagnostic& d : diags.items())
    if (print_notes || d.severity != Severity::kNote) std::cerr << Diagnostics::Format(d) << "\n";
  return model;
}

}  // namespace flexdyn::cli
