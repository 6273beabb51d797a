#pragma once
// The model-file section `controllers:` (docs/model-format.md "controllers"), read and written
// for io::ReadModelText / io::FormatModelText (core/io/model_file.cc) in the same way as the
// `sensors:`/`loads:` sections (model_file_environment.h): diagnostics with file:line:column,
// field paths such as "controllers[attitude].blocks[pid].kd", unknown keys with "did you mean",
// unit strings through core/io/units.h. Signal and command names are checked later, by
// control::ControlSystem::Compile, which knows what the engine provides.
//
// Hooks in model_file.cc (one line each):
//   top-level keys:  for (const std::string& k : ControllerSectionKeys()) top_keys.push_back(k);
//   reader:          ReadControllerSection(root, r_.file(), diagnostics_, &spec_.controllers);
//   writer:          EmitControllerSection(spec.controllers, &out);

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "core/control/controller_spec.h"
#include "core/model/diagnostics.h"

namespace flexdyn::io {

/// Top-level keys handled here: {"controllers"}.
const std::vector<std::string>& ControllerSectionKeys();

/// Reads `controllers:` of the root map `root` (if present) and appends to *controllers.
/// `path` is the model file, for locations, side files and plugin paths.
void ReadControllerSection(const YAML::Node& root, const std::string& path,
                           Diagnostics* diagnostics,
                           std::vector<control::ControllerSpec>* controllers);

/// Writes `controllers:` (if non-empty) as a key/value pair into the open top-level map of *out
/// (SI plain numbers, shortest exact decimal form), so that ReadControllerSection gives back the
/// same specs (except SourceLocs).
void EmitControllerSection(const std::vector<control::ControllerSpec>& controllers,
                           YAML::Emitter* out);

/// Stand-alone helpers (tests, tools): YAML text whose top level holds `controllers:` (other
/// top-level keys are ignored), and the text of just that section.
std::vector<control::ControllerSpec> ReadControllersText(const std::string& text,
                                                         const std::string& path,
                                                         Diagnostics* diagnostics);
std::string FormatControllersText(const std::vector<control::ControllerSpec>& controllers);

}  // namespace flexdyn::io
