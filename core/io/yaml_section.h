#pragma once
// What every model-file section shares (core/io/model_file.cc and its section readers
// model_file_environment.cc, model_file_control.cc, model_file_geometry.cc): a YAML value with its
// location and field path, and the checked reads of keys, scalars, quantities with units,
// orientations and matrices (message helpers: core/model/diagnostics.h). One place, so every
// section words its diagnostics alike.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/io/units.h"
#include "core/kinematics/rotation.h"
#include "core/model/diagnostics.h"
#include "core/model/time_function_spec.h"

namespace flexdyn::io {

/// "nothing", 'scalar', "a list" or "a map".
std::string DescribeNode(const YAML::Node& n);
/// Shortest decimal text that reads back to exactly x (locale-independent); .inf / -.inf.
std::string FormatNumber(double x);

/// Writers (flow style, SI numbers in the shortest exact form).
void EmitVector(YAML::Emitter& out, const Eigen::VectorXd& v);
void EmitMatrix(YAML::Emitter& out, const Eigen::MatrixXd& m);
void EmitNumber(YAML::Emitter& out, const char* key, double x);
/// Where a point sits on a flexible body: `fe_node: N` when fe_node >= 0, else its
/// modal_translation / modal_rotation rows when given (hinge points, sensors, force elements).
void EmitModalAttachment(YAML::Emitter& out, int fe_node, const Eigen::MatrixXd& modal_translation,
                         const Eigen::MatrixXd& modal_rotation);
/// [[x0, y0], [x1, y1], ...].
void EmitTable(YAML::Emitter& out, const std::vector<double>& x, const std::vector<double>& y);
/// The type and keys of a TimeFunctionSpec into an open map; the constant-rate kind is called
/// `constant_rate_type` ("constant_rate" for prescribed motion, "ramp" for loads).
void EmitTimeFunctionKeys(YAML::Emitter& out, const TimeFunctionSpec& f,
                          const char* constant_rate_type);
/// The inverse of SectionReader::ReadTimeFunction.
void EmitTimeFunction(YAML::Emitter& out, const LoadFunctionSpec& f);

/// `modes: [k1, k2, ...]` (docs/model-format.md "modes"): the listed (1-based, increasing)
/// columns of m, a matrix given for every mode; with `rows` also the listed rows (an all x all
/// matrix becomes N x N).
Eigen::MatrixXd ListedModes(const Eigen::MatrixXd& m, const std::vector<int>& listed, bool rows);

/// What the readers of points on a flexible body (hinge points, sensors, force-element ends)
/// need to know of the body for modal_translation / modal_rotation: its N modes, its `modes:`
/// list (empty for `modes: N`) and, with a list, how many modes the body's data were given for
/// (every mode of `a` or every mode-shape column; N when given for the listed modes only, as a
/// model is written back; 0 without a list).
struct BodyModes {
  Eigen::Index num_modes = 0;
  std::vector<int> listed;
  Eigen::Index given = 0;
};
/// BodyModes of the flexible bodies read, by body name (core/io/model_file.cc passes them to the
/// section readers).
using BodyModesByName = std::map<std::string, BodyModes>;

/// A YAML value together with where it is and its field path.
struct Item {
  YAML::Node node;
  SourceLoc loc;
  std::string field;
  bool IsNull() const { return !node.IsDefined() || node.IsNull(); }
};

/// Base of the section readers: checked reads that report to Diagnostics with file:line:col.
class SectionReader {
 public:
  SectionReader(std::string file, Diagnostics* diagnostics)
      : file_(std::move(file)), diags_(diagnostics) {}

  using Fields = std::map<std::string, Item>;

  SourceLoc Loc(const YAML::Node& node) const;
  Item Child(const YAML::Node& node, const std::string& field) const {
    return Item{node, Loc(node), field};
  }
  void Error(const Item& item, const std::string& message, const std::string& hint = "") {
    diags_->Error(item.loc, item.field, message, hint);
  }
  void Warning(const Item& item, const std::string& message, const std::string& hint = "") {
    diags_->Warning(item.loc, item.field, message, hint);
  }

  /// The entries of a map, checked against `allowed` (empty: any key); unknown and duplicate
  /// keys are errors. An empty value is an empty map. False if the item is not a map.
  bool MapEntries(const Item& item, const std::vector<std::string>& allowed,
                  const std::string& what, Fields* fields, std::vector<std::string>* order = nullptr);
  static const Item* Find(const Fields& f, const std::string& key) {
    auto it = f.find(key);
    return it == f.end() ? nullptr : &it->second;
  }

  bool ExpectScalar(const Item& item, const std::string& expected);
  bool Quantity(const Item& item, const Dimension& dimension, double* value);
  bool Integer(const Item& item, int* value);
  /// true/false (also yes/no, on/off).
  bool Boolean(const Item& item, bool* value);
  /// One of `choices`; "did you mean" for a typo.
  bool Choice(const Item& item, const std::vector<std::string>& choices, std::string* value);
  /// One of the 12 Euler sequences of CR-144020 Table B-1 ("123", "xyz", ...).
  bool Sequence(const Item& item, kinematics::EulerSequence* value);
  bool Name(const Item& item, const std::string& what, std::string* value);
  /// {file: path}: a side file of plain SI numbers (core/io/matrix_file.h). *origin = " 'path'".
  /// Problems at a side-file line are reported there; a problem of the file as a whole (an empty
  /// file) at the model-file line of `path`, naming the side file.
  bool SideFile(const Item& item, Eigen::MatrixXd* value, std::string* origin);
  /// A matrix inline as a list of equally long rows (each entry read by `element`) or a side
  /// file. *origin is " (from side file 'path')" or empty, for messages.
  bool Matrix(const Item& item, const std::function<bool(const Item&, double*)>& element,
              Eigen::MatrixXd* value, std::string* origin);
  /// A number in any unit: plain (SI) or "<number> <unit>" (controller signals carry whatever
  /// unit they measure). With allow_inf also inf, -inf, .inf, -.inf.
  bool AnyQuantity(const Item& item, double* value, bool allow_inf = false);
  /// A list of `size` quantities of `dimension`, e.g. [x, y, z] or [10 cm, 0, 2 m].
  bool FixedVector(const Item& item, const Dimension& dimension, int size, double* values);
  /// An orientation R (v_outer = R v_inner): {sequence: "123", angles: [a1, a2, a3]} with
  /// R = R_a1(a1) R_a2(a2) R_a3(a3) (sequence default 123), or {matrix: [[..], [..], [..]]}, a
  /// rotation matrix (orthonormal to 1e-6, det +1). `what` names the map in messages
  /// ("misalignment", "orientation"). Used by hinge points and geometry shapes.
  bool Rotation(const Item& item, const std::string& what, Eigen::Matrix3d* value);
  /// modal_translation / modal_rotation of a point on flexible body `body`: plain numbers inline
  /// or {file: path}, 3 x N; with a modes list also 3 x every mode (modes.given columns; the
  /// listed columns are taken). Any other shape is an error naming the widths accepted.
  bool ModalColumns(const Item& item, const std::string& body, const BodyModes& modes,
                    Eigen::MatrixXd* value);
  /// A function of time: a value, or {type: constant|step|pulse_train|ramp|polynomial|sinusoid|
  /// table, ...} (docs/model-format.md "loads"). Values are in `dimension` (rates per s, the
  /// polynomial's c_k per s^k), or in any unit when dimension is null. `what` names it in
  /// messages ("load component").
  void ReadTimeFunction(const Item& item, const Dimension* dimension, const std::string& what,
                        LoadFunctionSpec* function);

 private:
  void ReadFunctionTable(const Item& item, const Dimension* dimension, TimeFunctionSpec* function);

 protected:
  std::string file_;
  Diagnostics* diags_;
};

}  // namespace flexdyn::io
