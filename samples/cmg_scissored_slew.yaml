# A CMG-controlled spacecraft: a scissored pair of single-gimbal control moment gyros (50 N m s
# rotors along +x and -x of their gimbals, gimbals about the bus z axis turned by equal and
# opposite angles) slews the bus 5 deg about y. The pair's momentum 2 h sin(delta) stays along y,
# so the bus comes to rest at the end of the slew. An attitude loop commands the gimbal rate
# delta_dot = (kp e + kd w_y) / (2 h) (the pair's output torque is -2 h cos(delta) delta_dot along
# y); each gimbal is a commanded hinge coordinate on a first-order rate servo (time constant
# 20 ms, docs/model-format.md "Commanded coordinates"); its motor torque is lambda.axis<k>.theta3.
# tests/validation/control/cmg_slew_test.cc checks H, the slew and the scissor symmetry.
flexdyn_model: 1
name: cmg_scissored_slew
simulation:
  t_end: 120 s
  output_step: 0.25 s
  rtol: 1e-10
  atol: 1e-12
  method: adams
bodies:
  - name: bus
    mass: 1500 kg
    inertia: {xx: 1200, yy: 1000, zz: 900}
  - name: gimbal1
    mass: 20 kg
    inertia: {xx: 0.4, yy: 0.3, zz: 0.3}     # incl. the locked rotor
  - name: gimbal2
    mass: 20 kg
    inertia: {xx: 0.4, yy: 0.3, zz: 0.3}
hinges:
  - {name: float, p: {body: inertial}, q: {body: bus}, type: free}
  - name: axis1
    p: {body: bus, position: [0, 0.5, -0.6]}
    q: {body: gimbal1}
    type: revolute
    axis: 3
    coordinates:
      theta3: {mode: commanded, servo_time_constant: 20 ms, rate_limit: 1 rad/s}
  - name: axis2
    p: {body: bus, position: [0, -0.5, -0.6]}
    q: {body: gimbal2}
    type: revolute
    axis: 3
    coordinates:
      theta3: {mode: commanded, servo_time_constant: 20 ms, rate_limit: 1 rad/s}
sensors:
  - {name: st, body: bus, position: [0, 0, 0]}
  - {name: g1, body: gimbal1, position: [0, 0, 0]}
  - {name: g2, body: gimbal2, position: [0, 0, 0]}
wheels:
  - {name: rotor1, sensor: g1, spin_axis: l, spin_inertia: 0.05, transverse_inertia: 0.03, constant_speed: true, initial_speed: 1000 rad/s}
  - {name: rotor2, sensor: g2, spin_axis: l, spin_inertia: 0.05, transverse_inertia: 0.03, constant_speed: true, initial_speed: -1000 rad/s}
controllers:
  - name: acs
    blocks:
      - {name: target, type: constant, value: 0.0872335852}       # 2 sin(2.5 deg): 5 deg about y
      - {name: ref, type: rate_limit, input: target, rising: 0.003, falling: 0.003, time_constant: 1 s}
      - {name: error, type: sum, input: [sensor.st.q_y, sensor.st.q_y, ref], signs: "++-"}
      # delta_dot command = (kp e + kd w_y) / (2 h), kp = 10 N m/rad, kd = 160 N m s/rad, h = 50 N m s
      - {name: rate_cmd, type: gain, gain: [[0.1, 1.6]], input: [error, sensor.st.w_y]}
      - {name: rate_cmd2, type: gain, gain: -1, input: rate_cmd}              # gimbal 2 opposite
    outputs:
      hinge.axis1.theta3.rate: rate_cmd
      hinge.axis2.theta3.rate: rate_cmd2
