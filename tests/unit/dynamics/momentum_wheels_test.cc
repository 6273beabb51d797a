// Tests of core/dynamics/momentum_wheels.cc, core/model/compile_wheels.cc and the `wheels:`
// section of core/io/model_file_environment.cc. References: the SI values and the mass-matrix
// change J_s c c^T are worked out by hand from the text below; the expected diagnostics (line,
// field) are read off the text.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/dynamics/momentum_wheels.h"
#include "core/dynamics/workspace.h"
#include "core/io/model_file.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {
namespace {

const char* kModel = R"(flexdyn_model: 1
name: wheels
bodies:
  - {name: bus, mass: 100, inertia: {xx: 10, yy: 12, zz: 8}}
hinges:
  - {name: h1, p: {body: inertial}, q: {body: bus}, type: free}
sensors:
  - {name: mount, body: bus, position: [1, 0, 0], misalignment: {sequence: "123", angles: [0, 90 deg, 0]}}
wheels:
  - name: rw
    sensor: mount
    spin_axis: n
    spin_inertia: 0.5 kg m^2
    transverse_inertia: 0.3 kg m^2
    mass: 4 kg
    inertia_in_body: false
    initial_speed: 1200 rpm
    torque: {type: step, time: 1 s, after: 20 mN m}
    max_torque: 0.1 N m
    viscous_friction: 1e-4 N m s/rad
  - {name: gyro, sensor: mount, spin_axis: l, spin_inertia: 0.1, constant_speed: true, initial_speed: 50}
)";

TEST(MomentumWheels, ReadsCompilesAndRoundTrips) {
  Diagnostics diags;
  const ModelSpec spec = io::ReadModelText(kModel, "wheels.yaml", &diags);
  ASSERT_FALSE(diags.has_errors()) << diags.FormatAll();
  ASSERT_EQ(spec.wheels.size(), 2u);
  EXPECT_EQ(spec.wheels[0].spin_axis, 2);
  EXPECT_NEAR(spec.wheels[0].initial_speed, 1200.0 * 2.0 * M_PI / 60.0, 1e-12);
  EXPECT_FALSE(spec.wheels[0].inertia_in_body);
  EXPECT_NEAR(spec.wheels[0].torque.after, 0.02, 1e-15);
  EXPECT_TRUE(spec.wheels[1].constant_speed);
  EXPECT_EQ(spec.wheels[1].spin_axis, 0);

  const ModelSpec back = io::ReadModelText(io::FormatModelText(spec), "back.yaml", &diags);
  ASSERT_FALSE(diags.has_errors()) << diags.FormatAll();
  ASSERT_EQ(back.wheels.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.wheels[i].name, spec.wheels[i].name);
    EXPECT_EQ(back.wheels[i].spin_inertia, spec.wheels[i].spin_inertia);
    EXPECT_EQ(back.wheels[i].initial_speed, spec.wheels[i].initial_speed);
    EXPECT_EQ(back.wheels[i].inertia_in_body, spec.wheels[i].inertia_in_body);
    EXPECT_EQ(back.wheels[i].max_torque, spec.wheels[i].max_torque);
    EXPECT_EQ(back.wheels[i].viscous_friction, spec.wheels[i].viscous_friction);
    EXPECT_EQ(back.wheels[i].torque.after, spec.wheels[i].torque.after);
  }

  const std::shared_ptr<const Model> model = Compile(spec, CompileOptions{}, &diags);
  ASSERT_TRUE(model) << diags.FormatAll();
  // States: 7 + 6 of the free hinge, then angle and speed of rw, angle of gyro.
  ASSERT_EQ(model->num_aux_states(), 3);
  const std::vector<std::string> names = model->state_names();
  EXPECT_EQ(names[13], "wheel.rw.angle");
  EXPECT_EQ(names[14], "wheel.rw.speed");
  EXPECT_EQ(names[15], "wheel.gyro.angle");
  EXPECT_NEAR(model->initial_state()(14), 40.0 * M_PI, 1e-12);

  // inertia_in_body: false adds 4 kg at (1, 0, 0) and J_w = diag(0.5, 0.3, 0.3) in B (spin axis
  // n of a triad turned 90 deg about y = +x of B): m0 rotational block diag(10.5, 12.3 + 4, 8.3 + 4).
  Workspace ws(*model);
  const Eigen::MatrixXd& m = ws.bodies[0].m;
  EXPECT_NEAR(m(0, 0), 10.5, 1e-12);
  EXPECT_NEAR(m(1, 1), 16.3, 1e-12);
  EXPECT_NEAR(m(2, 2), 12.3, 1e-12);
  EXPECT_NEAR(m(3, 3), 104.0, 1e-12);
  // [m_eom] = [m] - J_s c c^T with c = [a_B; 0] = e_x for the variable-speed wheel only.
  Eigen::MatrixXd expected = m;
  expected(0, 0) -= 0.5;
  EXPECT_LT((ws.bodies[0].m_eom - expected).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(MomentumWheels, DiagnosticsNameLineAndField) {
  const std::string text = std::string(kModel).substr(0, std::string(kModel).find("wheels:")) +
                           R"(wheels:
  - name: rw
    sensor: mountt
    spin_axis: z
    spin_inertia: 2 kg
  - {name: rw, sensor: mount, spin_inertia: 0.1, inertia_in_body: false}
)";
  Diagnostics diags;
  io::ReadModelText(text, "bad.yaml", &diags);
  const int first = 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find("wheels:"), '\n'));
  struct Expected { int line; std::string field, message; };
  const Expected expected[] = {
      {first + 2, "wheels[rw].sensor", "unknown sensor 'mountt'"},
      {first + 3, "wheels[rw].spin_axis", "unknown value 'z'"},
      {first + 4, "wheels[rw].spin_inertia", "mass"},
      {first + 5, "wheels[rw].name", "duplicate wheel name"},
      {first + 5, "wheels[rw]", "needs transverse_inertia"},
  };
  for (const Expected& e : expected) {
    bool found = false;
    for (const Diagnostic& d : diags.items())
      found = found || (d.severity == Severity::kError && d.loc.line == e.line &&
                        d.field == e.field && d.message.find(e.message) != std::string::npos);
    EXPECT_TRUE(found) << "line " << e.line << " " << e.field << ": " << e.message << "\n"
                       << diags.FormatAll();
  }
}

}  // namespace
}  // namespace flexdyn::dynamics
