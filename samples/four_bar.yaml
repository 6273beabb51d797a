# Planar four-bar linkage built from 3-D revolute hinges: a rigid closed loop whose constraints
# are redundant (the out-of-plane ones repeat each other). FlexDyn keeps the crank where it is
# given (90 deg, 1 rad/s), closes the loop by correcting the two dependent angles (given to
# 0.01 deg), picks the dependent rates, warns about the redundancy and uses minimum-norm
# multipliers (CR-144020 would reject the loop: "indeterminate load path").
# Links: crank a = 1 m, coupler b = 3 m, rocker c = 2 m, ground d = 3 m (Grashof crank-rocker).
flexdyn_model: 1
name: four_bar
simulation:
  t_end: 20 s
  output_step: 0.02 s
  rtol: 1e-10
  atol: 1e-12
  method: adams
bodies:
  - name: crank
    mass: 1 kg
    center_of_mass: [0.5, 0, 0]
    inertia: {xx: 0.001, yy: 0.3333333333, zz: 0.3333333333}   # slender rod about its end
  - name: coupler
    mass: 3 kg
    center_of_mass: [1.5, 0, 0]
    inertia: {xx: 0.003, yy: 9, zz: 9}
  - name: rocker
    mass: 2 kg
    center_of_mass: [1, 0, 0]
    inertia: {xx: 0.002, yy: 2.6666666667, zz: 2.6666666667}
hinges:
  - name: crank_pivot
    p: {body: inertial, position: [0, 0, 0]}
    q: {body: crank}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: 90 deg, rate: 1 rad/s}
  - name: crank_coupler
    p: {body: crank, position: [1, 0, 0]}
    q: {body: coupler}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: -70.67 deg}
  - name: coupler_rocker
    p: {body: coupler, position: [3, 0, 0]}
    q: {body: rocker, position: [2, 0, 0]}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: 75.52 deg}
  - name: rocker_pivot          # closes the loop
    p: {body: inertial, position: [3, 0, 0]}
    q: {body: rocker}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: 94.85 deg}
