# A rigid, axisymmetric body spinning torque-free about its symmetry axis z at 2 rad/s while its
# reference point (the mass centre) drifts at (0.1, -0.2, 0.05) m/s, with a sensor at
# r = (0.5, 0.2, -0.3) m whose triad is misaligned by 30 deg about x. Closed form:
#   p_S(t) = p0 + v t + R_z(2 t) r,   v_S = v + (0, 0, 2) x R_z(2 t) r,
#   R_NS = R_z(2 t) R_x(30 deg),      w_S = R_x(30 deg)^T (0, 0, 2).
# A second, non-rotating body (target) drifts from (20, -5, 4) m at (-0.5, 0, 0) m/s; its sensor
# `beacon` is seen from the star tracker: line of sight u = R_NS^T (p_B - p_S) / |p_B - p_S|,
# range |p_B - p_S|, relative attitude R_SB' = R_NS^T, pointing error = angle(x_S, u).
# tests/validation/environment/sensor_outputs_test.cc compares the sensor columns with these.
flexdyn_model: 1
name: spinning_sensor_body
simulation:
  t_end: 10 s
  output_step: 0.05 s
  rtol: 1e-13             # the closed-form check is at 1e-9 over 20 rad of spin: the attitude
  atol: 1e-14             # phase error of the integration must stay below it
  method: adams
bodies:
  - name: rotor
    mass: 12 kg
    inertia: {xx: 3, yy: 3, zz: 5}
  - name: target
    mass: 1 kg
    inertia: {xx: 0.1, yy: 0.1, zz: 0.1}
hinges:
  - name: free
    p: {body: inertial, position: [1, 2, 3]}
    q: {body: rotor}
    type: free
    coordinates:
      theta3: {rate: 2}
      x: {rate: 0.1}
      y: {rate: -0.2}
      z: {rate: 0.05}
  - name: target_free
    p: {body: inertial, position: [20, -5, 4]}
    q: {body: target}
    type: free
    coordinates:
      x: {rate: -0.5}
sensors:
  - name: star_tracker
    body: rotor
    position: [0.5, 0.2, -0.3]
    misalignment: {sequence: "123", angles: [30 deg, 0, 0]}
  - name: beacon
    body: target
    relative_to: star_tracker
    boresight: [1, 0, 0]          # the star tracker's x axis
