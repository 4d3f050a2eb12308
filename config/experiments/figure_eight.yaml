# Course §4: odometry on a figure eight, two circles of 0.1 m radius.
#   ddsbot launch config/experiments/figure_eight.yaml --out runs/eight
#   ddsbot plot runs/eight
# Forward 0.05 m/s while turning at +0.5 rad/s, then at -0.5 rad/s: radius
# v / omega = 0.1 m, a full circle in 2*pi / 0.5 = 12.566 s each.
mode: simulated
robot: ../robot.yaml

dds:
  domain_id: 22

plant:
  clock: lockstep

# Feedforward u_ff = setpoint/K on top of the course's P gain: the P loop alone
# settles at 81 % of each wheel's setpoint, which would turn a quarter turn
# into 73 degrees and the square into a pentagon.
controller:
  kp_v_s_per_rad: 2.0
  feedforward: true

scenario:
  segments:
    - { type: arc, duration_s: 12.5663706, speed_m_s: 0.05, angular_rad_s: 0.5 }
    - { type: arc, duration_s: 12.5663706, speed_m_s: 0.05, angular_rad_s: -0.5 }
    - { type: stop, duration_s: 1.0 }

run:
  duration_s: 26.2

services: ../services.yaml
