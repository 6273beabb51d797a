#pragma once
// The model-file sections `sensors:`, `loads:` and `environment:` (docs/model-format.md), read
// and written for io::ReadModelText / io::FormatModelText (core/io/model_file.cc). Diagnostics
// follow the rest of the reader: file:line:column, field paths such as "sensors[tip].fe_node" or
// "loads[jet].torque[1].width", unknown keys with "did you mean".

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "core/io/yaml_section.h"
#include "core/model/diagnostics.h"
#include "core/model/model_spec.h"

namespace flexdyn::io {

/// Top-level keys handled here.
const std::vector<std::string>& EnvironmentSectionKeys();

/// Reads the three sections of the root map `root` (if present) into spec->sensors, spec->loads
/// and spec->environment. spec->bodies must already be read (sensor bodies, mode and FE node
/// counts are checked against them). `path` is the model file, for locations and side files.
/// `body_modes`: the modes lists of the flexible bodies and how many modes their data were given
/// for, so that a sensor's modal_translation / modal_rotation may be 3 x N or 3 x every mode.
void ReadEnvironmentSections(const YAML::Node& root, const std::string& path,
                             Diagnostics* diagnostics, const BodyModesByName& body_modes,
                             ModelSpec* spec);

/// Writes the non-empty sections as key/value pairs into the open top-level map of *out
/// (SI plain numbers, shortest exact decimal form), so that ReadEnvironmentSections gives back
/// the same spec members.
void EmitEnvironmentSections(const ModelSpec& spec, YAML::Emitter* out);

}  // namespace flexdyn::io
