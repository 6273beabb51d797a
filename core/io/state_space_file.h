#pragma once
// State-space model files and linear-analysis outputs (docs/linear-analysis.md "Files"):
//  * text: PREFIX_A.txt, PREFIX_B.txt, PREFIX_C.txt, PREFIX_D.txt, one matrix row per line,
//    numbers separated by blanks or commas, '#' or '%' comments. C and D are optional (C = I,
//    D = 0). Optional name files PREFIX_states.txt, PREFIX_inputs.txt, PREFIX_outputs.txt hold one
//    name per line.
//  * MAT-files (core/io/mat_file.h, through matio): read Level 5 (compressed or not: MATLAB/Octave
//    `save -v7`/`-v6`, SciPy `savemat`) and v7.3 (HDF5, `save -v7.3`); real numeric matrices A, B,
//    C, D (any numeric class or logical, converted to double); names in char matrices or cell
//    arrays of strings `state_names`, `input_names`, `output_names`. Written as Level 5 with
//    compressed variables (default) or v7.3; names as char matrices.
//  * JSON: {"state_names": [...], ..., "A": [[row], ...], ...} (written; read back with yaml-cpp).
//  * Partition files (YAML) for the plant/controller transfer-function types.
// Untrusted input: problems become diagnostics "file:line:col: error: ..."; functions return false.

#include <Eigen/Core>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "core/io/mat_file.h"
#include "core/linear/plant_controller.h"
#include "core/linear/state_space.h"
#include "core/model/diagnostics.h"

namespace flexdyn::io {

/// Reads the text files of `prefix`; fills default names where no name file exists.
bool ReadStateSpaceText(const std::string& prefix, linear::StateSpace* sys, Diagnostics* diagnostics);

/// Writes PREFIX_A.txt .. PREFIX_D.txt and the three name files (17 significant digits).
/// Throws std::runtime_error when a file cannot be written.
void WriteStateSpaceText(const std::string& prefix, const linear::StateSpace& sys);

/// Parses one whitespace/comma matrix text; `file_name` is used in diagnostics. An empty text is a
/// 0 x 0 matrix.
bool ParseStateSpaceMatrix(const std::string& text, const std::string& file_name,
                           Eigen::MatrixXd* matrix, Diagnostics* diagnostics);

/// Reads A, B, C, D (C, D optional as for text files) and the name variables. The declared sizes
/// are checked against each other (and the name counts) before any matrix data are read; other
/// classes (sparse, complex, struct, cell, nested containers) and corrupt sizes are diagnostics
/// naming the file and the variable.
bool ReadStateSpaceMat(const std::string& path, linear::StateSpace* sys, Diagnostics* diagnostics);

/// Writes A, B, C, D as double matrices and the names as char matrices; `extra` matrices are
/// written too (e.g. "x0", "u0"). Level 5 compressed unless `version` says v7.3; written to a
/// temporary and renamed. Throws std::runtime_error when the file cannot be written.
void WriteStateSpaceMat(const std::string& path, const linear::StateSpace& sys,
                        const std::map<std::string, Eigen::MatrixXd>& extra = {},
                        MatVersion version = MatVersion::kV5);

/// Writes the model as JSON (names, then A, B, C, D as arrays of rows; 17 significant digits).
/// `extra` is spliced in as additional top-level members (already-formatted JSON values).
void WriteStateSpaceJson(std::ostream& out, const linear::StateSpace& sys,
                         const std::map<std::string, std::string>& extra = {});

/// Reads the JSON written by WriteStateSpaceJson: an object whose A..D are lists of rows (C, D
/// optional; [] is "no inputs/outputs"). Shapes are checked with line:column of the offending node.
bool ReadStateSpaceJson(const std::string& path, linear::StateSpace* sys, Diagnostics* diagnostics);

/// Reads any model file by extension: ".mat" (MAT-file), ".json" (JSON), otherwise a text prefix.
bool ReadStateSpaceAuto(const std::string& path_or_prefix, linear::StateSpace* sys,
                        Diagnostics* diagnostics);

/// Reads a partition file (YAML; keys as the PartitionSpec fields).
bool ReadPartitionFile(const std::string& path, linear::PartitionSpec* spec, Diagnostics* diagnostics);

/// JSON number: 17 significant digits; non-finite values as the strings "inf", "-inf", "nan"
/// (JSON has no literal for them).
std::string JsonNumber(double v);
/// JSON string literal with escapes.
std::string JsonString(const std::string& s);

}  // namespace flexdyn::io
