#pragma once
// The display-only parts of the model file (docs/model-format.md "geometry", "layout"): the
// per-body `geometry:` list (shapes of the 3-D view) and the top-level `layout:` section (node
// positions of the graph editor). Read and written for io::ReadModelText / io::FormatModelText
// (core/io/model_file.cc); Compile and the dynamics ignore both. Diagnostics follow the rest of
// the reader: file:line:column, field paths such as "bodies[hub].geometry[1].radius" or
// "layout.nodes.platform", unknown keys and types with "did you mean".

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <vector>

#include "core/io/yaml_section.h"
#include "core/model/diagnostics.h"
#include "core/model/model_spec.h"

namespace flexdyn::io {

/// Top-level keys handled here ("layout").
const std::vector<std::string>& GeometrySectionKeys();

/// Reads `item`, the value of bodies[i].geometry (field path "bodies[<name>].geometry"), into
/// *geometry. `body` is the body as read so far: its `flexible` part decides whether fe_mesh and
/// triangles are allowed and how many FE nodes the triangles may refer to. Mesh files must exist,
/// relative paths resolved against the directory of `path` (the model file).
void ReadBodyGeometry(const Item& item, const BodySpec& body, const std::string& path,
                      Diagnostics* diagnostics, std::vector<GeometrySpec>* geometry);

/// Reads the `layout:` section `item` into *layout. spec.bodies must already be read: a node
/// name that is neither a body nor "inertial" is kept, with a warning.
void ReadLayoutSection(const Item& item, const ModelSpec& spec, const std::string& path,
                       Diagnostics* diagnostics, LayoutSpec* layout);

/// Writes `geometry: [...]` into the open map of a body when the list is not empty, so that
/// ReadBodyGeometry gives back the same shapes. Mesh paths are written as mesh_path(mesh_file)
/// (as stored when mesh_path is empty).
void EmitBodyGeometry(const std::vector<GeometrySpec>& geometry,
                      const std::function<std::string(const std::string&)>& mesh_path,
                      YAML::Emitter* out);

/// Writes `layout:` into the open top-level map when it has node positions.
void EmitLayoutSection(const LayoutSpec& layout, YAML::Emitter* out);

/// A path as written in the model file `from_model`, rewritten so that written in the model file
/// `to_model` it names the same file: relative paths (relative to the model file's directory)
/// stay relative, to the new directory. Absolute paths, and every path when the two files are in
/// the same directory or either name is empty, are returned as they are. Purely lexical
/// (symbolic links are not followed). WriteModelFile applies it to mesh paths; a document that
/// changes its ModelSpec::source_file (save as) can apply it to its own spec.
std::string RebaseRelativePath(const std::string& file, const std::string& from_model,
                               const std::string& to_model);

}  // namespace flexdyn::io
