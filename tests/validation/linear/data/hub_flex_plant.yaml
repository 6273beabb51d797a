# Plant of hub_flex_pd.yaml without its controller (keep the two identical above `controllers:`):
# a rigid hub (J = 20 kg m^2 about z) on a revolute hinge to inertial space with a flexible
# appendage (one mode, modal integrals, 0.5 Hz cantilever, 1 % damping) fixed 0.5 m out along x;
# a torque load "motor" at the hub, and a sensor "tip" at the appendage tip that turns with the
# mode (non-collocated). `flexdyn-cli linearize` of this file is ../../peer/hub_flex_plant.mat,
# the plant of the Octave margin reference (../../peer/model_partition_reference.m).
flexdyn_model: 1
name: hub_flex_plant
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
