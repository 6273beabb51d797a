# A rigid bus spinning about its MINOR axis carries a viscous rotor nutation damper; the energy
# sink turns the spin over onto the MAJOR axis (Kelvin/Thomson major-axis rule, the flat spin of
# Explorer 1 in 1958: for fixed H the energy H^2/2I of a pure spin is largest about the minor axis
# and smallest about the major one, so a quasi-rigid body that loses energy ends spinning about
# its major axis).
#
# Total locked inertia (bus + damper) about the common mass centre: 120 (x, major), 100 (y),
# 60 (z, minor) kg m^2. The bus spins at w0 = 2 rad/s about z with a 0.02 rad/s (1 %) kick about
# x to start the nutation. The damper is a 10 kg ring of radius 1 m (J = 10 kg m^2 about its axis,
# 5 transverse) centred on the bus mass centre, turning about the bus y (intermediate) axis in a
# viscous bearing: the intermediate rate oscillates at first order in the nutation near both the
# minor and the major axis, so the damper works at both ends of the transfer. A rotor that is
# axisymmetric about its bearing axis does not change the locked inertia as it turns, so the end
# state is exact: |w_final| = |H| / I_max = 1.0002 rad/s (w0 I_min / I_max = 1 rad/s, plus 2e-4
# from the kick), energy 120.024 -> 60.024 J. For a body-rate oscillation eps cos(lambda t) the
# rotor dissipates c J^2 lambda^2 eps^2 / 2 (J^2 lambda^2 + c^2) on average, most at c = J lambda;
# the bearing damping, 6 N m s/rad, sits between J lambda at the start (8.9 N m s/rad; body-frame
# nutation frequency lambda = 0.89 rad/s) and at the end (4.5 N m s/rad; 0.45 rad/s). The spin
# axis is within 1 deg of x from t = 174 s on; by t_end = 300 s it is 1e-4 deg off.
# tests/validation/wheels/nutation_damper_test.cc checks H, the energy loss and the end state.
flexdyn_model: 1
name: minor_axis_damper
simulation:
  t_end: 300 s
  output_step: 0.25 s
  rtol: 1e-11
  atol: 1e-14
  method: adams
bodies:
  - name: bus
    mass: 300 kg
    inertia: {xx: 115, yy: 90, zz: 55}   # about its mass centre, without the damper
  - name: damper
    mass: 10 kg
    inertia: {xx: 5, yy: 10, zz: 5}      # ring, axis along its y
hinges:
  - name: float
    p: {body: inertial}
    q: {body: bus}
    type: free
    coordinates:
      # Euler-angle rates at zero attitude = the bus body rates.
      theta1: {rate: 0.02}   # transverse kick about the major axis x
      theta3: {rate: 2.0}    # spin about the minor axis z
  - name: damper_bearing
    sequence: "213"          # the free rotation about y is theta1: no Euler singularity
    p: {body: bus}
    q: {body: damper}
    type: revolute
    axis: 2
    coordinates:
      theta1:
        spring: {damping: 6 N m s/rad}   # viscous bearing, no stiffness
