#pragma once
// Field descriptions of the editable ModelSpec: one entry per model-file field (key as in the
// file, label, unit dimension, range, default, one-line help from docs/model-format.md) with a
// getter and a setter on the spec. The workbench generates its property editors from these
// tables (as ParaView builds panels from proxy descriptions), so adding a field to the format is
// one entry here. Values typed as text ("5 rpm", "30 deg") are converted by the model file's own
// unit code (ParseQuantity), so the editor and the reader accept and reject the same strings.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/io/units.h"
#include "core/model/model_spec.h"

namespace flexdyn::io {

/// The parts of a ModelSpec that have fields: the singletons and the named lists.
enum class SpecSection {
  kModel,        ///< top level (name)
  kSimulation,   ///< simulation:
  kEnvironment,  ///< environment:
  kBody,         ///< bodies[i]
  kHinge,        ///< hinges[i]
  kSensor,       ///< sensors[i]
  kWheel,        ///< wheels[i]
  kLoad,         ///< loads[i]
  kController,   ///< controllers[i]
  kGeometry,     ///< one shape of bodies[b].geometry, numbered over all bodies in order
  kSurface,      ///< surfaces[i]
  /// One block of controllers[c].blocks, numbered over all controllers in order (like kGeometry).
  kControllerBlock,
  kThermal,      ///< thermal[i] (no names: the path is "thermal[0]")
  kForceElement, ///< force_elements[i]
};

/// One item of a spec: a section and, for the lists, the 0-based index (-1 for singletons).
struct SpecItem {
  SpecSection section = SpecSection::kModel;
  int index = -1;
  bool operator==(const SpecItem& o) const { return section == o.section && index == o.index; }
  bool operator!=(const SpecItem& o) const { return !(*this == o); }
};

/// A kGeometry item's body and shape index (-1, -1 if out of range).
std::pair<int, int> GeometryShapeOf(const ModelSpec& spec, int flat_index);
/// The kGeometry index of shape `shape` of body `body`.
int GeometryIndex(const ModelSpec& spec, int body, int shape);

/// A kControllerBlock item's controller and block index (-1, -1 if out of range).
std::pair<int, int> ControllerBlockOf(const ModelSpec& spec, int flat_index);
/// The kControllerBlock index of block `block` of controller `controller`.
int ControllerBlockIndex(const ModelSpec& spec, int controller, int block);

/// The model-file key of a list section ("bodies", "hinges", ...), or of a singleton.
std::string SectionKey(SpecSection section);
/// Number of items of a list section in `spec` (1 for singletons).
int SectionSize(const ModelSpec& spec, SpecSection section);
/// The item's name (bodies, hinges, ...), or the section key for singletons.
std::string ItemName(const ModelSpec& spec, const SpecItem& item);
/// The diagnostics' field path of an item: "bodies[hub]", "simulation".
std::string ItemPath(const ModelSpec& spec, const SpecItem& item);

/// Resolves a diagnostics field path ("bodies[hub].inertia", "hinges[2].q.body", "simulation.t_end")
/// to the item and the rest of the path ("inertia", "q.body"; "" for the item itself). Returns
/// false if the path names no item of `spec`.
bool ResolveFieldPath(const ModelSpec& spec, const std::string& path, SpecItem* item,
                      std::string* key);

enum class FieldKind {
  kQuantity,  ///< a double with a unit dimension (SI in the spec)
  kNumber,    ///< a dimensionless double
  kInteger,   ///< an integer stored as double
  kBool,
  kText,      ///< free text (names)
  kChoice,    ///< one of `choices` (or of the names `choices_from` lists)
  kVector3,   ///< three doubles with a unit dimension
  /// A function of time: a load component or wheel torque (LoadFunctionSpec); `dimension` is
  /// the unit of its value (N, N m). Parameters: core/io/function_fields.h.
  kLoadFunction,
  /// Prescribed motion of a hinge coordinate (TimeFunctionSpec); `dimension` rad or m.
  kTimeFunction,
  /// A matrix (MatrixValue) shown as a summary and edited in a table (widgets/matrix_editor.h),
  /// or loaded from a side file through the reader (FieldDescriptor::load_file).
  kMatrix,
};

/// A matrix field's value. Equality compares shapes first (Eigen's == needs equal shapes).
struct MatrixValue {
  Eigen::MatrixXd value;
  bool operator==(const MatrixValue& o) const {
    return value.rows() == o.value.rows() && value.cols() == o.value.cols() &&
           (value.array() == o.value.array()).all();
  }
  bool operator!=(const MatrixValue& o) const { return !(*this == o); }
};

/// A field's value; equality (the undo stack's no-op test) is exact, also for the functions
/// (core/model/time_function_spec.h).
using FieldValue = std::variant<double, bool, std::string, Eigen::Vector3d, LoadFunctionSpec,
                                TimeFunctionSpec, MatrixValue>;

struct FieldDescriptor {
  std::string key;    ///< path below the item as in the file: "mass", "q.position", "coordinates.x.rate"
  std::string label;  ///< short label for forms
  std::string group;  ///< form group ("", "p point", "theta1", ...)
  FieldKind kind = FieldKind::kQuantity;
  Dimension dimension = kDimensionless;  ///< kQuantity, kVector3
  std::optional<double> min, max;        ///< range (SI)
  bool min_exclusive = false;            ///< min is a strict bound (> rather than >=)
  std::vector<std::string> choices;      ///< kChoice: fixed choices
  /// kChoice: names of the items of this section instead (plus "inertial" for hinge points).
  std::optional<SpecSection> choices_from;
  bool choices_include_inertial = false;
  bool choices_include_none = false;  ///< "" (no reference) is a choice too
  std::string help;   ///< one line, from docs/model-format.md
  std::function<FieldValue(const ModelSpec&, int index)> get;
  std::function<void(ModelSpec*, int index, const FieldValue&)> set;
  /// Whether the field applies to the item (e.g. spring fields of a free coordinate); null = always.
  std::function<bool(const ModelSpec&, int index)> applies;
  /// Fields written in the file's own syntax (lists "[1, 2]", matrices "[[1, 0], [0, 1]]",
  /// signal references, limits with inf): parses typed text with the reader's code
  /// (core/io/spec_field_parse.h). *value is a double for kNumber/kQuantity fields, else the
  /// canonical text as the writer writes it. `spec` is the item's spec for checks that depend
  /// on the item (a vector of N modes), or null when unknown (those checks are then skipped).
  /// Null hook: the kind's own parsing (ParseFieldText).
  std::function<bool(const ModelSpec* spec, int index, const std::string& text, FieldValue* value,
                     std::string* error, std::string* hint)>
      parse;
  /// kMatrix fields that can come from a side file: reads `path` (relative to the model file
  /// `model_path`) as the reader reads {file: path} for this key, and checks the shape against
  /// the item. On failure returns false with *error (and *hint) as the reader words it; the spec
  /// is not touched. Null: no file picker.
  std::function<bool(const ModelSpec&, int index, const std::string& path, FieldValue* value,
                     std::string* error, std::string* hint)>
      load_file;
};

/// The fields of a section, in form order.
const std::vector<FieldDescriptor>& SectionFields(SpecSection section);
/// The field of `section` with this key, or nullptr.
const FieldDescriptor* FindField(SpecSection section, const std::string& key);
/// The choices of a kChoice field for the current spec.
std::vector<std::string> FieldChoices(const FieldDescriptor& field, const ModelSpec& spec);

/// Parses text typed for a scalar field (kQuantity/kNumber/kInteger/kBool/kText/kChoice) the way
/// the model-file reader parses the same key: units through ParseQuantity, then the range. On
/// failure returns false with *error (and *hint) worded as the reader words it. Vectors and
/// functions are edited part by part (functions: core/io/function_fields.h) and return false.
bool ParseFieldText(const FieldDescriptor& field, const std::string& text, FieldValue* value,
                    std::string* error, std::string* hint);
/// Same, for the field of item `index` of `spec` (sizes that depend on the item are checked).
bool ParseItemFieldText(const FieldDescriptor& field, const ModelSpec* spec, int index,
                        const std::string& text, FieldValue* value, std::string* error,
                        std::string* hint);
/// Checks the range of a number (also each component of a vector is not range-checked).
bool CheckFieldRange(const FieldDescriptor& field, double value_si, std::string* error);
/// Display text of a value in SI with its unit ("350 kg m^2", "[0, 0, 1] m", "true"); a
/// function as the model file writes it, SI numbers ("{type: step, time: 10, before: 0, after: 0.05}").
std::string FormatFieldValue(const FieldDescriptor& field, const FieldValue& value);

/// Hinge "type" as the file's shorthand would give the coordinate modes: "fixed", "free",
/// "spherical", "revolute 1..3", "prismatic x|y|z", "cylindrical 1..3", or "custom" (anything
/// else, e.g. prescribed or commanded coordinates). Used for graph labels and the type field.
std::string HingeTypeName(const HingeSpec& hinge);
/// Sets the six coordinate modes as `type` (a HingeTypeName except "custom") does in the file.
/// Returns false if the type is unknown or the sequence has no rotation about the axis.
bool SetHingeType(HingeSpec* hinge, const std::string& type);
/// Every HingeTypeName except "custom".
std::vector<std::string> HingeTypeNames();

}  // namespace flexdyn::io
