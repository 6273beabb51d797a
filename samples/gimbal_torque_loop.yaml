# Gimbal torque loop: a rigid platform (J = 2 kg m^2 about the hinge axis) on a one-axis revolute
# gimbal, driven by a PD torque loop that reads the gimbal's own angle and rate signals
# (hinge.gimbal.theta3, hinge.gimbal.theta3_dot) and commands the hinge torque
# hinge.gimbal.theta3.torque. Closed loop: J s^2 + kd s + kp = 0 with kp = 8 N m/rad,
# kd = 4 N m s/rad: wn = 2 rad/s, zeta = 0.5, plus the actuator's 10 ms lag
# (flexdyn-cli eig samples/gimbal_torque_loop.yaml: -0.9996 +- 1.7557i and -98.0, the roots of
# J s^2 (tau s + 1) + kd s + kp, at the initial state, at rest before the step).
# The actuator saturates at 1 N m and slews at most 50 N m/s (docs/model-format.md
# "Hinge actuators"): the 0.2 rad step at t = 1 s asks for 1.6 N m, so the torque ramps to the limit in
# 20 ms and stays there until the PD torque falls below 1 N m; the applied torque is the state
# hinge.gimbal.theta3.applied_torque. The step-response test of the loop without these limits
# is tests/validation/control/gimbal_torque_loop_test.cc.
flexdyn_model: 1
name: gimbal_torque_loop
simulation: {t_end: 7 s, output_step: 0.02 s, rtol: 1e-9, atol: 1e-12}
bodies:
  - {name: platform, mass: 10 kg, inertia: {xx: 1, yy: 1.5, zz: 2}}
hinges:
  - name: gimbal
    p: {body: inertial}
    q: {body: platform}
    type: revolute
    axis: 3
    coordinates:
      theta3: {mode: free, actuator: {max_torque: 1 N m, slew_rate: 50 N m/s}}
controllers:
  - name: pointing
    blocks:
      - {name: ref, type: function, function: {type: step, time: 1 s, after: 0.2}}
      - {name: err, type: sum, input: [ref, hinge.gimbal.theta3], signs: "+-"}
      - {name: p, type: gain, gain: 8, input: err}
      - {name: d, type: gain, gain: 4, input: hinge.gimbal.theta3_dot}
      - {name: torque, type: sum, input: [p, d], signs: "+-"}
    outputs: {hinge.gimbal.theta3.torque: torque}
