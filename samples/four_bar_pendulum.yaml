# The four-bar linkage of four_bar.yaml (crank a = 1 m, coupler b = 3 m, rocker c = 2 m, ground
# d = 3 m, slender rods; inertias about each rod's end) hanging in uniform gravity 9.81 m/s^2
# along -y of N, released at rest near its lower equilibrium: a one-degree-of-freedom closed
# loop. The linearization eliminates the dependent positions through the loop closure, so
#   flexdyn-cli eig samples/four_bar_pendulum.yaml --equilibrium
# gives one oscillation pair, w^2 = V''/M_eff of the crank angle.
# tests/validation/linear/model_plant_test.cc computes V and M_eff from the planar kinematics.
flexdyn_model: 1
name: four_bar_pendulum
simulation:
  t_end: 10 s
  output_step: 0.01 s
  rtol: 1e-10
  atol: 1e-12
  method: adams
bodies:
  - name: crank
    mass: 1 kg
    center_of_mass: [0.5, 0, 0]
    inertia: {xx: 0.001, yy: 0.3333333333333333, zz: 0.3333333333333333}
  - name: coupler
    mass: 3 kg
    center_of_mass: [1.5, 0, 0]
    inertia: {xx: 0.003, yy: 9, zz: 9}
  - name: rocker
    mass: 2 kg
    center_of_mass: [1, 0, 0]
    inertia: {xx: 0.002, yy: 2.6666666666666667, zz: 2.6666666666666667}
hinges:
  - name: crank_pivot
    p: {body: inertial, position: [0, 0, 0]}
    q: {body: crank}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: -80 deg}
  - name: crank_coupler
    p: {body: crank, position: [1, 0, 0]}
    q: {body: coupler}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: 70.67 deg}
  - name: coupler_rocker
    p: {body: coupler, position: [3, 0, 0]}
    q: {body: rocker, position: [2, 0, 0]}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: -75.52 deg}
  - name: rocker_pivot          # closes the loop
    p: {body: inertial, position: [3, 0, 0]}
    q: {body: rocker}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: -94.85 deg}
environment:
  uniform_gravity: [0, -9.81, 0]    # m/s^2, along N
