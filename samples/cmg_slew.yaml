# A spacecraft slewing about its y axis with a single-gimbal control moment gyro: a 50 N m s
# constant-speed rotor (spin axis along the gimbal's x) on a gimbal that turns about the bus z
# axis by a prescribed rest-to-rest profile (0 -> 30 deg in 20 s, cubic). The gimbal motion turns the rotor
# momentum, and the bus takes up the change: with H = 50 e_x N m s constant and the rotor at
# gimbal angle delta, the bus carries H - h(delta), mostly a rotation about -y... here about the
# bus y and z axes. Torque amplification: the gimbal torque is small, the output torque h delta_dot.
# tests/validation/wheels/rotating_components_test.cc checks H and the bus rate against momentum
# bookkeeping.
flexdyn_model: 1
name: cmg_slew
simulation:
  t_end: 20 s      # the cubic profile holds on [0, T]
  output_step: 0.1 s
  rtol: 1e-11
  atol: 1e-13
  method: adams
bodies:
  - name: bus
    mass: 1500 kg
    inertia: {xx: 1200, yy: 1000, zz: 900}
  - name: gimbal
    mass: 20 kg
    inertia: {xx: 0.4, yy: 0.3, zz: 0.3}   # incl. the locked rotor
hinges:
  - name: float
    p: {body: inertial}
    q: {body: bus}
    type: free
  - name: gimbal_axis
    p: {body: bus, position: [0, 0, -0.6]}
    q: {body: gimbal}
    type: revolute
    axis: 3
    coordinates:
      # rest to rest: delta = 30 deg (3 s^2/T^2 - 2 s^3/T^3), T = 20 s
      theta3: {prescribed: {type: polynomial, coefficients: [0, 0, 0.003926990816987 rad/s^2, -0.000130899693900 rad/s^3]}}
sensors:
  - {name: star_tracker, body: bus, position: [0, 0, 0]}
  - {name: rotor_bearing, body: gimbal, position: [0, 0, 0]}
wheels:
  - name: rotor
    sensor: rotor_bearing
    spin_axis: l
    spin_inertia: 0.05 kg m^2
    transverse_inertia: 0.03 kg m^2
    initial_speed: 1000 rad/s
    constant_speed: true
