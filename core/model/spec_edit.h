#pragma once
// Structural edits of a ModelSpec for the workbench: add, remove and rename items keeping every
// reference by name consistent (hinge points name bodies, wheels/loads/surfaces/thermal name
// sensors, ...), and the topology of the spec (tree and loop-closing hinges) before it compiles.
// Plain functions on plain data: the GUI wraps each in an undo command.

#include <string>
#include <vector>

#include "core/io/spec_fields.h"
#include "core/model/model_spec.h"

namespace flexdyn {

/// `base` if no item of the section has that name, else base2, base3, ...
std::string UniqueItemName(const ModelSpec& spec, io::SpecSection section, const std::string& base);

/// Appends a rigid body (1 kg, inertia diag(0.1, 0.1, 0.1) kg m^2 about its reference point).
/// Returns its index.
int AddRigidBody(ModelSpec* spec, const std::string& name);

/// Appends a hinge from p on `p_body` (a body or "inertial") to q on `q_body`: a free hinge
/// when p is the inertial frame (a floating body), else revolute about axis 3. Returns its index.
int AddHinge(ModelSpec* spec, const std::string& name, const std::string& p_body,
             const std::string& q_body);

/// Appends a sensor at the reference point of `body`. Returns its index.
int AddSensor(ModelSpec* spec, const std::string& name, const std::string& body);

/// Appends a momentum wheel spinning about the n axis of a new sensor at the reference point of
/// `body` (spin inertia 0.1 kg m^2, transverse 0.05 kg m^2). Returns the wheel's index.
int AddWheel(ModelSpec* spec, const std::string& name, const std::string& body);

/// Appends a shape to the 3-D view geometry of body `body` (index): a 0.2 m box, or the FE
/// mesh for finite-element bodies. Returns its kGeometry index.
int AddGeometryShape(ModelSpec* spec, int body);

/// Appends a controller with no blocks and no outputs (it compiles as is). Returns its index.
int AddController(ModelSpec* spec, const std::string& name);

/// `base` if controller `controller` has no block of that name, else base2, base3, ... (block
/// names are unique per controller).
std::string UniqueBlockName(const ModelSpec& spec, int controller, const std::string& base);

/// Sets the type-specific parameters of `block` to the defaults of `type` (its name, inputs and
/// location stay; the type is set). The defaults compile where a block can without its inputs:
///   constant [0]; function 0; gain 1; sum signs from the inputs; pid / discrete_pid kp = 1;
///   saturation, rate_limit: no limits; deadband [0, 0]; transfer_function 1/(s + 1);
///   state_space A = -1, B = C = 1 (one input); discrete ones 1/z, A = 0, B = C = 1 at 0.1 s;
///   pwm sampled at 0.1 s; on_off no hysteresis; plugin no library.
/// Types that take an input and have none, and a plugin without a library, get the compiler's
/// diagnostic ("... has no input", "library ...") until the user fills them in. Constant and
/// function blocks take no input: their inputs are cleared. Non-plugin inputs lose their ports.
void ResetBlockParameters(control::BlockSpec* block, control::BlockType type);

/// Appends a block of `type` named `name` (see UniqueBlockName) with no inputs and the defaults
/// of ResetBlockParameters to controller `controller` (index; std::invalid_argument if out of
/// range). Returns its kControllerBlock (flat) index.
int AddControllerBlock(ModelSpec* spec, int controller, control::BlockType type, const std::string& name);

/// Changes the type of block `flat_block_index` (kControllerBlock numbering), keeping its name
/// and inputs and resetting its parameters to the new type's defaults (ResetBlockParameters).
/// std::invalid_argument if the index is out of range.
void SetControllerBlockType(ModelSpec* spec, int flat_block_index, control::BlockType type);

/// The items that refer to `item` and go with it when it is removed: a body's hinges and sensors,
/// and (recursively) what refers to those sensors (wheels, loads, surfaces, thermal, relative_to).
std::vector<io::SpecItem> DependentItems(const ModelSpec& spec, const io::SpecItem& item);

/// Removes the item and its DependentItems. Returns the paths ("bodies[hub]") of what was removed.
std::vector<std::string> RemoveItem(ModelSpec* spec, const io::SpecItem& item);

/// Renames a body, hinge, sensor, wheel, load or controller and every reference to it. Returns
/// false with *error if the name is not valid or taken (the spec is then unchanged).
bool RenameItem(ModelSpec* spec, const io::SpecItem& item, const std::string& new_name,
                std::string* error);

/// The hinge graph of a spec as model::Compile will build it (core/model/model.cc, ITOPOL):
/// a spanning tree grown from the inertial frame, lower-numbered hinges first; the others close
/// loops. Hinges naming unknown bodies are neither.
struct SpecTopology {
  std::vector<char> hinge_in_tree;   ///< per hinge
  std::vector<char> hinge_valid;     ///< both ends name the inertial frame or a body
  std::vector<int> body_depth;       ///< tree depth (1 = child of the inertial frame), -1 unplaced
};
SpecTopology DescribeTopology(const ModelSpec& spec);

/// Index of the body with this name, -1 for "inertial" or none.
int FindBody(const ModelSpec& spec, const std::string& name);

}  // namespace flexdyn
