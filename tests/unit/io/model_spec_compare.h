#pragma once
// Exact field-by-field comparison of two ModelSpecs for the io round-trip tests (locs and
// source_file are where an item was read from, not model content, and are not compared).
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "core/model/model_spec.h"

namespace flexdyn::test {

class SpecDiff {
 public:
  std::vector<std::string> differences;

  template <typename T>
  void Check(const std::string& what, const T& a, const T& b) {
    if (!(a == b)) differences.push_back(what);
  }
  void Matrix(const std::string& what, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    if (a.rows() != b.rows() || a.cols() != b.cols()) {
      std::ostringstream s;
      s << what << ": size " << a.rows() << "x" << a.cols() << " vs " << b.rows() << "x"
        << b.cols();
      differences.push_back(s.str());
      return;
    }
    for (Eigen::Index i = 0; i < a.rows(); ++i)
      for (Eigen::Index j = 0; j < a.cols(); ++j)
        if (a(i, j) != b(i, j)) {
          std::ostringstream s;
          s.precision(17);
          s << what << "(" << i << "," << j << "): " << a(i, j) << " vs " << b(i, j);
          differences.push_back(s.str());
          return;
        }
  }
  void Function(const std::string& w, const TimeFunctionSpec& a, const TimeFunctionSpec& b) {
    Check(w + ".kind", a.kind, b.kind);
    Check(w + ".value0", a.value0, b.value0);
    Check(w + ".rate", a.rate, b.rate);
    Check(w + ".coefficients", a.coefficients, b.coefficients);
    Check(w + ".offset", a.offset, b.offset);
    Check(w + ".amplitude", a.amplitude, b.amplitude);
    Check(w + ".frequency", a.frequency, b.frequency);
    Check(w + ".phase", a.phase, b.phase);
    Check(w + ".final_rate", a.final_rate, b.final_rate);
    Check(w + ".duration", a.duration, b.duration);
    Check(w + ".table_time", a.table_time, b.table_time);
    Check(w + ".table_value", a.table_value, b.table_value);
  }
  void LoadFunction(const std::string& w, const LoadFunctionSpec& a, const LoadFunctionSpec& b) {
    Check(w + ".kind", a.kind, b.kind);
    Check(w + ".value", a.value, b.value);
    Check(w + ".before", a.before, b.before);
    Check(w + ".after", a.after, b.after);
    Check(w + ".time", a.time, b.time);
    Check(w + ".amplitude", a.amplitude, b.amplitude);
    Check(w + ".start", a.start, b.start);
    Check(w + ".width", a.width, b.width);
    Check(w + ".period", a.period, b.period);
    Check(w + ".count", a.count, b.count);
    Function(w + ".function", a.function, b.function);
  }
  void Point(const std::string& w, const HingePointSpec& a, const HingePointSpec& b) {
    Check(w + ".body", a.body, b.body);
    Matrix(w + ".position", a.position_B, b.position_B);
    Matrix(w + ".R_BP0", a.R_BP0, b.R_BP0);
    Matrix(w + ".modal_translation", a.modal_translation, b.modal_translation);
    Matrix(w + ".modal_rotation", a.modal_rotation, b.modal_rotation);
    Check(w + ".fe_node", a.fe_node, b.fe_node);
  }
  void Flexible(const std::string& w, const FlexibleSpec& a, const FlexibleSpec& b) {
    Check(w + ".source", a.source, b.source);
    Check(w + ".num_modes", a.num_modes, b.num_modes);
    Matrix(w + ".a", a.integrals.a, b.integrals.a);
    Matrix(w + ".e", a.integrals.e, b.integrals.e);
    Matrix(w + ".d0", a.integrals.d0, b.integrals.d0);
    Check(w + ".b.size", a.integrals.b.size(), b.integrals.b.size());
    for (size_t k = 0; k < a.integrals.b.size() && k < b.integrals.b.size(); ++k)
      Matrix(w + ".b[" + std::to_string(k) + "]", a.integrals.b[k], b.integrals.b[k]);
    Check(w + ".c.size", a.integrals.c.size(), b.integrals.c.size());
    for (size_t k = 0; k < a.integrals.c.size() && k < b.integrals.c.size(); ++k)
      Matrix(w + ".c[" + std::to_string(k) + "]", a.integrals.c[k], b.integrals.c[k]);
    Matrix(w + ".fe.nodes", a.fe.node_positions_B, b.fe.node_positions_B);
    Matrix(w + ".fe.mass_matrix", a.fe.mass_matrix, b.fe.mass_matrix);
    Matrix(w + ".fe.mode_shapes", a.fe.mode_shapes, b.fe.mode_shapes);
    Check(w + ".fe.beam_elements", a.fe.beam_elements, b.fe.beam_elements);
    Check(w + ".fe.root_node", a.fe.root_node, b.fe.root_node);
    Matrix(w + ".stiffness", a.stiffness, b.stiffness);
    Matrix(w + ".damping", a.damping, b.damping);
    Check(w + ".geometric.present", a.geometric_stiffness.present, b.geometric_stiffness.present);
    Check(w + ".geometric.from_fe", a.geometric_stiffness.from_fe, b.geometric_stiffness.from_fe);
    Check(w + ".geometric.cases.size", a.geometric_stiffness.cases.size(),
          b.geometric_stiffness.cases.size());
    for (size_t k = 0; k < a.geometric_stiffness.cases.size() &&
                       k < b.geometric_stiffness.cases.size();
         ++k)
      Matrix(w + ".geometric.cases[" + std::to_string(k) + "]", a.geometric_stiffness.cases[k],
             b.geometric_stiffness.cases[k]);
    Matrix(w + ".xi0", a.xi0, b.xi0);
    Matrix(w + ".xi_dot0", a.xi_dot0, b.xi_dot0);
  }
  void Geometry(const std::string& w, const GeometrySpec& a, const GeometrySpec& b) {
    Check(w + ".type", a.type, b.type);
    Matrix(w + ".size", a.size, b.size);
    Check(w + ".radius", a.radius, b.radius);
    Check(w + ".length", a.length, b.length);
    Check(w + ".axis", a.axis, b.axis);
    Check(w + ".mesh_file", a.mesh_file, b.mesh_file);
    Check(w + ".mesh_scale", a.mesh_scale, b.mesh_scale);
    Check(w + ".triangles", a.triangles, b.triangles);
    Matrix(w + ".position", a.position_B, b.position_B);
    Matrix(w + ".R_BG", a.R_BG, b.R_BG);
    Check(w + ".color", a.color.has_value(), b.color.has_value());
    if (a.color && b.color) Matrix(w + ".color", *a.color, *b.color);
    Check(w + ".opacity", a.opacity, b.opacity);
  }
  void Layout(const LayoutSpec& a, const LayoutSpec& b) {
    Check("layout.size", a.node_positions.size(), b.node_positions.size());
    for (const auto& [name, xy] : a.node_positions) {
      auto it = b.node_positions.find(name);
      if (it == b.node_positions.end()) differences.push_back("layout." + name + " missing");
      else Matrix("layout." + name, xy, it->second);
    }
  }
  void Spec(const ModelSpec& a, const ModelSpec& b) {
    Layout(a.layout, b.layout);
    Check("format_version", a.format_version, b.format_version);
    Check("name", a.name, b.name);
    const SimulationSpec &sa = a.simulation, &sb = b.simulation;
    Check("t_end", sa.t_end, sb.t_end);
    Check("output_step", sa.output_step, sb.output_step);
    Check("rtol", sa.rtol, sb.rtol);
    Check("atol", sa.atol, sb.atol);
    Check("max_step", sa.max_step, sb.max_step);
    Check("method", sa.method, sb.method);
    Check("bodies.size", a.bodies.size(), b.bodies.size());
    for (size_t i = 0; i < a.bodies.size() && i < b.bodies.size(); ++i) {
      const BodySpec &x = a.bodies[i], &y = b.bodies[i];
      const std::string w = "bodies[" + x.name + "]";
      Check(w + ".name", x.name, y.name);
      Check(w + ".mass", x.mass, y.mass);
      Matrix(w + ".first_moment", x.first_moment_B, y.first_moment_B);
      Matrix(w + ".inertia", x.inertia_B, y.inertia_B);
      Check(w + ".mass_properties_given", x.mass_properties_given, y.mass_properties_given);
      Check(w + ".flexible", x.flexible.has_value(), y.flexible.has_value());
      if (x.flexible && y.flexible) Flexible(w + ".flexible", *x.flexible, *y.flexible);
      Check(w + ".geometry.size", x.geometry.size(), y.geometry.size());
      for (size_t k = 0; k < x.geometry.size() && k < y.geometry.size(); ++k)
        Geometry(w + ".geometry[" + std::to_string(k) + "]", x.geometry[k], y.geometry[k]);
    }
    Check("hinges.size", a.hinges.size(), b.hinges.size());
    for (size_t i = 0; i < a.hinges.size() && i < b.hinges.size(); ++i) {
      const HingeSpec &x = a.hinges[i], &y = b.hinges[i];
      const std::string w = "hinges[" + x.name + "]";
      Check(w + ".name", x.name, y.name);
      Check(w + ".sequence", x.sequence, y.sequence);
      Point(w + ".p", x.p, y.p);
      Point(w + ".q", x.q, y.q);
      for (int k = 0; k < 6; ++k) {
        const CoordinateSpec &c = x.coordinates[k], &d = y.coordinates[k];
        const std::string wc = w + "." + kHingeCoordinateNames[k];
        Check(wc + ".mode", c.mode, d.mode);
        Check(wc + ".initial", c.initial, d.initial);
        Check(wc + ".rate", c.rate, d.rate);
        if (c.mode == CoordinateMode::kPrescribed || d.mode == CoordinateMode::kPrescribed)
          Function(wc + ".prescribed", c.prescribed, d.prescribed);
        if (c.mode == CoordinateMode::kCommanded || d.mode == CoordinateMode::kCommanded) {
          Check(wc + ".commanded.kind", c.commanded.kind, d.commanded.kind);
          Check(wc + ".commanded.servo_time_constant", c.commanded.servo_time_constant,
                d.commanded.servo_time_constant);
          Check(wc + ".commanded.rate_limit", c.commanded.rate_limit, d.commanded.rate_limit);
          Check(wc + ".commanded.acceleration_limit", c.commanded.acceleration_limit,
                d.commanded.acceleration_limit);
        }
        Check(wc + ".spring.present", c.spring.present, d.spring.present);
        Check(wc + ".spring.stiffness", c.spring.stiffness, d.spring.stiffness);
        Check(wc + ".spring.damping", c.spring.damping, d.spring.damping);
        Check(wc + ".spring.neutral", c.spring.neutral, d.spring.neutral);
        Check(wc + ".spring.table_x", c.spring.table_x, d.spring.table_x);
        Check(wc + ".spring.table_force", c.spring.table_force, d.spring.table_force);
      }
    }
  }
};

inline bool SameSpec(const ModelSpec& a, const ModelSpec& b) {
  SpecDiff diff;
  diff.Spec(a, b);
  return diff.differences.empty();
}

inline void ExpectSameSpec(const ModelSpec& a, const ModelSpec& b) {
  SpecDiff diff;
  diff.Spec(a, b);
  std::string all;
  for (const std::string& d : diff.differences) all += "  " + d + "\n";
  EXPECT_TRUE(diff.differences.empty()) << "specs differ in:\n" << all;
}

inline void ExpectSameLoadFunction(const std::string& what, const LoadFunctionSpec& a,
                                   const LoadFunctionSpec& b) {
  SpecDiff diff;
  diff.LoadFunction(what, a, b);
  std::string all;
  for (const std::string& d : diff.differences) all += "  " + d + "\n";
  EXPECT_TRUE(diff.differences.empty()) << "functions differ in:\n" << all;
}

}  // namespace flexdyn::test
