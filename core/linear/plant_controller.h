#pragma once
// The plant/controller framework of CR-144020 sections III.C and III.D (eqs. III-22 to III-30,
// III-49 to III-63).
//
// 1. Exchange (III-22 to III-27): auxiliary outputs w = C_w Y (sensor signals X_ss and control
//    outputs B, rows of C with D = 0) replace as many original states. The state to eliminate for
//    each w is chosen by the report's pivot search on [C_w | -I]: for row r the largest |entry|
//    among the eligible, not yet chosen columns; the row is normalized and that column is
//    eliminated from the rows below. With Y1 the retained and Y2 the eliminated states,
//      Z = [Y1; w] = R^-1 Y,  R^-1 = [selection of Y1; C_w],  A_Z = R^-1 A R  (III-23, III-24).
//    Eligible columns: a sensor signal may replace a plant state and a control output a
//    controller state, which keeps the III-29 structure (the report searches all columns; for
//    sensors that read plant states and outputs that read controller states this is the same).
// 2. Partition (III-29, III-30): Z = [y; X_ss; delta; B] with a31 = a41 = a13 = a23 = 0; the
//    external inputs are R_T (b_T = [-a14; -a24; 0; 0]) and R_s (b_s = [0; 0; a32; a42]).
// 3. Types I..VII: a reduced matrix R and an input column b (III-49 to III-63); the output is one
//    state of Z, so each is a SISO state space (R, b, e_p^T, 0).
// 4. PlantControllerLoop: the same types by interconnecting a plant and a controller given as
//    two state spaces, for controllers whose outputs B are not states (direct feedthrough);
//    FlexDyn models use it (core/linear/model_linearization.h, LinearizeModelPlantController).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/linear/state_space.h"

namespace flexdyn::linear {

/// Which states/outputs of a state-space model play which role. Entries are state or output
/// names, or 1-based indices, of the original model (see docs/linear-analysis.md "Partition file").
struct PartitionSpec {
  std::vector<std::string> plant_states;           ///< plant states y (incl. those exchanged)
  std::vector<std::string> controller_states;      ///< controller states delta (incl. exchanged)
  std::vector<std::string> sensor_states;          ///< states that already are sensor signals
  std::vector<std::string> control_output_states;  ///< states that already are control outputs
  std::vector<std::string> sensor_outputs;         ///< outputs exchanged in as sensor signals
  std::vector<std::string> control_outputs;        ///< outputs exchanged in as control outputs
  std::vector<std::string> feedback_channels;      ///< Type VII: control outputs that feed back
};

struct ExchangeTransformation {
  Eigen::MatrixXd R;             ///< (n x n) Y = R Z
  Eigen::MatrixXd R_inv;         ///< (n x n) Z = R_inv Y
  std::vector<int> retained;     ///< original indices of Y1, in order
  std::vector<int> eliminated;   ///< original index eliminated for each row of C_w
  double smallest_pivot = 0.0;   ///< |pivot| after normalization by the row's largest entry
};

/// The report's variable exchange for w = C_w Y. `eligible[r]` (optional, per row) lists the
/// columns row r may pivot on; empty = all. Throws std::invalid_argument when a row has no
/// non-zero eligible entry left (the w are not independent of each other).
ExchangeTransformation CalcExchangeTransformation(
    const Eigen::MatrixXd& C_w, const std::vector<std::vector<int>>& eligible = {});

/// A model in the partitioned form III-30.
struct PlantControllerModel {
  StateSpace z;  ///< A_Z, B_Z, C_Z, D in the order [y; X_ss; delta; B], with names
  int num_plant = 0;
  int num_sensors = 0;
  int num_controller = 0;
  int num_control_outputs = 0;
  std::vector<int> feedback_channels;  ///< 0-based control-output indices feeding back (Type VII)
  std::vector<std::string> warnings;   ///< structure violations (a31, a41, a13, a23 not zero)
  bool exchanged = false;
  ExchangeTransformation exchange;

  std::vector<std::string> sensor_names() const;
  std::vector<std::string> control_output_names() const;
};

/// Applies the exchange (when spec names sensor/control outputs) and orders the states.
/// Throws std::invalid_argument for an inconsistent spec (a state in two groups, none, ...).
PlantControllerModel BuildPlantControllerModel(const StateSpace& sys, const PartitionSpec& spec);

enum class TransferFunctionType { kI = 1, kII, kIII, kIV, kV, kVI, kVII };

/// "I".."VII" (or "1".."7"); throws std::invalid_argument otherwise.
TransferFunctionType ParseTransferFunctionType(const std::string& text);
std::string ToString(TransferFunctionType type);

/// The SISO system of a report transfer-function type:
///   I    X_ss^p / R_T^q   (plant)           II   B^p / X_ss^q   (controller)
///   III  B^p / R_T^q      (open loop GH)    IV   X_ss^p / R_s^q (open loop HG)
///   V    Z^p / R_T^q      (closed loop)     VI   Z^p / R_s^q    (closed loop, sensor noise)
///   VII  B^p / R_T^q      (quasi-open loop: only feedback_channels feed back)
/// `input` is a control-output name/index for R_T (I, III, V, VII) or a sensor name/index for R_s
/// and X_ss (II, IV, VI); `output` is a sensor (I, IV), a control output (II, III, VII) or any
/// state of Z (V, VI). Indices are 1-based within the group; names are Z state names.
StateSpace MakeTypedTransferFunction(const PlantControllerModel& model, TransferFunctionType type,
                                     const std::string& input, const std::string& output);

/// The partition III-29/III-30 as an interconnection of two linear systems, for loops whose
/// control outputs B are not states (a controller with direct feedthrough, e.g. a PD gain):
///   plant       x_p' = A_p x_p + B_p u,  y_p = C_p x_p + D_p u;   u = [B; other loop commands]
///   controller  x_k' = A_k x_k + B_k s,  y_k = C_k x_k + D_k s;   s = [X_ss; other loop signals]
/// The controller reads the first controller.num_inputs() plant outputs (s) and drives all plant
/// inputs (y_k = u); the plant may have more outputs after s. With no cut, u = y_k and s = the
/// first plant outputs: the closed loop (positive feedback as written: H carries the sign, e.g.
/// H = -(kp + kd s)). The "other" signals and commands (not X_ss, not B) form side loops that
/// stay closed in Types III..VII and are absent in Types I (plant alone) and II (controller
/// alone), exactly as a31, a13 != 0 in the state-space form.
struct PlantControllerLoop {
  StateSpace plant;       ///< inputs: the loop commands (B first); outputs: signals (X_ss first)
  StateSpace controller;  ///< inputs: the loop signals (X_ss first); outputs: the loop commands
  int num_sensors = 0;          ///< X_ss: the first num_sensors controller inputs
  int num_control_outputs = 0;  ///< B: the first num_control_outputs controller outputs
  std::vector<int> feedback_channels;  ///< Type VII: 0-based B indices that keep feeding back
  std::vector<std::string> warnings;   ///< side loops, held sampled blocks, ...

  std::vector<std::string> sensor_names() const;          ///< X_ss (controller input names)
  std::vector<std::string> control_output_names() const;  ///< B (controller output names)
};

/// Throws std::invalid_argument when the sizes of a PlantControllerLoop do not fit together.
void ValidatePlantControllerLoop(const PlantControllerLoop& loop);

/// The SISO system of a report type for a PlantControllerLoop, with the same meaning and signs
/// as for a PlantControllerModel (docs/linear-analysis.md "Transfer-function types"): R_T enters
/// the plant as u_B = B - R_T (b_T = -a14), R_s the controller as X_ss + R_s (b_s = a32).
///   I    X_ss^p / R_T^q: plant alone (A_p, -B_p e_q, C_p row p, -D_p)
///   II   B^p / X_ss^q:   controller alone (A_k, B_k e_q, C_k row p, D_k)
///   III  B^p / R_T^q:    all B cut from the plant          IV  X_ss^p / R_s^q: X_ss cut from H
///   V    Z^p / R_T^q, VI Z^p / R_s^q: closed loop          VII as III, `feedback_channels` closed
/// `input`: a B name (R_T; "R_T:" prefix allowed) or an X_ss name (R_s; "R_s:" allowed), or a
/// 1-based index in that group. `output`: X_ss (I, IV) or B (II, III, VII) by name or index; for
/// V and VI any plant state, controller state, plant output or controller output, by name or by
/// 1-based index in that combined list. States of III..VII: [x_p; x_k] with their names. The
/// result may have D != 0 (feedthrough controller). Throws std::invalid_argument for an unknown
/// channel or an algebraic loop (I - D_k D_p singular).
StateSpace MakeTypedTransferFunction(const PlantControllerLoop& loop, TransferFunctionType type,
                                     const std::string& input, const std::string& output);

}  // namespace flexdyn::linear
