#pragma once
// The versioned YAML model file (`flexdyn_model: 1`), documented field by field in
// docs/model-format.md. ReadModelFile turns a file into a ModelSpec (SI units) and reports every
// problem it finds as a Diagnostic with file:line:column and a field path such as
// "hinges[boom_root].q.body" or "bodies[hub].inertia"; WriteModelFile writes a spec back.

#include <string>

#include "core/model/diagnostics.h"
#include "core/model/model_spec.h"

namespace flexdyn::io {

/// The model-file format version this build reads and writes.
inline constexpr int kModelFormatVersion = 1;

/// Reads a model file. Never throws for bad input: syntax errors, unknown keys, wrong types, bad
/// units, unknown names, size mismatches, missing side files... are added to *diagnostics (all of
/// them, reading goes on after an error), and the spec holds whatever could be read. The result is
/// usable only if !diagnostics->has_errors(). Fills the `loc` members of the spec structs with
/// where each item is defined, for the semantic checks of model::Compile.
/// Field paths name bodies and hinges by name when they have one ("bodies[hub]"), else by 0-based
/// index ("bodies[3]").
ModelSpec ReadModelFile(const std::string& path, Diagnostics* diagnostics);

/// Same, from YAML text in memory; `path` is used in diagnostics and to resolve side files.
ModelSpec ReadModelText(const std::string& text, const std::string& path, Diagnostics* diagnostics);

/// The spec as model-file text (SI plain numbers, shortest round-trip decimal form, every matrix
/// inline, mesh paths of `geometry` as stored). ReadModelText(FormatModelText(spec)) gives back
/// `spec` exactly (locs and source_file aside).
std::string FormatModelText(const ModelSpec& spec);

/// Matrices with more entries than this are written to side files by WriteModelFile.
inline constexpr int kSideFileEntries = 2500;

/// Writes the spec to `path` in the FormatModelText form, except that matrices with more than
/// `side_file_entries` entries (FE mass matrices, mode shapes, ...) go to side files
/// "<stem>.<body>.<field>.txt" next to `path` (YAML is slow for 10^5+ numbers); a negative value
/// writes everything inline. Every file is written atomically: a temporary file in the same
/// directory is written, fsync'ed and renamed over the target, so readers see the old or the new
/// file, never half a file; side files are written before the model file. Relative mesh paths of
/// `geometry` (relative to spec.source_file's directory) are rewritten relative to `path`'s
/// directory (io::RebaseRelativePath, core/io/model_file_geometry.h); mesh files are not copied.
/// Returns false with *error (if non-null) on failure; the old model file is then untouched.
bool WriteModelFile(const ModelSpec& spec, const std::string& path, std::string* error,
                    int side_file_entries = kSideFileEntries);

}  // namespace flexdyn::io
