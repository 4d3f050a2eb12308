# Hardware mode without a robot: the firmware binary (firmware/ddsbot_uno)
# runs on a simulated ATmega328P (ddsbot-simavr), whose serial port the
# gateway opens as it would the Uno's /dev/ttyACM0. The simulated Arduino
# also simulates the motors and encoders, with the plant's model, and
# publishes the true pose, so the summary compares odometry with it.
#   ddsbot launch config/simavr.yaml
mode: hardware
robot: simulated_uno.yaml     # its port is the pty's link; its right wheel mirrored

dds:
  domain_id: 18

controller:
  kp_v_s_per_rad: 2.0
  setpoint_timeout_s: 0.5
  velocity_estimator: automatic   # edge timing on the hardware

simavr:
  mirrored_right: true

scenario:
  segments:
    # Course §3.5: the closed-loop velocity step, 0 -> 1 rad/s at t = 1 s.
    - { type: hold, duration_s: 1.0, velocity_rad_s: 0.0 }
    - { type: step, duration_s: 3.0, velocity_rad_s: 1.0 }
    - { type: stop, duration_s: 1.0 }

run:
  duration_s: 5.0

services:
  - { name: simavr, executable: ddsbot-simavr }
  - { name: gateway, executable: ddsbot-serial-gateway, clock: true, restart: never }
  - { name: controller_left, executable: ddsbot-wheel-controller, args: [--wheel, left], control_path: true,
      restart: on-failure, max_restarts: 3, backoff_s: 0.2 }
  - { name: controller_right, executable: ddsbot-wheel-controller, args: [--wheel, right], control_path: true,
      restart: on-failure, max_restarts: 3, backoff_s: 0.2 }
  - { name: odometry, executable: ddsbot-odometry, restart: on-failure }
  - { name: scenario, executable: ddsbot-scenario, control_path: true }
