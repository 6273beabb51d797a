#pragma once
// Text parsers of the field editor for values written in the model file's own syntax (lists,
// matrices, signal references, limits with inf). Each is DEFINED next to the reader code it
// shares (model_file.cc, model_file_control.cc, model_file_environment.cc), so the editor and
// the reader accept and reject the same text with the same message. Text is YAML as in the
// file ("[1, 2]", "[[1, 0], [0, 1]]", "{file: modes.txt}"). On failure: false with the first
// diagnostic's message and hint; the output is untouched.
#include <Eigen/Core>
#include <string>

#include "core/control/controller_spec.h"
#include "core/io/units.h"

namespace flexdyn::io {

// ---- model_file.cc ----

/// A flat list of `size` quantities of `dimension` (the reader's `Vector` + size check), e.g. a
/// flexible body's initial xi / xi_dot. size < 0: any length.
bool ParseVectorText(const std::string& text, const Dimension& dimension, int size,
                     Eigen::VectorXd* value, std::string* error, std::string* hint);
/// The text the writer writes for a vector: "[1, 0.5]".
std::string FormatVectorText(const Eigen::VectorXd& value);
/// A side file of plain SI numbers as the reader reads {file: path}: `path` relative to the
/// directory of `model_path` (core/io/matrix_file.h), then the reader's shape check against
/// (rows x cols), -1 = any, `why` explaining the shape. Problems are worded as the reader's.
bool ReadSideFileMatrix(const std::string& path, const std::string& model_path, Eigen::Index rows,
                        Eigen::Index cols, const std::string& why, Eigen::MatrixXd* value,
                        std::string* error, std::string* hint);

// ---- model_file_control.cc ----

/// One key of a block (docs/model-format.md "controllers"; "input" too) parsed as the reader
/// parses it for a block of type block->type; only the members of that key change.
bool ParseBlockKeyText(const std::string& key, const std::string& text, control::BlockSpec* block,
                       std::string* error, std::string* hint);
/// The value of a key of the block as the writer writes it (flow YAML); "" if not written.
std::string FormatBlockKeyText(const control::BlockSpec& block, const std::string& key);
/// Controller keys "outputs" ({command: source, ...}) and "roles.sensor_signals",
/// "roles.control_outputs", "roles.plant_inputs", "roles.sensor_noise" (lists of names).
bool ParseControllerKeyText(const std::string& key, const std::string& text,
                            control::ControllerSpec* controller, std::string* error,
                            std::string* hint);
std::string FormatControllerKeyText(const control::ControllerSpec& controller, const std::string& key);

// ---- model_file_environment.cc ----

/// A thermal model's xi_sun (a list of modal amplitudes) as the reader reads it.
bool ParseThermalXiSunText(const std::string& text, Eigen::VectorXd* value, std::string* error,
                           std::string* hint);

}  // namespace flexdyn::io
