# A three-axis-stabilized spacecraft in a 7000 km circular orbit (gravity gradient on): a rigid
# bus with four reaction wheels (three orthogonal plus one along the diagonal (1, 1, 1)/sqrt 3),
# two 4 m flexible solar arrays from FE beam data (4 clamped modes each, first 0.55 Hz, 0.5 %
# damping), and a PID attitude controller that slews the bus 10 deg about its z axis. The
# controller reads the star tracker's attitude quaternion (small-angle error 2 q - reference)
# through a rate-limited reference, and distributes the three-axis torque demand to the four
# wheels by the pseudo-inverse of their axis matrix (rows below); the wheels clip at 0.2 N m.
# Side files: flexdyn-cli make-beam --length 4 --mass-per-length 8 --EA 2e7 --EI-y 2000
#   --EI-z 8000 --GJ 500 --polar-inertia 0.5 --elements 10 --modes 4 --out-dir data/solar_array
# tests/validation/control/three_axis_slew_test.cc checks the slew, the pointing at the end and
# (without gravity gradient) the conservation of H with controller, wheels and flexible arrays.
flexdyn_model: 1
name: three_axis_slew
simulation:
  t_end: 400 s
  output_step: 0.5 s
  rtol: 1e-9
  atol: 1e-11
  method: adams
bodies:
  - name: bus
    mass: 1000 kg
    inertia: {xx: 900, yy: 800, zz: 700}     # about the mass centre, locked wheels included
  - name: array_p
    flexible:
      modes: 4
      finite_element:
        nodes: {file: data/solar_array/nodes.txt}
        mass_matrix: {file: data/solar_array/mass.txt}
        mode_shapes: {file: data/solar_array/modes.txt}
        dof_order: node
        beam_elements: {file: data/solar_array/elements.txt}
        root_node: 0
      stiffness: {matrix: {file: data/solar_array/stiffness.txt}}
      damping: {ratios: [0.005, 0.005, 0.005, 0.005]}
  - name: array_m
    flexible:
      modes: 4
      finite_element:
        nodes: {file: data/solar_array/nodes.txt}
        mass_matrix: {file: data/solar_array/mass.txt}
        mode_shapes: {file: data/solar_array/modes.txt}
        dof_order: node
        beam_elements: {file: data/solar_array/elements.txt}
        root_node: 0
      stiffness: {matrix: {file: data/solar_array/stiffness.txt}}
      damping: {ratios: [0.005, 0.005, 0.005, 0.005]}
hinges:
  - name: orbit
    p: {body: inertial}
    q: {body: bus}
    type: free
  - name: yoke_p
    p: {body: bus, position: [0, 1.0, 0], misalignment: {sequence: "123", angles: [0, 0, 90 deg]}}
    q: {body: array_p, fe_node: 0}
    type: fixed
  - name: yoke_m
    p: {body: bus, position: [0, -1.0, 0], misalignment: {sequence: "123", angles: [0, 0, -90 deg]}}
    q: {body: array_m, fe_node: 0}
    type: fixed
sensors:
  - {name: st, body: bus, position: [0.5, 0.2, 0.8]}
  - {name: rw_x, body: bus, position: [0.3, 0, 0], misalignment: {sequence: "123", angles: [0, 90 deg, 0]}}
  - {name: rw_y, body: bus, position: [0, 0.3, 0], misalignment: {sequence: "123", angles: [-90 deg, 0, 0]}}
  - {name: rw_z, body: bus, position: [0, 0, 0.3]}
  - {name: rw_s, body: bus, position: [-0.3, -0.3, -0.3], misalignment: {sequence: "123", angles: [-45 deg, 35.2643896828 deg, 0]}}
  - {name: tip_p, body: array_p, fe_node: 10}
wheels:
  - {name: rw1, sensor: rw_x, spin_axis: n, spin_inertia: 0.08, transverse_inertia: 0.045, initial_speed: 30 rad/s, max_torque: 0.2 N m, viscous_friction: 1e-5}
  - {name: rw2, sensor: rw_y, spin_axis: n, spin_inertia: 0.08, transverse_inertia: 0.045, initial_speed: 30 rad/s, max_torque: 0.2 N m, viscous_friction: 1e-5}
  - {name: rw3, sensor: rw_z, spin_axis: n, spin_inertia: 0.08, transverse_inertia: 0.045, initial_speed: 30 rad/s, max_torque: 0.2 N m, viscous_friction: 1e-5}
  - {name: rw4, sensor: rw_s, spin_axis: n, spin_inertia: 0.08, transverse_inertia: 0.045, initial_speed: 30 rad/s, max_torque: 0.2 N m, viscous_friction: 1e-5}
controllers:
  - name: acs
    blocks:
      - {name: target, type: constant, value: [0, 0, 0.17431148549531633]}   # 2 sin(5 deg): 10 deg about z
      - {name: ref, type: rate_limit, input: target, rising: 0.002, falling: 0.002, time_constant: 1 s}
      - {name: attitude, type: gain, gain: 2, input: [sensor.st.q_x, sensor.st.q_y, sensor.st.q_z]}
      - {name: error, type: sum, input: [attitude, ref], signs: "+-"}
      - name: pid
        type: pid
        input: error
        kp: 3.5                      # N m/rad: about 0.05 rad/s bandwidth on I = 700..1560 kg m^2
        ki: 0.02                     # N m/(rad s)
        kd: 100                      # N m s/rad
        derivative_time_constant: 0.5 s
        limits: [-0.3, 0.3]          # N m per axis
        anti_windup: clamp
      # Wheel torques = pinv([e_x e_y e_z s]) T, s = (1, 1, 1)/sqrt 3 (the body gets -T).
      - name: distribution
        type: gain
        input: pid
        gain: [[0.8333333333333334, -0.16666666666666666, -0.16666666666666666],
               [-0.16666666666666666, 0.8333333333333334, -0.16666666666666666],
               [-0.16666666666666666, -0.16666666666666666, 0.8333333333333334],
               [0.28867513459481287, 0.28867513459481287, 0.28867513459481287]]
    outputs:
      wheel.rw1.torque: "distribution[0]"
      wheel.rw2.torque: "distribution[1]"
      wheel.rw3.torque: "distribution[2]"
      wheel.rw4.torque: "distribution[3]"
environment:
  central_body:
    mu: 3.986004418e14
    orbit: {type: circular, radius: 7000 km, inclination: 45 deg}
