# Andrews' squeezing mechanism (Hairer & Wanner, Solving ODEs II, sec. VII.7; problem `andrews`
# of the Bari/CWI "Test Set for IVP Solvers"): seven rigid bodies in the plane, driven from rest
# by a constant motor torque on body 1 against the spring c0 from body 3 to the fixed point C.
# No gravity. Constants, initial values and the reference solution at t = 0.03 s are those of the
# test set's andrews.f, read from the copy in the R package deTestSet (github cran/deTestSet,
# src/Ex_andrews.f and R/ex_andrews.R); tests/validation/closed_loop/andrews_squeezer_test.cc
# compares this model with that reference.
#
# Geometry (m; the benchmark's origin O is the pivot of body 1, all in the x-y plane of N):
#   A = (xa, ya) = (-0.06934, -0.00227)   pivots of bodies 5 and 7
#   B = (xb, yb) = (-0.03635,  0.03273)   pivot of body 3
#   C = (xc, yc) = ( 0.014,    0.072)     fixed end of the spring
#   E                                     the common joint of bodies 2, 3, 4 and 6
# Every hinge is a revolute about the N z axis (axis 3, no misalignment), so each body frame is N
# turned by the absolute angle of that body, and the hinge coordinates map onto the benchmark's
# seven angles as follows (tree hinges; the benchmark's relative angles are FlexDyn's relative
# hinge angles, its absolute angles belong to the bodies hinged to the ground):
#   hinge beta    inertial O -> k1     theta3 = beta     (absolute)
#   hinge theta   k1 at F    -> k2     theta3 = Theta    (relative: k2 is at beta + Theta)
#   hinge gamma   inertial B -> k3     theta3 = gamma    (absolute)
#   hinge delta   inertial A -> k5     theta3 = delta    (absolute)
#   hinge phi     k5 at G    -> k4     theta3 = Phi      (relative: k4 is at delta + Phi)
#   hinge epsilon inertial A -> k7     theta3 = epsilon  (absolute)
#   hinge omega   k7 at H    -> k6     theta3 = Omega    (relative: k6 is at epsilon + Omega)
# so the results' hinge.<name>.theta3 and theta3_dot columns are the benchmark's y(1..7) and
# y(8..14), in the order beta, Theta, gamma, Phi, delta, Omega, epsilon.
# Body points in their own frames (from the benchmark's constraints g1..g6 and its mass matrix):
#   k1: F = (rr, 0)                      mass centre (ra, 0)
#   k2: E = (-d, 0)                      mass centre (-da, 0)
#   k3: E = (0, -ss), spring point D = (sd, -sc)        mass centre (sb, -sa)
#   k4: E = (0, -e)                      mass centre (0, -(e - ea))
#   k5: G = (zt, 0)                      mass centre (ta, tb)
#   k6: E = (zf, 0)                      mass centre (zf - fa, 0)
#   k7: H = (0, -u)                      mass centre (-ua, -ub)
# so that, e.g., the benchmark's g3, g4 read
#   E = A + zt (cos delta, sin delta) + e (sin(Phi + delta), -cos(Phi + delta)).
# For the bodies on fixed pivots (k1, k3, k5, k7) the benchmark's equations fix only |c_i|, the
# distance of the mass centre from the pivot; its direction does not change the motion.
# The loops are closed by three revolute hinges at E (k3-k2, k3-k4, k3-k6): each planar closure
# keeps 2 of its 5 constraints independent (the out-of-plane rows are redundant, warned about),
# 6 in all, leaving the mechanism its one degree of freedom.
#
# Inertia: `inertia` is about the body reference point (the hinge), so zz = I_i + m_i |c_i|^2 with
# the benchmark's central moment I_i and mass centre c_i (exact decimals). The benchmark is planar
# and says nothing of the out-of-plane moments; they do not enter the planar motion (every
# angular velocity is along z and every mass centre in the plane) and are set as for an isotropic
# central inertia I_i: xx = I_i + m cy^2, yy = I_i + m cx^2, xy = -m cx cy.
# Spring c0 = 4530 N/m, free length l0 = 0.07785 m; motor torque mom = 0.033 N m about +z on k1
# (the benchmark's generalized force on beta; the reaction on the ground does not matter).
flexdyn_model: 1
name: andrews_squeezer
simulation:
  t_end: 0.03 s
  output_step: 0.0003 s
  rtol: 1e-13   # fast motion (beta turns 2.5 times, 1140 rad/s at the end): at rtol 1e-11 the
  atol: 1e-15   # angles at 0.03 s are 3e-9 rad from the converged solution, at 1e-13 8e-11
  method: adams
bodies:
  - name: k1
    mass: 0.04325 kg
    center_of_mass: [0.00092, 0, 0]
    inertia: {xx: 2.194e-6, yy: 2.2306068e-6, zz: 2.2306068e-6}
    geometry:  # display only: bars between the body's points (mm-thick)
      - {type: box, size: [0.007, 0.003, 0.003], position: [0.0035, 0, 0], color: "#d04040"}
  - name: k2
    mass: 0.00365 kg
    center_of_mass: [-0.0115, 0, 0]
    inertia: {xx: 4.41e-7, yy: 9.237125e-7, zz: 9.237125e-7}
    geometry:
      - {type: box, size: [0.028, 0.002, 0.002], position: [-0.014, 0, 0], color: "#e0a030"}
  - name: k3
    mass: 0.02373 kg
    center_of_mass: [0.01043, -0.01874, 0]
    inertia: {xx: 13.588681748e-6, yy: 7.836465677e-6, zz: 16.170147425e-6, xy: 4.638223086e-6}
    geometry:  # B-E and B-D (the spring point)
      - {type: box, size: [0.002, 0.035, 0.002], position: [0, -0.0175, 0], color: "#4080d0"}
      - {type: box, size: [0.0269, 0.002, 0.002], position: [0.01, -0.009, 0], orientation: {sequence: "123", angles: [0, 0, -41.99 deg]}, color: "#4080d0"}
  - name: k4
    mass: 0.00706 kg
    center_of_mass: [0, -0.00579, 0]
    inertia: {xx: 8.03380146e-7, yy: 5.667e-7, zz: 8.03380146e-7}
    geometry:
      - {type: box, size: [0.002, 0.02, 0.002], position: [0, -0.01, 0], color: "#40b060"}
  - name: k5
    mass: 0.07050 kg
    center_of_mass: [0.02308, 0.00916, 0]
    inertia: {xx: 17.6053448e-6, yy: 49.2443912e-6, zz: 55.159736e-6, xy: -14.9046024e-6}
    geometry:
      - {type: box, size: [0.04, 0.003, 0.003], position: [0.02, 0, 0], color: "#9050c0"}
  - name: k6
    mass: 0.00706 kg
    center_of_mass: [0.00579, 0, 0]
    inertia: {xx: 5.667e-7, yy: 8.03380146e-7, zz: 8.03380146e-7}
    geometry:
      - {type: box, size: [0.02, 0.002, 0.002], position: [0.01, 0, 0], color: "#40b0b0"}
  - name: k7
    mass: 0.05498 kg
    center_of_mass: [-0.01228, -0.00449, 0]
    inertia: {xx: 20.228402298e-6, yy: 27.410896032e-6, zz: 28.51929833e-6, xy: -3.031443256e-6}
    geometry:
      - {type: box, size: [0.002, 0.04, 0.003], position: [0, -0.02, 0], color: "#c06090"}
hinges:
  # Tree: the seven angles of the benchmark, initial values as in the test set (consistent: the
  # loops close at them to round-off). All start at rest.
  - name: beta
    p: {body: inertial, position: [0, 0, 0]}
    q: {body: k1}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: -0.0617138900142764496358948458001}
  - name: theta
    p: {body: k1, position: [0.007, 0, 0]}             # F, rr = 0.007
    q: {body: k2}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: 0}
  - name: gamma
    p: {body: inertial, position: [-0.03635, 0.03273, 0]}   # B
    q: {body: k3}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: 0.455279819163070380255912382449}
  - name: delta
    p: {body: inertial, position: [-0.06934, -0.00227, 0]}  # A
    q: {body: k5}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: 0.487364979543842550225598953530}
  - name: phi
    p: {body: k5, position: [0.04, 0, 0]}              # G, zt = 0.04
    q: {body: k4}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: 0.222668390165885884674473185609}
  - name: epsilon
    p: {body: inertial, position: [-0.06934, -0.00227, 0]}  # A
    q: {body: k7}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: 1.23054744454982119249735015568}
  - name: omega
    p: {body: k7, position: [0, -0.04, 0]}             # H, u = 0.04
    q: {body: k6}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: -0.222668390165885884674473185609}
  # Loop closures at E (listed after the tree hinges, so that the spanning tree takes the seven
  # above; their own theta3 is not a state).
  - name: e_k3_k2
    p: {body: k3, position: [0, -0.035, 0]}            # ss = 0.035
    q: {body: k2, position: [-0.028, 0, 0]}            # d = 0.028
    type: revolute
    axis: 3
  - name: e_k3_k4
    p: {body: k3, position: [0, -0.035, 0]}
    q: {body: k4, position: [0, -0.02, 0]}             # e = 0.02
    type: revolute
    axis: 3
  - name: e_k3_k6
    p: {body: k3, position: [0, -0.035, 0]}
    q: {body: k6, position: [0.02, 0, 0]}              # zf = 0.02
    type: revolute
    axis: 3
sensors:
  - name: crank_axis
    body: k1
loads:
  - name: motor                                        # mom = 0.033 N m
    sensor: crank_axis
    frame: inertial
    torque: [0, 0, 0.033 N m]
force_elements:
  - name: spring_c0
    type: spring
    from: {body: inertial, position: [0.014, 0.072, 0]}   # C
    to: {body: k3, position: [0.02, -0.018, 0]}           # D = (sd, -sc)
    stiffness: 4530 N/m
    free_length: 0.07785 m
