# The rigid rotor of rotor_pd.yaml (J = 4 kg m^2) with its PD law split over two controllers and
# two torque loads: "angle" drives motor_a with -2 kp q_z, "rate" drives motor_b with -kd w_z
# (kp = 2, kd = 3). The partition takes both controllers' roles together: X_ss = [q_z, w_z],
# B = [motor_a.torque_z, motor_b.torque_z] (tests/validation/linear/model_partition_test.cc,
# Types III and VII in closed form).
flexdyn_model: 1
name: rotor_two_controllers
simulation: {t_end: 10 s, output_step: 0.1 s}
bodies:
  - {name: rotor, mass: 1 kg, inertia: {xx: 2, yy: 2, zz: 4}}
hinges:
  - {name: spin, p: {body: inertial}, q: {body: rotor}, type: revolute, axis: 3}
sensors:
  - {name: enc, body: rotor}
loads:
  - {name: motor_a, sensor: enc}
  - {name: motor_b, sensor: enc}
controllers:
  - name: angle
    blocks:
      - {name: p, type: gain, gain: -4, input: sensor.enc.q_z}
    outputs:
      load.motor_a.torque_z: p
    roles:
      sensor_signals: [sensor.enc.q_z]
      control_outputs: [load.motor_a.torque_z]
  - name: rate
    blocks:
      - {name: d, type: gain, gain: -3, input: sensor.enc.w_z}
    outputs:
      load.motor_b.torque_z: d
    roles:
      sensor_signals: [sensor.enc.w_z]
      control_outputs: [load.motor_b.torque_z]
