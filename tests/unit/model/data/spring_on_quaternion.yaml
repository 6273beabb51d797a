flexdyn_model: 1
name: spring_quat
bodies:
  - name: bus
    mass: 10
    inertia: {xx: 1, yy: 1, zz: 1}
hinges:
  - name: h1
    p: {body: inertial}
    q: {body: bus}
    type: spherical
    coordinates:
      # Quaternion hinges take linear rotation-vector springs only (docs/model-format.md "Springs").
      theta2: {spring: {table: [[-1, -10], [1, 10]]}}
