// Tests of core/dynamics/thermal_deformation.cc and its compile checks. References: the
// sun-angle law xi_sun max(0, n . s) evaluated by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/dynamics/state_derivative.h"
#include "core/dynamics/thermal_deformation.h"
#include "core/io/model_file.h"
#include "core/model/model.h"
#include "unit/compile_text.h"

namespace flexdyn::dynamics {
namespace {

std::string Text(const std::string& thermal, const std::string& sun) {
  return R"(flexdyn_model: 1
name: th
bodies:
  - {name: hub, mass: 10, inertia: {xx: 1, yy: 1, zz: 1}}
  - name: panel
    mass: 5
    inertia: {xx: 1, yy: 1, zz: 1}
    flexible:
      modes: 2
      modal_integrals:
        a: [[0.1, 0], [0, 0.2], [0, 0]]
        d0: [[0, 0], [0, 0], [0.1, 0.1]]
      stiffness: {frequencies_hz: [1, 2]}
hinges:
  - {name: h1, p: {body: inertial}, q: {body: hub}, type: fixed}
  - {name: h2, p: {body: hub, position: [1, 0, 0]}, q: {body: panel}, type: fixed}
sensors:
  - {name: face, body: panel, position: [0, 0, 0], misalignment: {sequence: "123", angles: [0, 90 deg, 0]}}
thermal:
)" + thermal + "environment:\n" + sun;
}

TEST(ThermalDeformation, SunAngleLawAndModalForce) {
  // The face's n axis is +x of the panel; sun at 60 deg from it, then behind it.
  const std::string th = "  - {body: panel, sensor: face, normal: n, xi_sun: [0.02, -0.01]}\n";
  Diagnostics diags;
  const auto model = test::CompileModelText(Text(th, "  solar_pressure: {sun_direction: [0.5, 0.8660254037844386, 0], pressure: 0}\n"), &diags);
  ASSERT_TRUE(model) << diags.FormatAll();
  Workspace ws(*model);
  Eigen::VectorXd ydot;
  ASSERT_TRUE(CalcStateDerivative(*model, 0.0, model->initial_state(), &ws, &ydot).ok);
  const Eigen::VectorXd xi_th = CalcThermalDeformation(*model, 0.0, 0, ws);
  EXPECT_NEAR(xi_th(0), 0.01, 1e-15);
  EXPECT_NEAR(xi_th(1), -0.005, 1e-15);
  // At xi = 0 the modal force is [k] xi_th: (2 pi)^2 * 0.01 and (4 pi)^2 * -0.005.
  EXPECT_NEAR(ws.bodies[1].G(6), std::pow(2.0 * M_PI, 2) * 0.01, 1e-12);
  EXPECT_NEAR(ws.bodies[1].G(7), -std::pow(4.0 * M_PI, 2) * 0.005, 1e-12);

  Diagnostics dark_diags;
  const auto dark = test::CompileModelText(Text(th, "  solar_pressure: {sun_direction: [-1, 0, 0], pressure: 0}\n"), &dark_diags);
  ASSERT_TRUE(dark);
  Workspace dark_ws(*dark);
  ASSERT_TRUE(CalcStateDerivative(*dark, 0.0, dark->initial_state(), &dark_ws, &ydot).ok);
  EXPECT_EQ(CalcThermalDeformation(*dark, 0.0, 0, dark_ws).norm(), 0.0);

  // On a circular equatorial orbit (origin sunward at t = 0) the face keeps its sun angle but
  // half an orbit later the panel is in the Earth's umbra: no thermal deformation.
  Diagnostics orbit_diags;
  const auto orbit = test::CompileModelText(
      Text(th, "  central_body: {orbit: {type: circular, radius: 7000 km}}\n"
               "  solar_pressure: {sun_direction: [0.5, 0.8660254037844386, 0], pressure: 0}\n"),
      &orbit_diags);
  ASSERT_TRUE(orbit) << orbit_diags.FormatAll();
  const double half_orbit = M_PI / orbit->environment().mean_motion;
  // The shadow axis is along -s: with s at 60 deg from x the umbra is crossed at u = 240 deg.
  const double t_umbra = half_orbit * 240.0 / 180.0;
  for (double t : {0.0, t_umbra}) {
    Workspace orbit_ws(*orbit);
    ASSERT_TRUE(CalcStateDerivative(*orbit, t, orbit->initial_state(), &orbit_ws, &ydot).ok);
    EXPECT_NEAR(CalcThermalDeformation(*orbit, t, 0, orbit_ws)(0), t == 0.0 ? 0.01 : 0.0, 1e-15);
  }
}

TEST(ThermalDeformation, CompileChecks) {
  Diagnostics diags;
  test::CompileModelText(Text("  - {body: hub, sensor: face, xi_sun: [1]}\n  - {body: panel, sensor: face, xi_sun: [1]}\n",
             "  uniform_gravity: [0, 0, -9.81]\n"), &diags);
  const std::string all = diags.FormatAll();
  EXPECT_NE(all.find("thermal[0].body: 'hub' is not a flexible body"), std::string::npos) << all;
  EXPECT_NE(all.find("thermal[1].xi_sun: must have 2 entries"), std::string::npos) << all;
}

// User-code thermal models: `model: command` makes the commands thermal.<body>.xi1..N, which a
// controller writes; a command source with sun-law keys, a second one on the same body and one
// that nothing drives are diagnosed; the law survives a write/read round trip.
TEST(ThermalDeformation, CommandedThermalModel) {
  const std::string commanded = "  - {body: panel, model: command}\n";
  Diagnostics diags;
  const auto model = test::CompileModelText(Text(commanded, "  uniform_gravity: [0, 0, 0]\n"), &diags);
  ASSERT_TRUE(model) << diags.FormatAll();
  ASSERT_EQ(model->thermal().size(), 1u);
  const ThermalDeformation& th = model->thermal()[0];
  EXPECT_TRUE(th.commanded);
  const std::vector<std::string>& names = model->control_command_names();
  ASSERT_GE(th.command_index, 0);
  EXPECT_EQ(names[th.command_index], "thermal.panel.xi1");
  EXPECT_EQ(names[th.command_index + 1], "thermal.panel.xi2");
  EXPECT_NE(diags.FormatAll().find("no controller drives thermal.panel.xi1"), std::string::npos)
      << diags.FormatAll();
  // Commands given as linearization-style inputs act like a controller's: [k] xi_th on G.
  Workspace ws(*model);
  ws.command_inputs = Eigen::VectorXd::Zero(static_cast<int>(names.size()));
  ws.command_inputs(th.command_index) = 0.01;
  Eigen::VectorXd ydot;
  ASSERT_TRUE(CalcStateDerivative(*model, 0.0, model->initial_state(), &ws, &ydot).ok);
  EXPECT_NEAR(ws.bodies[1].G(6), std::pow(2.0 * M_PI, 2) * 0.01, 1e-12);
  EXPECT_NEAR(ws.bodies[1].G(7), 0.0, 1e-15);

  Diagnostics bad_key, twice;
  test::CompileModelText(Text("  - {body: panel, model: command, sensor: face}\n",
                              "  uniform_gravity: [0, 0, 0]\n"),
                         &bad_key);
  EXPECT_NE(bad_key.FormatAll().find("sensor belongs to 'model: sun_angle'"), std::string::npos)
      << bad_key.FormatAll();
  test::CompileModelText(Text(commanded + commanded, "  uniform_gravity: [0, 0, 0]\n"), &twice);
  EXPECT_NE(twice.FormatAll().find("a second commanded thermal model on 'panel'"), std::string::npos)
      << twice.FormatAll();

  Diagnostics read_diags;
  const ModelSpec spec = io::ReadModelText(Text(commanded, "  uniform_gravity: [0, 0, 0]\n"),
                                           "t.yaml", &read_diags);
  const ModelSpec back = io::ReadModelText(io::FormatModelText(spec), "t.yaml", &read_diags);
  ASSERT_FALSE(read_diags.has_errors()) << read_diags.FormatAll();
  ASSERT_EQ(back.thermal.size(), 1u);
  EXPECT_EQ(back.thermal[0].law, ThermalSpec::Law::kCommand);
  EXPECT_EQ(back.thermal[0].body, "panel");
}

}  // namespace
}  // namespace flexdyn::dynamics
