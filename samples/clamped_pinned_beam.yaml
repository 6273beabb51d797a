# A flexible closed loop: a 2 m FE beam (24 elements, ten clamped bending modes in the x-z
# plane) clamped to the inertial frame at its root (hinge 1) and pinned to it again at its tip
# by a loop hinge (the report's ITOPOL with one loop hinge): free rotations, free axial (x) and
# lateral (y) translation, locked z translation, so the tip cannot move along z. The first
# clamped-pinned bending frequency is (3.92660231)^2 sqrt(EI_y/(mu L^4)) = 15.418 rad/s
# (Blevins, table 8-1); the ten clamped-free modes constrained at the tip give 15.421 rad/s
# (the constraint converges as N^-3 with the mode count):
#   flexdyn-cli eig samples/clamped_pinned_beam.yaml
# It starts, undamped, in that first constrained mode (1 cm at mid-span): the mid-span point
# (sensor mid) oscillates at 15.421 rad/s, the tip's z (sensor tip) stays at zero, energy is
# conserved. tests/validation/flexible_loop/clamped_pinned_beam_test.cc checks all of this.
# Side files: flexdyn-cli make-beam --length 2 --mass-per-length 1 --EA 4e7 --EI-y 16
#   --EI-z 2e7 --GJ 4e3 --polar-inertia 1e-4 --elements 24 --modes 10
#   --out-dir data/clamped_pinned_beam
# (EI_z, EA and GJ are stiff so that the ten lowest modes are all x-z bending.)
flexdyn_model: 1
name: clamped_pinned_beam
simulation:
  t_end: 4 s
  output_step: 0.002 s
  rtol: 1e-10
  atol: 1e-12
  method: adams
bodies:
  - name: beam
    flexible:
      modes: 10
      finite_element:
        nodes: {file: data/clamped_pinned_beam/nodes.txt}
        mass_matrix: {file: data/clamped_pinned_beam/mass.txt}
        mode_shapes: {file: data/clamped_pinned_beam/modes.txt}
        dof_order: node
      stiffness: {matrix: {file: data/clamped_pinned_beam/stiffness.txt}}
      # First mode of the constrained ten-mode model, scaled to 1 cm at mid-span (node 12).
      initial:
        xi: [0.00722850619786555, -0.00657913795575373, -0.000456655574866176,
             -0.000113333944694257, -4.10436249627314e-05, -1.8332025615068e-05,
             -9.38507763719037e-06, -5.29149329471169e-06, -3.20625572683184e-06,
             -2.05435238520187e-06]
hinges:
  - name: root
    p: {body: inertial}
    q: {body: beam, fe_node: 0}
    type: fixed
  - name: tip_pin              # closes the loop
    p: {body: inertial, position: [2, 0, 0]}
    q: {body: beam, fe_node: 24}
    type: spherical
    coordinates:
      x: {mode: free}
      y: {mode: free}
sensors:
  - {name: tip, body: beam, fe_node: 24}
  - {name: mid, body: beam, fe_node: 12}
