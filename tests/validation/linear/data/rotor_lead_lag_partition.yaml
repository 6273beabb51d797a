# Hand-written partition (docs/linear-analysis.md "Partition file") of the closed-loop
# linearization of rotor_lead_lag.yaml (`flexdyn-cli linearize rotor_lead_lag.yaml`): the sensor
# signal q_z = theta/2 is exchanged in for the hinge angle, the actuator-lag state is B.
plant_states: [hinge.spin.theta3, hinge.spin.theta3_dot]
controller_states: [control.acs.lead.x1]
sensor_states: []
control_output_states: [control.acs.act.x1]
sensor_outputs: [sensor.enc.q_z]
control_outputs: []
feedback_channels: []
