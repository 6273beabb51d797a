# A chain of three uniform rods (m = 1 kg, l = 1 m) on revolute hinges (axis z) hanging in
# uniform gravity g = 9.81 m/s^2 along +x of N, with torsional springs k = 30, 20, 10 N m/rad
# (neutral at 0) on the hinges, released from a small offset. Each rod's reference point is its
# hinge; inertia about the hinge: m l^2 / 3 about y and z (a thin rod: 1e-4 about its axis).
# The static equilibrium is theta = 0 (all rods along +x). A tip sensor gives III-20 outputs.
#   flexdyn-cli eig samples/pendulum_chain.yaml --equilibrium
# tests/validation/linear/model_plant_test.cc compares the linearized model with the
# generalized eigenproblem (K, M) of the chain written out by hand.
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
      theta3: {initial: -0.03, spring: {stiffness: 20 N m/rad}}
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
