// A rotor on a revolute hinge prescribed by a table (docs/model-format.md "Prescribed motion"):
// what happens after the last row (after_end), the prescribed value/rate/acceleration columns of
// the results, and the warning when the run outlasts a table that does not say.
// Reference: the natural cubic spline through (0, 0), (1, 0), (2, 1 rad) by hand: the inner
// second derivative m1 solves 2 (h0 + h1) m1 = 6 ((y2 - y1)/h1 - (y1 - y0)/h0), so m1 = 1.5;
// the end slope is (y2 - y1)/h + h m1 / 6 = 1.25 rad/s, the end acceleration 0. The rotor's
// angular momentum is I_zz theta_dot (I_zz = 2 kg m^2 about the hinge axis through its centre).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "test_paths.h"
#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

std::string RotorModel(const std::string& after_end) {
  return std::string(R"(flexdyn_model: 1
name: prescribed_table
simulation: {t_end: 3 s, output_step: 0.25 s, rtol: 1e-11, atol: 1e-13, method: adams}
bodies:
  - {name: rotor, mass: 1 kg, inertia: {xx: 1, yy: 1, zz: 2}}
hinges:
  - name: spin
    p: {body: inertial}
    q: {body: rotor}
    type: revolute
    axis: 3
    coordinates:
      theta3:
        mode: prescribed
        prescribed: {type: table, table: [[0 s, 0 rad], [1 s, 0 rad], [2 s, 1 rad]])") +
         (after_end.empty() ? "" : ", after_end: " + after_end) + "}\n";
}

double At(const io::ResultsTable& r, const std::string& column, double t) {
  const std::vector<double>& ts = r.column("t");
  for (size_t i = 0; i < ts.size(); ++i)
    if (std::abs(ts[i] - t) < 1e-12) return r.column(column)[i];
  ADD_FAILURE() << "no row at t = " << t;
  return NAN;
}

TEST(PrescribedTable, HoldRateContinuesAtTheSplineEndRate) {
  const io::ResultsTable r = SimulateText("prescribed_hold_rate", RotorModel("hold_rate"));
  ASSERT_TRUE(r.HasColumn("hinge.spin.theta3_ddot"));
  for (double t : {2.0, 2.5, 3.0}) {
    EXPECT_NEAR(At(r, "hinge.spin.theta3", t), 1.0 + 1.25 * (t - 2.0), 1e-12) << t;
    EXPECT_NEAR(At(r, "hinge.spin.theta3_dot", t), 1.25, 1e-12) << t;
    EXPECT_NEAR(At(r, "hinge.spin.theta3_ddot", t), 0.0, 1e-12) << t;
    EXPECT_NEAR(At(r, "H_z", t), 2.0 * 1.25, 1e-9) << t;  // the dynamics follow the columns
  }
  // Inside the table: on [1, 2] the spline's acceleration is m1 (2 - t) = 1.5 (2 - t).
  EXPECT_NEAR(At(r, "hinge.spin.theta3_ddot", 1.5), 0.75, 1e-12);
  EXPECT_NEAR(At(r, "H_z", 1.5), 2.0 * At(r, "hinge.spin.theta3_dot", 1.5), 1e-9);
}

TEST(PrescribedTable, HoldValueStopsAtTheLastValue) {
  const io::ResultsTable r = SimulateText("prescribed_hold_value", RotorModel("hold_value"));
  EXPECT_NEAR(At(r, "hinge.spin.theta3", 3.0), 1.0, 1e-12);
  EXPECT_NEAR(At(r, "hinge.spin.theta3_dot", 3.0), 0.0, 1e-12);
  EXPECT_NEAR(At(r, "H_z", 3.0), 0.0, 1e-9);
}

TEST(PrescribedTable, ErrorRefusesARunPastTheTable) {
  const std::string model = ScratchPath("prescribed_error.yaml");
  std::ofstream(model) << RotorModel("error");
  std::string output;
  EXPECT_NE(RunCli("simulate " + model + " --out " + ScratchPath("prescribed_error.csv"), &output), 0);
  EXPECT_NE(output.find("hinges[spin].coordinates.theta3.prescribed: the table ends at t = 2 s"),
            std::string::npos) << output;
  // A run that stays within the table is fine.
  EXPECT_EQ(RunCli("simulate " + model + " --t-end 2 --out " + ScratchPath("prescribed_error2.csv"),
                   &output), 0) << output;
}

TEST(PrescribedTable, UnspecifiedWarnsWhenTheRunOutlastsTheTable) {
  const std::string model = ScratchPath("prescribed_unspecified.yaml");
  std::ofstream(model) << RotorModel("");
  std::string output;
  EXPECT_EQ(RunCli("simulate " + model + " --out " + ScratchPath("prescribed_unspecified.csv"), &output), 0);
  EXPECT_NE(output.find("the table ends at t = 2 s, before the simulation's t_end = 3 s"),
            std::string::npos) << output;
  EXPECT_NE(output.find("after_end"), std::string::npos) << output;
}

}  // namespace
}  // namespace flexdyn::test
