# A rigid bus with a 1.5 m antenna dish on a two-axis gimbal that slews by prescribed motion: the
# azimuth follows a smooth spin-up to 2 deg/s and the elevation a sinusoidal nod. The gimbal
# torques are internal, so the bus attitude is disturbed while the total angular momentum stays
# zero (a rotating-component disturbance, CR-144020 sections I.B and II.A prescribed hinges).
# tests/validation/wheels/rotating_components_test.cc checks H and the bus reaction.
flexdyn_model: 1
name: gimballed_antenna
simulation:
  t_end: 60 s
  output_step: 0.1 s
  rtol: 1e-10
  atol: 1e-12
  method: adams
bodies:
  - name: bus
    mass: 1200 kg
    inertia: {xx: 900, yy: 800, zz: 700}
  - name: yoke
    mass: 6 kg
    center_of_mass: [0, 0, 0.15]
    inertia: {xx: 0.3, yy: 0.3, zz: 0.1}
  - name: dish
    mass: 25 kg
    center_of_mass: [0, 0, 0.6]
    inertia: {xx: 17, yy: 17, zz: 7}   # about the hinge point: 8, 8, 7 about the mass centre
hinges:
  - name: float
    p: {body: inertial}
    q: {body: bus}
    type: free
  - name: azimuth
    p: {body: bus, position: [0.8, 0, 1.1]}
    q: {body: yoke}
    type: revolute
    axis: 3
    coordinates:
      theta3: {prescribed: {type: spin_up, final_rate: 2 deg/s, duration: 20 s}}
  - name: elevation
    p: {body: yoke, position: [0, 0, 0.3]}
    q: {body: dish}
    type: revolute
    axis: 1
    coordinates:
      theta1: {prescribed: {type: sinusoid, amplitude: 20 deg, frequency: 0.05 Hz}}
sensors:
  - {name: star_tracker, body: bus, position: [-0.5, 0.3, 0.9]}
  - {name: feed, body: dish, position: [0, 0, 1.2]}
