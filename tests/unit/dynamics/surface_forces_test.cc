// Tests of core/dynamics/surface_forces.cc. References: the exponential density and the
// generalized force [r x F; F] of a plate off the reference point, worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/dynamics/eclipse.h"
#include "core/dynamics/state_derivative.h"
#include "core/dynamics/surface_forces.h"
#include "core/io/model_file.h"
#include "core/model/model.h"
#include "unit/compile_text.h"

namespace flexdyn::dynamics {
namespace {

std::shared_ptr<const Model> CompileText(const std::string& text) {
  Diagnostics diags;
  std::shared_ptr<const Model> model = test::CompileModelText(text, &diags, "surfaces.yaml");
  EXPECT_TRUE(model) << diags.FormatAll();
  return model;
}

// {G} of the plate's body after one state-derivative evaluation at time t from the initial state.
Eigen::VectorXd BodyForceAt(const Model& model, double t) {
  Workspace ws(model);
  Eigen::VectorXd ydot;
  EXPECT_TRUE(CalcStateDerivative(model, t, model.initial_state(), &ws, &ydot).ok);
  return ws.bodies[0].G;
}

const char* kBody = R"(flexdyn_model: 1
name: s
bodies:
  - {name: b, mass: 10, inertia: {xx: 1, yy: 1, zz: 1}}
hinges:
  - {name: h, p: {body: inertial}, q: {body: b}, type: free}
sensors:
  - {name: cp, body: b, position: [0, 2, 0], misalignment: {sequence: "123", angles: [0, 90 deg, 0]}}
surfaces:
  - {name: p, sensor: cp, normal: n, area: 3, specular: 0.5, diffuse: 0}
)";

TEST(SurfaceForces, PlateOffTheReferencePointPushesAndTurns) {
  // Sun along +x on the +x-facing plate at r = (0, 2, 0): F = -P A (1 + rho_s) x
  // = -0.01 * 3 * 1.5 x = -0.045 x, torque r x F = +0.09 z. At rest: {G} = [r x F; F].
  const auto model = CompileText(std::string(kBody) + R"(environment:
  solar_pressure: {sun_direction: [2, 0, 0], pressure: 0.01}
)");
  ASSERT_TRUE(model);
  const Eigen::VectorXd G = BodyForceAt(*model, 0.0);
  EXPECT_NEAR(G(2), 0.09, 1e-15);
  EXPECT_NEAR(G(3), -0.045, 1e-15);
  EXPECT_NEAR(G.head<2>().norm() + G.tail<2>().norm(), 0.0, 1e-15);
}

TEST(SurfaceForces, SolarPressureScaledBySunlitFraction) {
  // The plate of PlateOffTheReferencePointPushesAndTurns on a circular equatorial orbit with the
  // sun along +x: at t = 0 the origin is sunward (full force 0.09, -0.045), half an orbit later
  // in the umbra (no force), and in the penumbra the force is the sunlit fraction of the full one.
  const std::string orbit = R"(environment:
  central_body: {orbit: {type: circular, radius: 7000 km}}
  solar_pressure: {sun_direction: [2, 0, 0], pressure: 0.01}
)";
  const auto model = CompileText(std::string(kBody) + orbit);
  ASSERT_TRUE(model);
  const Environment& env = model->environment();
  EXPECT_EQ(env.shadow, Environment::Shadow::kConical);  // the default with a central body
  const double n = env.mean_motion;
  const double b = std::asin(env.body_radius / 7.0e6);
  const double t_half = (M_PI - b) / n;  // the sun's centre on the Earth's limb
  for (double t : {0.0, M_PI / n, t_half}) {
    const Eigen::VectorXd G = BodyForceAt(*model, t);
    // At the plate's point (0, 2, 0) of N: the fraction changes by ~1e-4 per metre there.
    const double nu = CalcSunlitFractionAt(env, t, Eigen::Vector3d(0, 2, 0));
    if (t == 0.0) {
      EXPECT_EQ(nu, 1.0);
    } else if (t == M_PI / n) {
      EXPECT_EQ(nu, 0.0);
    } else {
      EXPECT_NEAR(nu, 0.5, 0.05);
    }
    EXPECT_NEAR(G(2), 0.09 * nu, 1e-15) << "t = " << t;
    EXPECT_NEAR(G(3), -0.045 * nu, 1e-15) << "t = " << t;
  }
}

TEST(SurfaceForces, DragOnPlateOffTheReferencePoint) {
  // The body moves at v = 5 m/s along +x through gas of density 0.01 (no orbit): the +x-facing
  // plate at r = (0, 2, 0) feels F = -rho C_D A v^2 / 2 x = -0.01 * 2.2 * 3 * 25 / 2 x = -0.825 x
  // and the torque r x F = +1.65 z. At zero rate: {G} = [r x F; F].
  std::string text = std::string(kBody) + "environment:\n  atmosphere: {density: 0.01}\n";
  text.replace(text.find("type: free}"), 11, "type: free, coordinates: {x: {rate: 5}}}");
  const auto model = CompileText(text);
  ASSERT_TRUE(model);
  const Eigen::VectorXd G = BodyForceAt(*model, 0.0);
  EXPECT_NEAR(G(2), 1.65, 1e-13);
  EXPECT_NEAR(G(3), -0.825, 1e-13);
  EXPECT_NEAR(G.head<2>().norm() + G.tail<2>().norm(), 0.0, 1e-15);
}

TEST(SurfaceForces, ExponentialAtmosphereOnTheReferenceOrbit) {
  const auto model = CompileText(std::string(kBody) + R"(environment:
  central_body: {radius: 6378137 m, orbit: {type: circular, radius: 7000 km}}
  atmosphere: {density: 1e-12 kg/m^3, reference_altitude: 500 km, scale_height: 60 km}
)");
  ASSERT_TRUE(model);
  const double h = 7000e3 - 6378137.0;
  EXPECT_NEAR(CalcAtmosphereDensity(*model, 123.0, Eigen::Vector3d::Zero()),
              1e-12 * std::exp(-(h - 500e3) / 60e3), 1e-25);
  // 10 km higher (radially at t = 0: the orbit starts on +x of N) is exp(-1/6) thinner.
  EXPECT_NEAR(CalcAtmosphereDensity(*model, 0.0, Eigen::Vector3d(10e3, 0, 0)) /
                  CalcAtmosphereDensity(*model, 0.0, Eigen::Vector3d::Zero()),
              std::exp(-10.0 / 60.0), 1e-12);
}

TEST(SurfaceForces, RoundTripAndDiagnostics) {
  Diagnostics diags;
  const ModelSpec spec = io::ReadModelText(std::string(kBody) + R"(environment:
  solar_pressure: {sun_direction: [1, 0, 0]}
  atmosphere: {density: 1e-11, scale_height: 50 km}
)", "s.yaml", &diags);
  ASSERT_FALSE(diags.has_errors()) << diags.FormatAll();
  const ModelSpec back = io::ReadModelText(io::FormatModelText(spec), "back.yaml", &diags);
  ASSERT_FALSE(diags.has_errors()) << diags.FormatAll();
  ASSERT_EQ(back.surfaces.size(), 1u);
  EXPECT_EQ(back.surfaces[0].area, 3.0);
  EXPECT_EQ(back.surfaces[0].specular, 0.5);
  EXPECT_EQ(back.environment.solar_pressure->pressure, 4.56e-6);
  EXPECT_EQ(back.environment.atmosphere->scale_height, 50e3);

  Diagnostics bad;
  io::ReadModelText(std::string(kBody).replace(std::string(kBody).find("sensor: cp"), 10, "sensor: cq") +
                        "environment:\n  atmosphere: {densty: 1}\n", "bad.yaml", &bad);
  const std::string all = bad.FormatAll();
  EXPECT_NE(all.find("bad.yaml:10:"), std::string::npos) << all;  // the surface's line
  EXPECT_NE(all.find("unknown sensor 'cq'"), std::string::npos) << all;
  EXPECT_NE(all.find("unknown key 'densty'"), std::string::npos) << all;
}

}  // namespace
}  // namespace flexdyn::dynamics
