# A prolate dual-spin spacecraft: a despun platform carrying a fast rotor (a momentum wheel of
# 900 N m s along z) and a spring-mass nutation damper on the platform, set off with a transverse
# rate of 0.05 rad/s (about 3 deg of nutation). The whole is prolate (I_z = 200 < I_t = 350 kg m^2):
# as a single spinner it would be unstable under energy loss (Kelvin/Thomson), but with the
# energy sink on the despun platform the nutation decays (Iorillo 1965, Likins 1967: dissipation
# on a body spinning at rate w_p adds stability when h_w/I_t exceeds ... for a despun platform,
# always). The damper (2 kg at z = 1 m, moving along x) is tuned to the platform-frame nutation
# frequency h/I_t = 2.57 rad/s with 20 % damping.
# tests/validation/wheels/rotating_components_test.cc checks H conservation, the monotonic energy
# decrease and the nutation decay.
flexdyn_model: 1
name: dual_spin_damper
simulation:
  t_end: 300 s
  output_step: 0.1 s
  rtol: 1e-10
  atol: 1e-12
  method: adams
bodies:
  - name: platform
    mass: 400 kg
    inertia: {xx: 350, yy: 350, zz: 200}   # incl. the locked rotor
  - name: damper
    mass: 2 kg
    inertia: {xx: 0.001, yy: 0.001, zz: 0.001}
hinges:
  - name: float
    p: {body: inertial}
    q: {body: platform}
    type: free
    coordinates:
      theta1: {rate: 0.05}
  - name: damper_track
    p: {body: platform, position: [0, 0, 1.0]}
    q: {body: damper}
    type: prismatic
    axis: 1
    coordinates:
      x:
        spring: {stiffness: 13.2 N/m, damping: 2.06 N s/m}
sensors:
  - {name: spin_bearing, body: platform, position: [0, 0, 0]}
wheels:
  - name: rotor
    sensor: spin_bearing
    spin_axis: n
    spin_inertia: 150 kg m^2
    transverse_inertia: 80 kg m^2
    initial_speed: 6 rad/s
    # free rotor, frictionless bearing: the damper is the only energy sink
