#pragma once
// The model-file section `force_elements:` (docs/model-format.md "force_elements"):
// point-to-point springs, dampers and tethers and six-axis bushings, read and written for
// io::ReadModelText / io::FormatModelText (core/io/model_file.cc). Diagnostics follow the rest of
// the reader: file:line:column, field paths such as "force_elements[tether].to.body".

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "core/io/yaml_section.h"
#include "core/model/diagnostics.h"
#include "core/model/model_spec.h"

namespace flexdyn::io {

/// Top-level keys handled here ("force_elements").
const std::vector<std::string>& ForceElementSectionKeys();

/// Reads `force_elements:` of the root map (if present) into spec->force_elements. spec->bodies
/// must already be read (point bodies and FE nodes are checked against them). `body_modes`: the
/// modes lists of the flexible bodies and how many modes their data were given for, so that a
/// point's modal_translation / modal_rotation may be 3 x N or 3 x every mode.
void ReadForceElementSection(const YAML::Node& root, const std::string& path,
                             Diagnostics* diagnostics, const BodyModesByName& body_modes,
                             ModelSpec* spec);

/// Writes `force_elements:` into the open top-level map of *out when the list is not empty, so
/// that ReadForceElementSection gives back the same spec members (SI plain numbers).
void EmitForceElementSection(const ModelSpec& spec, YAML::Emitter* out);

}  // namespace flexdyn::io
