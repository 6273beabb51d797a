# The rigid rotor of rotor_pd.yaml (J = 4 kg m^2) under a lead compensator on the measured angle
# 2 q_z followed by a first-order actuator lag, so that the control output B is a controller
# state (both partition paths apply):
#   H(s) = -2 K (s + z) / ((s + p) (tau s + 1)),  K = 3 N m/rad, z = 0.5 1/s, p = 5 1/s, tau = 0.1 s.
# G = q_z/torque = 1/(2 J s^2). tests/validation/linear/model_partition_test.cc; the hand-written
# partition of its closed-loop linearization is rotor_lead_lag_partition.yaml.
flexdyn_model: 1
name: rotor_lead_lag
simulation: {t_end: 10 s, output_step: 0.1 s}
bodies:
  - {name: rotor, mass: 1 kg, inertia: {xx: 2, yy: 2, zz: 4}}
hinges:
  - {name: spin, p: {body: inertial}, q: {body: rotor}, type: revolute, axis: 3}
sensors:
  - {name: enc, body: rotor}
loads:
  - {name: motor, sensor: enc}
controllers:
  - name: acs
    blocks:
      - {name: lead, type: transfer_function, input: sensor.enc.q_z, numerator: [-6, -3], denominator: [1, 5]}
      - {name: act, type: transfer_function, input: lead, numerator: [1], denominator: [0.1, 1]}
    outputs:
      load.motor.torque_z: act
    roles:
      sensor_signals: [sensor.enc.q_z]
      control_outputs: [load.motor.torque_z]
      plant_inputs: [load.motor.torque_z]
      sensor_noise: [sensor.enc.q_z]
