# A free-floating bus carrying an instrument on a six-axis isolator (a bushing) and a small probe
# on a 2 m tether (a tension-only spring-damper), set off with a slow tumble and the probe moving
# away: the tether goes taut, snaps the probe back, goes slack again; the isolator rings at its
# own frequencies. No external forces: H and L stay constant and the energy (kinetic plus tether
# and isolator potential) only decreases through the dampers (docs/model-format.md
# "force_elements"; tests/validation/force_elements/ checks each element against closed forms).
flexdyn_model: 1
name: tethered_probe
simulation: {t_end: 20 s, output_step: 0.05 s, rtol: 1e-9, atol: 1e-11}
bodies:
  - name: bus
    mass: 200 kg
    inertia: {xx: 60, yy: 80, zz: 50}
  - name: instrument
    mass: 10 kg
    inertia: {xx: 0.2, yy: 0.2, zz: 0.3}
  - name: probe
    mass: 2 kg
    inertia: {xx: 0.01, yy: 0.01, zz: 0.01}
hinges:
  - name: bus_free
    p: {body: inertial}
    q: {body: bus}
    type: free
    coordinates:
      theta1: {rate: 0.02 rad/s}
      theta3: {rate: 0.05 rad/s}
  - name: instrument_free
    p: {body: bus, position: [0, 0, 1.1 m]}
    q: {body: instrument}
    type: free
    coordinates:
      x: {initial: 5 mm}
  - name: probe_free
    p: {body: bus, position: [1.5 m, 0, 0]}
    q: {body: probe}
    type: free
    coordinates:
      x: {rate: 0.3 m/s}
force_elements:
  - name: isolator
    type: bushing
    from: {body: bus, position: [0, 0, 1.1 m]}
    to: {body: instrument, position: [0, 0, 0]}
    stiffness: [500, 500, 800, 2e4, 2e4, 4e4]
    damping: [0.5, 0.5, 0.8, 20, 20, 40]
  - name: tether
    type: spring
    from: {body: bus, position: [1 m, 0, 0]}
    to: {body: probe, position: [0, 0, 0]}
    stiffness: 50 N/m
    damping: 0.5 N s/m
    free_length: 2 m
    tension_only: true
