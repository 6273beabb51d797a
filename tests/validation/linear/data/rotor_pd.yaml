# A rigid rotor (J = 4 kg m^2 about the hinge axis) on a revolute hinge to inertial space, driven
# by a torque load at its sensor, under a PD law on the sensor's quaternion and rate:
#   torque_z = -(2 kp q_z + kd w_z),  q_z = sin(theta/2) ~ theta/2,  kp = 2 N m/rad, kd = 3 N m s/rad.
# The gain block has direct feedthrough (B is not a state). Closed forms (tests/validation/linear/
# model_partition_test.cc): G = [q_z; w_z]/torque = [1/(2 J s^2); 1/(J s)], H = [-2 kp, -kd].
flexdyn_model: 1
name: rotor_pd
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
  - name: pd
    blocks:
      - {name: law, type: gain, gain: [[-4, -3]], input: [sensor.enc.q_z, sensor.enc.w_z]}
    outputs:
      load.motor.torque_z: law
    roles:
      sensor_signals: [sensor.enc.q_z, sensor.enc.w_z]
      control_outputs: [load.motor.torque_z]
      plant_inputs: [load.motor.torque_z]
      sensor_noise: [sensor.enc.q_z]
