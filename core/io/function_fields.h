#pragma once
// The parts of a function-of-time field (FieldKind kLoadFunction: load components and wheel
// torques; kTimeFunction: prescribed hinge motion) as the model file names them
// (docs/model-format.md "loads", "Prescribed motion"): the `type:` names, the scalar keys of
// each type with their units and ranges, and the list keys (polynomial `coefficients`, `table`)
// as one line of text. An editor builds its rows from these descriptions, so typed text is
// converted by the reader's unit code (ParseQuantity, through ParseFieldText for the scalars).
//
// Values are FieldValues holding a LoadFunctionSpec or a TimeFunctionSpec; any other
// alternative is a precondition violation (std::bad_variant_access).

#include <functional>
#include <string>
#include <vector>

#include "core/io/spec_fields.h"

namespace flexdyn::io {

/// The `type:` names a field of `kind` takes, in the reader's order:
///   kLoadFunction: constant, step, pulse_train, ramp, polynomial, sinusoid, table;
///   kTimeFunction: constant_rate, polynomial, sinusoid, spin_up, table.
std::vector<std::string> FunctionTypes(FieldKind kind);
/// The `type:` name of a function value ("ramp" for a load's constant rate).
std::string FunctionType(const FieldValue& value);
/// Changes the value's type to `type` (one of FunctionTypes of its kind). The parameters of the
/// other types stay in the value (switching back restores them). A polynomial without
/// coefficients gets [0] and a table without rows [[0, 0], [1, 0]], which the file can hold;
/// scalar parameters keep their values (a zero pulse width then shows the core's message).
/// Returns false (value unchanged) for a type the value's kind does not have.
bool SetFunctionType(FieldValue* value, const std::string& type);

/// One scalar parameter of a function type.
struct FunctionParameter {
  /// key as in the file ("amplitude"), label, kind (kQuantity, kNumber or kInteger), dimension
  /// (SI), range and help; `get`/`set` of the descriptor are empty: use get/set below.
  FieldDescriptor field;
  std::function<double(const FieldValue&)> get;
  std::function<void(FieldValue*, double)> set;
};

/// The scalar parameters of functions of `type`, in file order, for a function whose value has
/// the dimension `unit` (the field's dimension: N, N m, rad, m): values in `unit`, rates in
/// unit/s, times in s, frequency in rad/s, phase in rad. Empty for an unknown type.
std::vector<FunctionParameter> FunctionParameters(const std::string& type, const Dimension& unit);

/// The list key of a type: "coefficients" (polynomial), "table" (table) or "".
std::string FunctionListKey(const std::string& type);
/// The list of the value's type as text, SI numbers in their shortest exact form:
/// coefficients "c0, c1, c2" (c_k in unit/s^k), table "t0, v0; t1, v1; ..." (s, unit).
/// "" for a type without a list.
std::string FormatFunctionList(const FieldValue& value);
/// Parses list text of the value's type (the FormatFunctionList form; each number may carry a
/// unit, "10 s, 5 deg") into *value. The reader's rules: at least one coefficient; at least two
/// table rows with strictly increasing times. On failure returns false with *error and leaves
/// *value unchanged.
bool ParseFunctionList(const std::string& text, const Dimension& unit, FieldValue* value,
                       std::string* error);

/// A function as the model file writes it (flow style, SI numbers): "0.05" for a constant load,
/// "{type: sinusoid, offset: 0, amplitude: 0.349, frequency: 0.314, phase: 0}".
std::string FormatFunctionText(const FieldValue& value);

}  // namespace flexdyn::io
