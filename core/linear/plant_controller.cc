#include "core/linear/plant_controller.h"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace flexdyn::linear {

ExchangeTransformation CalcExchangeTransformation(const Eigen::MatrixXd& C_w,
                                                  const std::vector<std::vector<int>>& eligible) {
  const int nr = static_cast<int>(C_w.rows());
  const int ns = static_cast<int>(C_w.cols());
  if (nr > ns) {
    throw std::invalid_argument("exchange: " + std::to_string(nr) + " auxiliary variables for " +
                                std::to_string(ns) + " states");
  }
  ExchangeTransformation ex;
  // III-26, III-27: pivot search on [C | -I] (the -I part only records the row operations).
  Eigen::MatrixXd M = C_w;
  std::vector<char> taken(static_cast<size_t>(ns), 0);
  ex.smallest_pivot = std::numeric_limits<double>::infinity();
  for (int r = 0; r < nr; ++r) {
    const double row_max = M.row(r).cwiseAbs().maxCoeff();
    int jbig = -1;
    double best = 0.0;
    for (int j = 0; j < ns; ++j) {
      if (taken[static_cast<size_t>(j)]) continue;
      if (!eligible.empty() && !eligible[static_cast<size_t>(r)].empty() &&
          std::find(eligible[static_cast<size_t>(r)].begin(), eligible[static_cast<size_t>(r)].end(),
                    j) == eligible[static_cast<size_t>(r)].end()) {
        continue;
      }
      if (std::abs(M(r, j)) > best) {
        best = std::abs(M(r, j));
        jbig = j;
      }
    }
    if (jbig < 0 || best <= 1e-12 * std::max(row_max, C_w.row(r).cwiseAbs().maxCoeff())) {
      throw std::invalid_argument("exchange: auxiliary variable " + std::to_string(r + 1) +
                                  " does not depend on any eligible state not already exchanged "
                                  "(the sensor/control outputs are not independent)");
    }
    ex.smallest_pivot = std::min(ex.smallest_pivot, best / std::max(row_max, 1e-300));
    taken[static_cast<size_t>(jbig)] = 1;
    ex.eliminated.push_back(jbig);
    M.row(r) /= M(r, jbig);
    for (int i = r + 1; i < nr; ++i) M.row(i) -= M(i, jbig) * M.row(r);
  }
  for (int j = 0; j < ns; ++j) {
    if (!taken[static_cast<size_t>(j)]) ex.retained.push_back(j);
  }
  // Z = [Y1; w] = R_inv Y with R_inv = [selection; C_w]; R = R_inv^-1 (III-23).
  ex.R_inv = Eigen::MatrixXd::Zero(ns, ns);
  for (size_t i = 0; i < ex.retained.size(); ++i) {
    ex.R_inv(static_cast<Eigen::Index>(i), ex.retained[i]) = 1.0;
  }
  ex.R_inv.bottomRows(nr) = C_w;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(ex.R_inv);
  ex.R = lu.inverse();
  return ex;
}

std::vector<std::string> PlantControllerModel::sensor_names() const {
  return {z.state_names.begin() + num_plant, z.state_names.begin() + num_plant + num_sensors};
}

std::vector<std::string> PlantControllerModel::control_output_names() const {
  const int start = num_plant + num_sensors + num_controller;
  return {z.state_names.begin() + start, z.state_names.begin() + start + num_control_outputs};
}

namespace {

std::vector<int> Resolve(const std::vector<std::string>& names, const std::vector<std::string>& specs,
                         const std::string& kind) {
  std::vector<int> out;
  for (const std::string& s : specs) out.push_back(ResolveChannel(names, s, kind));
  return out;
}

Eigen::MatrixXd Sub(const Eigen::MatrixXd& M, const std::vector<int>& rows, const std::vector<int>& cols) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols.size()));
  for (size_t i = 0; i < rows.size(); ++i) {
    for (size_t j = 0; j < cols.size(); ++j) out(i, j) = M(rows[i], cols[j]);
  }
  return out;
}

std::vector<int> Iota(int begin, int end) {
  std::vector<int> v;
  for (int i = begin; i < end; ++i) v.push_back(i);
  return v;
}

}  // namespace

PlantControllerModel BuildPlantControllerModel(const StateSpace& sys, const PartitionSpec& spec) {
  ValidateStateSpace(sys, "partition");
  const int n = sys.num_states();
  const std::vector<int> plant = Resolve(sys.state_names, spec.plant_states, "state");
  const std::vector<int> ctrl = Resolve(sys.state_names, spec.controller_states, "state");
  const std::vector<int> sens_st = Resolve(sys.state_names, spec.sensor_states, "state");
  const std::vector<int> cout_st = Resolve(sys.state_names, spec.control_output_states, "state");
  const std::vector<int> sens_out = Resolve(sys.output_names, spec.sensor_outputs, "output");
  const std::vector<int> cout_out = Resolve(sys.output_names, spec.control_outputs, "output");
  // every state in exactly one group
  std::vector<int> group(static_cast<size_t>(n), -1);
  const std::vector<const std::vector<int>*> groups = {&plant, &sens_st, &ctrl, &cout_st};
  const char* group_names[] = {"plant_states", "sensor_states", "controller_states",
                               "control_output_states"};
  for (int g = 0; g < 4; ++g) {
    for (int i : *groups[static_cast<size_t>(g)]) {
      if (group[static_cast<size_t>(i)] != -1) {
        throw std::invalid_argument("partition: state '" + sys.state_names[static_cast<size_t>(i)] +
                                    "' is listed in both " + group_names[group[static_cast<size_t>(i)]] +
                                    " and " + group_names[g]);
      }
      group[static_cast<size_t>(i)] = g;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (group[static_cast<size_t>(i)] == -1) {
      throw std::invalid_argument("partition: state '" + sys.state_names[static_cast<size_t>(i)] +
                                  "' is in no group (plant_states, controller_states, sensor_states "
                                  "or control_output_states)");
    }
  }
  std::vector<int> w_rows = sens_out;
  w_rows.insert(w_rows.end(), cout_out.begin(), cout_out.end());
  for (int r : w_rows) {
    if (sys.D.cols() > 0 && sys.D.row(r).cwiseAbs().maxCoeff() != 0.0) {
      throw std::invalid_argument("partition: output '" + sys.output_names[static_cast<size_t>(r)] +
                                  "' depends on the inputs (D != 0); auxiliary variables must be "
                                  "functions of the state only (CR-144020 eq. III-20)");
    }
  }
  PlantControllerModel pc;
  StateSpace y_sys = sys;  // in the original or the exchanged coordinates
  std::vector<int> order_y, order_s, order_d, order_b;  // indices into y_sys states
  if (!w_rows.empty()) {
    Eigen::MatrixXd C_w(static_cast<Eigen::Index>(w_rows.size()), n);
    std::vector<std::vector<int>> eligible;
    for (size_t r = 0; r < w_rows.size(); ++r) {
      C_w.row(static_cast<Eigen::Index>(r)) = sys.C.row(w_rows[r]);
      eligible.push_back(r < sens_out.size() ? plant : ctrl);
    }
    pc.exchange = CalcExchangeTransformation(C_w, eligible);
    pc.exchanged = true;
    const ExchangeTransformation& ex = pc.exchange;
    y_sys.A = ex.R_inv * sys.A * ex.R;
    y_sys.B = ex.R_inv * sys.B;
    y_sys.C = sys.C * ex.R;
    y_sys.state_names.clear();
    for (int i : ex.retained) y_sys.state_names.push_back(sys.state_names[static_cast<size_t>(i)]);
    for (int r : w_rows) y_sys.state_names.push_back(sys.output_names[static_cast<size_t>(r)]);
    // groups in the exchanged coordinates
    for (size_t i = 0; i < ex.retained.size(); ++i) {
      const int g = group[static_cast<size_t>(ex.retained[i])];
      const int zi = static_cast<int>(i);
      (g == 0 ? order_y : g == 1 ? order_s : g == 2 ? order_d : order_b).push_back(zi);
    }
    const int nret = static_cast<int>(ex.retained.size());
    for (size_t r = 0; r < w_rows.size(); ++r) {
      (r < sens_out.size() ? order_s : order_b).push_back(nret + static_cast<int>(r));
    }
  } else {
    for (int i = 0; i < n; ++i) {
      const int g = group[static_cast<size_t>(i)];
      (g == 0 ? order_y : g == 1 ? order_s : g == 2 ? order_d : order_b).push_back(i);
    }
  }
  // Reorder: [y; X_ss; delta; B]. sensor_states come before exchanged sensors, likewise for B,
  // because the retained ones are listed first.
  std::vector<int> order = order_y;
  order.insert(order.end(), order_s.begin(), order_s.end());
  order.insert(order.end(), order_d.begin(), order_d.end());
  order.insert(order.end(), order_b.begin(), order_b.end());
  StateSpace& z = pc.z;
  z.A = Sub(y_sys.A, order, order);
  z.B = Sub(y_sys.B, order, Iota(0, sys.num_inputs()));
  z.C = Sub(y_sys.C, Iota(0, sys.num_outputs()), order);
  z.D = sys.D;
  for (int i : order) z.state_names.push_back(y_sys.state_names[static_cast<size_t>(i)]);
  z.input_names = sys.input_names;
  z.output_names = sys.output_names;
  pc.num_plant = static_cast<int>(order_y.size());
  pc.num_sensors = static_cast<int>(order_s.size());
  pc.num_controller = static_cast<int>(order_d.size());
  pc.num_control_outputs = static_cast<int>(order_b.size());
  for (const std::string& f : spec.feedback_channels) {
    pc.feedback_channels.push_back(ResolveChannel(pc.control_output_names(), f, "control output"));
  }
  // III-29 structure: a31 = a41 = 0 (controller does not read plant states y directly),
  // a13 = a23 = 0 (plant does not read controller states delta directly).
  const int ny = pc.num_plant, ns = pc.num_sensors, nd = pc.num_controller, nb = pc.num_control_outputs;
  const double scale = z.A.size() > 0 ? z.A.cwiseAbs().maxCoeff() : 1.0;
  auto check = [&](int r0, int nr, int c0, int nc, const std::string& what) {
    if (nr == 0 || nc == 0) return;
    const double v = z.A.block(r0, c0, nr, nc).cwiseAbs().maxCoeff();
    if (v > 1e-9 * scale) {
      std::ostringstream msg;
      msg << what << " is not zero (max |entry| " << v
          << "): the partition does not have the III-29 structure; typed transfer functions "
             "then differ from the report's block-diagram meaning";
      pc.warnings.push_back(msg.str());
    }
  };
  check(ny + ns, nd, 0, ny, "a31 (controller states from plant states)");
  check(ny + ns + nd, nb, 0, ny, "a41 (control outputs from plant states)");
  check(0, ny, ny + ns, nd, "a13 (plant states from controller states)");
  check(ny, ns, ny + ns, nd, "a23 (sensor signals from controller states)");
  return pc;
}

TransferFunctionType ParseTransferFunctionType(const std::string& text) {
  static const char* names[] = {"I", "II", "III", "IV", "V", "VI", "VII"};
  for (int i = 0; i < 7; ++i) {
    if (text == names[i] || text == std::to_string(i + 1)) return static_cast<TransferFunctionType>(i + 1);
  }
  throw std::invalid_argument("unknown transfer function type '" + text + "': use I, II, III, IV, V, VI or VII");
}

std::string ToString(TransferFunctionType type) {
  static const char* names[] = {"I", "II", "III", "IV", "V", "VI", "VII"};
  return names[static_cast<int>(type) - 1];
}

StateSpace MakeTypedTransferFunction(const PlantControllerModel& model, TransferFunctionType type,
                                     const std::string& input, const std::string& output) {
  const Eigen::MatrixXd& A = model.z.A;
  const int ny = model.num_plant, ns = model.num_sensors, nd = model.num_controller,
            nb = model.num_control_outputs;
  const int n = ny + ns + nd + nb;
  const int s0 = ny, d0 = ny + ns, b0 = ny + ns + nd;
  const std::vector<std::string> sensors = model.sensor_names();
  const std::vector<std::string> controls = model.control_output_names();
  const bool input_is_rt = type == TransferFunctionType::kI || type == TransferFunctionType::kIII ||
                           type == TransferFunctionType::kV || type == TransferFunctionType::kVII;
  const int q = input_is_rt ? b0 + ResolveChannel(controls, input, "control output (R_T channel)")
                            : s0 + ResolveChannel(sensors, input, "sensor signal (R_s channel)");
  int p = 0;
  switch (type) {
    case TransferFunctionType::kI:
    case TransferFunctionType::kIV:
      p = s0 + ResolveChannel(sensors, output, "sensor signal");
      break;
    case TransferFunctionType::kII:
    case TransferFunctionType::kIII:
    case TransferFunctionType::kVII:
      p = b0 + ResolveChannel(controls, output, "control output");
      break;
    case TransferFunctionType::kV:
    case TransferFunctionType::kVI:
      p = ResolveChannel(model.z.state_names, output, "state");
      break;
  }
  // b_T = [-a14; -a24; 0; 0] column q, b_s = [0; 0; a32; a42] column q (III-30).
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  if (input_is_rt) {
    b.head(d0) = -A.block(0, q, d0, 1);
  } else {
    b.tail(n - d0) = A.block(d0, q, n - d0, 1);
  }
  Eigen::MatrixXd R = A;
  std::vector<int> keep = Iota(0, n);
  switch (type) {
    case TransferFunctionType::kI:  // III-50, III-51: y and X_ss only
      keep = Iota(0, d0);
      break;
    case TransferFunctionType::kII:  // III-54: delta and B only
      keep = Iota(d0, n);
      break;
    case TransferFunctionType::kIII:  // III-56: a14 = a24 = 0
      R.block(0, b0, d0, nb).setZero();
      break;
    case TransferFunctionType::kIV:  // III-58: a32 = a42 = 0
      R.block(d0, s0, n - d0, ns).setZero();
      break;
    case TransferFunctionType::kV:   // III-60
    case TransferFunctionType::kVI:  // III-62
      break;
    case TransferFunctionType::kVII:  // III-63: keep only the feedback channels of a14, a24
      for (int c = 0; c < nb; ++c) {
        if (std::find(model.feedback_channels.begin(), model.feedback_channels.end(), c) ==
            model.feedback_channels.end()) {
          R.block(0, b0 + c, d0, 1).setZero();
        }
      }
      break;
  }
  if (std::find(keep.begin(), keep.end(), p) == keep.end()) {
    throw std::invalid_argument("transfer function type " + ToString(type) + ": output '" + output +
                                "' is not a state of the reduced system");
  }
  StateSpace siso;
  siso.A = Sub(R, keep, keep);
  siso.B.resize(static_cast<Eigen::Index>(keep.size()), 1);
  siso.C = Eigen::MatrixXd::Zero(1, static_cast<Eigen::Index>(keep.size()));
  for (size_t i = 0; i < keep.size(); ++i) {
    siso.B(static_cast<Eigen::Index>(i), 0) = b(keep[i]);
    if (keep[i] == p) siso.C(0, static_cast<Eigen::Index>(i)) = 1.0;
    siso.state_names.push_back(model.z.state_names[static_cast<size_t>(keep[i])]);
  }
  siso.D = Eigen::MatrixXd::Zero(1, 1);
  const std::string in_name = (input_is_rt ? "R_T:" : "R_s:") + model.z.state_names[static_cast<size_t>(q)];
  siso.input_names = {in_name};
  siso.output_names = {model.z.state_names[static_cast<size_t>(p)]};
  return siso;
}

// ------------------------------------------------------------------ PlantControllerLoop

std::vector<std::string> PlantControllerLoop::sensor_names() const {
  return {controller.input_names.begin(), controller.input_names.begin() + num_sensors};
}

std::vector<std::string> PlantControllerLoop::control_output_names() const {
  return {controller.output_names.begin(), controller.output_names.begin() + num_control_outputs};
}

void ValidatePlantControllerLoop(const PlantControllerLoop& loop) {
  ValidateStateSpace(loop.plant, "plant/controller loop: plant");
  ValidateStateSpace(loop.controller, "plant/controller loop: controller");
  const StateSpace& P = loop.plant;
  const StateSpace& K = loop.controller;
  if (K.num_outputs() != P.num_inputs()) {
    throw std::invalid_argument("plant/controller loop: the controller has " +
                                std::to_string(K.num_outputs()) + " outputs for " +
                                std::to_string(P.num_inputs()) + " plant inputs");
  }
  if (K.num_inputs() > P.num_outputs()) {
    throw std::invalid_argument("plant/controller loop: the controller reads " +
                                std::to_string(K.num_inputs()) + " signals, the plant has " +
                                std::to_string(P.num_outputs()) + " outputs");
  }
  if (loop.num_sensors < 0 || loop.num_sensors > K.num_inputs() || loop.num_control_outputs < 0 ||
      loop.num_control_outputs > K.num_outputs()) {
    throw std::invalid_argument("plant/controller loop: more sensor signals or control outputs than "
                                "controller inputs or outputs");
  }
  for (int c : loop.feedback_channels) {
    if (c < 0 || c >= loop.num_control_outputs) {
      throw std::invalid_argument("plant/controller loop: feedback channel " + std::to_string(c + 1) +
                                  " is not a control output");
    }
  }
}

namespace {

// "R_T:name" -> "name" (the CLI shows typed inputs with this prefix).
std::string StripPrefix(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0 ? s.substr(prefix.size()) : s;
}

StateSpace Siso(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::RowVectorXd& c,
                double d, const std::vector<std::string>& state_names, const std::string& in,
                const std::string& out) {
  StateSpace siso;
  siso.A = A;
  siso.B = b;
  siso.C = c;
  siso.D = Eigen::MatrixXd::Constant(1, 1, d);
  siso.state_names = state_names;
  siso.input_names = {in};
  siso.output_names = {out};
  return siso;
}

}  // namespace

StateSpace MakeTypedTransferFunction(const PlantControllerLoop& loop, TransferFunctionType type,
                                     const std::string& input, const std::string& output) {
  ValidatePlantControllerLoop(loop);
  const StateSpace& P = loop.plant;
  const StateSpace& K = loop.controller;
  const int np = P.num_states(), nk = K.num_states();
  const int mc = P.num_inputs();   // loop commands (B first)
  const int ms = K.num_inputs();   // loop signals (X_ss first)
  const int pp = P.num_outputs();  // plant outputs (loop signals first)
  const int nb = loop.num_control_outputs, ns = loop.num_sensors;
  const std::vector<std::string> sensors = loop.sensor_names();
  const std::vector<std::string> controls = loop.control_output_names();
  const bool input_is_rt = type == TransferFunctionType::kI || type == TransferFunctionType::kIII ||
                           type == TransferFunctionType::kV || type == TransferFunctionType::kVII;
  const int q = input_is_rt
                    ? ResolveChannel(controls, StripPrefix(input, "R_T:"), "control output (R_T channel)")
                    : ResolveChannel(sensors, StripPrefix(input, "R_s:"), "sensor signal (R_s channel)");
  const std::string in_name = (input_is_rt ? "R_T:" : "R_s:") + (input_is_rt ? controls : sensors)[static_cast<size_t>(q)];
  // Types I and II: one block alone (the other one's states would only add decoupling zeros).
  if (type == TransferFunctionType::kI) {  // III-50, III-51: X_ss / R_T = -G
    const int p = ResolveChannel(sensors, output, "sensor signal");
    return Siso(P.A, -P.B.col(q), P.C.row(p), -P.D(p, q), P.state_names, in_name, sensors[static_cast<size_t>(p)]);
  }
  if (type == TransferFunctionType::kII) {  // III-54: B / X_ss = H
    const int p = ResolveChannel(controls, output, "control output");
    return Siso(K.A, K.B.col(q), K.C.row(p), K.D(p, q), K.state_names, in_name, controls[static_cast<size_t>(p)]);
  }
  // Which connections are made: u = Mu y_k + e_u r,  s = Ms y_p[0..ms) + e_s r.
  Eigen::VectorXd mu = Eigen::VectorXd::Ones(mc), msk = Eigen::VectorXd::Ones(ms);
  if (type == TransferFunctionType::kIII) mu.head(nb).setZero();  // III-56: a14 = a24 = 0
  if (type == TransferFunctionType::kIV) msk.head(ns).setZero();  // III-58: a32 = a42 = 0
  if (type == TransferFunctionType::kVII) {                        // III-63
    mu.head(nb).setZero();
    for (int c : loop.feedback_channels) mu(c) = 1.0;
  }
  Eigen::VectorXd e_u = Eigen::VectorXd::Zero(mc), e_s = Eigen::VectorXd::Zero(ms);
  if (input_is_rt) {
    e_u(q) = -1.0;  // the plant sees B - R_T (b_T = -a14)
  } else {
    e_s(q) = 1.0;   // the controller sees X_ss + R_s (b_s = a32)
  }
  const Eigen::MatrixXd Mu = mu.asDiagonal();
  const Eigen::MatrixXd Ms = msk.asDiagonal();
  const Eigen::MatrixXd Cs = P.C.topRows(ms), Ds = P.D.topRows(ms);  // s rows of the plant
  // y_k = C_k x_k + D_k (Ms (C_s x_p + D_s u) + e_s r), u = Mu y_k + e_u r:
  // (I - D_k Ms D_s Mu) y_k = D_k Ms C_s x_p + C_k x_k + D_k (Ms D_s e_u + e_s) r.
  const Eigen::MatrixXd W = Eigen::MatrixXd::Identity(mc, mc) - K.D * Ms * Ds * Mu;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(W);
  if (mc > 0 && qr.rank() < mc) {
    throw std::invalid_argument("typed transfer function: algebraic loop between the plant's and the "
                                "controller's feedthrough (I - D_k D_p is singular)");
  }
  Eigen::MatrixXd rhs_x(mc, np + nk);
  rhs_x << K.D * Ms * Cs, K.C;
  const Eigen::MatrixXd Yx = mc > 0 ? Eigen::MatrixXd(qr.solve(rhs_x)) : Eigen::MatrixXd::Zero(0, np + nk);
  const Eigen::VectorXd Yr = mc > 0 ? Eigen::VectorXd(qr.solve(K.D * (Ms * Ds * e_u + e_s)))
                                    : Eigen::VectorXd::Zero(0);
  const Eigen::MatrixXd Ux = Mu * Yx;
  const Eigen::VectorXd Ur = Mu * Yr + e_u;
  Eigen::MatrixXd Px(pp, np + nk);
  Px << P.C, Eigen::MatrixXd::Zero(pp, nk);
  Px += P.D * Ux;
  const Eigen::VectorXd Pr = P.D * Ur;
  const Eigen::MatrixXd Sx = Ms * Px.topRows(ms);
  const Eigen::VectorXd Sr = Ms * Pr.head(ms) + e_s;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(np + nk, np + nk);
  A.topLeftCorner(np, np) = P.A;
  A.bottomRightCorner(nk, nk) = K.A;
  A.topRows(np) += P.B * Ux;
  A.bottomRows(nk) += K.B * Sx;
  Eigen::VectorXd b(np + nk);
  b << P.B * Ur, K.B * Sr;
  std::vector<std::string> states = P.state_names;
  states.insert(states.end(), K.state_names.begin(), K.state_names.end());
  // The output row.
  Eigen::RowVectorXd c = Eigen::RowVectorXd::Zero(np + nk);
  double d = 0.0;
  std::string out_name;
  auto plant_output = [&](int p) {
    c = Px.row(p);
    d = Pr(p);
    out_name = P.output_names[static_cast<size_t>(p)];
  };
  auto controller_output = [&](int p) {
    c = Yx.row(p);
    d = Yr(p);
    out_name = K.output_names[static_cast<size_t>(p)];
  };
  switch (type) {
    case TransferFunctionType::kIV:
      plant_output(ResolveChannel(sensors, output, "sensor signal"));
      break;
    case TransferFunctionType::kIII:
    case TransferFunctionType::kVII:
      controller_output(ResolveChannel(controls, output, "control output"));
      break;
    default: {  // V, VI: any state or output
      std::vector<std::string> all = states;
      all.insert(all.end(), P.output_names.begin(), P.output_names.end());
      all.insert(all.end(), K.output_names.begin(), K.output_names.end());
      const int p = ResolveChannel(all, output, "state or output");
      if (p < np + nk) {
        c(p) = 1.0;
        out_name = states[static_cast<size_t>(p)];
      } else if (p < np + nk + pp) {
        plant_output(p - np - nk);
      } else {
        controller_output(p - np - nk - pp);
      }
    }
  }
  return Siso(A, b, c, d, states, in_name, out_name);
}

}  // namespace flexdyn::linear
