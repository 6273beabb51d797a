# A rigid gravity-gradient satellite on an elliptic reference orbit (a = 7000 km, e = 0.01, polar):
# the orbital rate varies around the orbit, so pitch is forced once per orbit even when the body
# starts on the LVLH axes. To first order in e (Hughes, Spacecraft Attitude Dynamics, ch. 9;
# Modi & Brereton 1969) the pitch theta about the LVLH y axis obeys
#   theta'' + 3 K n^2 theta = nu'' = -2 e n^2 sin(n t),   K = (Ix - Iz) / Iy = 0.5,
# whose periodic solution is theta = -A sin(n t), A = 2 e / (3 K - 1) = 0.04 rad. The body starts
# at theta = 0 with theta' = -A n, i.e. an inertial pitch rate -(A n + nu'_periapsis):
#   n = sqrt(mu / a^3) = 1.078007612872506e-3 rad/s, nu'_p = n (1 + e)^2 / (1 - e^2)^1.5.
# With inclination 90 deg and the periapsis at the ascending node, the LVLH triad at t = 0 is
# R_NL = R_y(-90 deg) (as in gravity_gradient_satellite.yaml).
# tests/validation/environment/keplerian_orbit_test.cc checks the forced pitch against -A sin(n t)
# and the whole attitude history against the same ellipse integrated through hinge 1's translation
# about a circular reference orbit.
flexdyn_model: 1
name: elliptic_orbit_pitch
simulation:
  t_end: 11657 s          # two orbits of 5828.5 s
  output_step: 5 s
  rtol: 1e-11
  atol: 1e-13
  method: adams
bodies:
  - name: bus
    mass: 500 kg
    center_of_mass: [0, 0, 0]
    inertia: {xx: 1000, yy: 1200, zz: 400}
hinges:
  - name: orbit
    p: {body: inertial}
    q: {body: bus}
    type: free
    coordinates:
      theta2: {initial: -1.5707963267948966, rate: -0.00114296084236235}
sensors:
  - name: attitude
    body: bus
    position: [0, 0, 0]
environment:
  central_body:
    mu: 3.986004418e14
    orbit: {type: keplerian, semi_major_axis: 7000 km, eccentricity: 0.01, inclination: 90 deg,
            raan: 0 deg, arg_periapsis: 0 deg, true_anomaly: 0 deg}
