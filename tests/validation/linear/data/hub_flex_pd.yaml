# hub_flex_plant.yaml (rigid hub + one-mode flexible appendage, torque at the hub) under a PD law
# on the appendage-tip sensor (non-collocated) with a lead-lag roll-off (direct feedthrough 0.1):
#   torque_z = -(0.2 q_z + 1.5 w_z) (0.1 s + 1)/(s + 1)
# (gain-stabilized: the mode at 3.9 rad/s is above the roll-off). Type III (B/R_T, the loop L = -HG) margins from the model's roles are
# compared with Octave's `margin` on the plant matrices of hub_flex_plant.yaml and this H written
# by hand (tests/validation/peer/model_partition_reference.m, tests/validation/linear/
# model_partition_test.cc). Keep the part above `controllers:` identical to hub_flex_plant.yaml.
flexdyn_model: 1
name: hub_flex_pd
simulation: {t_end: 10 s, output_step: 0.1 s}
bodies:
  - {name: hub, mass: 50 kg, inertia: {xx: 20, yy: 20, zz: 20}}
  - name: boom
    mass: 10 kg
    center_of_mass: [1, 0, 0]
    inertia: {xx: 0.1, yy: 13.3, zz: 13.3}
    flexible:
      modes: 1
      modal_integrals:
        a: [[0], [2.0], [0]]
        d0: [[0], [0], [3.0]]
        e: [[1]]
      stiffness: {frequencies_hz: [0.5]}
      damping: {ratios: [0.01]}
hinges:
  - {name: spin, p: {body: inertial}, q: {body: hub}, type: revolute, axis: 3}
  - {name: root, p: {body: hub, position: [0.5, 0, 0]}, q: {body: boom}, type: fixed}
sensors:
  - {name: hub_s, body: hub}
  - {name: tip, body: boom, position: [2, 0, 0], modal_translation: [[0], [1.5], [0]], modal_rotation: [[0], [0], [1.2]]}
loads:
  - {name: motor, sensor: hub_s}
controllers:
  - name: pd
    blocks:
      - {name: law, type: gain, gain: [[-0.2, -1.5]], input: [sensor.tip.q_z, sensor.tip.w_z]}
      - {name: rolloff, type: transfer_function, input: law, numerator: [0.1, 1], denominator: [1, 1]}
    outputs:
      load.motor.torque_z: rolloff
    roles:
      sensor_signals: [sensor.tip.q_z, sensor.tip.w_z]
      control_outputs: [load.motor.torque_z]
      plant_inputs: [load.motor.torque_z]
