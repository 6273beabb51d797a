# samples/pendulum_chain.yaml with a 1e23 N m/rad spring on hinge h2 (line 35): a motion at
# sqrt(1e23 / 0.33) = 5.5e11 rad/s, excited by the -0.03 rad start. Adams needs steps of ~5e-14 s
# (BDF ~2e-14 s), 2e11 of them per 0.01 s output: the run did not end in any reasonable time; now
# the simulator stops it after ~2e4 steps with a message (BDF), or refuses it before the first
# step from the Jacobian's fastest eigenvalue, ~1e12 1/s (Adams: try --method bdf).
# tests/validation/bad_input/bad_input_test.cc
#
#
flexdyn_model: 1
name: pendulum_chain
simulation:
  t_end: 10 s
  output_step: 0.01 s
  rtol: 1e-11
  atol: 1e-13
  method: adams
bodies:
  - {name: link1, mass: 1 kg, center_of_mass: [0.5, 0, 0], inertia: {xx: 1e-4, yy: 0.3333333333333333, zz: 0.3333333333333333}}
  - {name: link2, mass: 1 kg, center_of_mass: [0.5, 0, 0], inertia: {xx: 1e-4, yy: 0.3333333333333333, zz: 0.3333333333333333}}
  - {name: link3, mass: 1 kg, center_of_mass: [0.5, 0, 0], inertia: {xx: 1e-4, yy: 0.3333333333333333, zz: 0.3333333333333333}}
hinges:
  - name: h1
    p: {body: inertial}
    q: {body: link1}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: 0.05, spring: {stiffness: 30 N m/rad}}
  - name: h2
    p: {body: link1, position: [1, 0, 0]}
    q: {body: link2}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: -0.03, spring: {stiffness: 1e23 N m/rad}}
  - name: h3
    p: {body: link2, position: [1, 0, 0]}
    q: {body: link3}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: 0.02, spring: {stiffness: 10 N m/rad}}
sensors:
  - name: tip
    body: link3
    position: [1, 0, 0]
environment:
  uniform_gravity: [9.81, 0, 0]    # m/s^2, along N
