# Course §4: odometry on a square, 0.3 m a side, turning in place at each corner.
#   ddsbot launch config/experiments/square_path.yaml --out runs/square
#   ddsbot plot runs/square          (path.png, path.gif, path.html)
# Each side: 0.05 m/s for 6 s; each corner: 0.5 rad/s for pi s (a quarter
# turn is pi/2 rad). The wheels' first-order lag still rounds each start and
# stop a little: odometry sees that, and the ground truth shows how well.
mode: simulated
robot: ../robot.yaml

dds:
  domain_id: 21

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
    - { type: straight, duration_s: 6.0, speed_m_s: 0.05 }
    - { type: spin, duration_s: 3.14159265, angular_rad_s: 0.5 }
    - { type: straight, duration_s: 6.0, speed_m_s: 0.05 }
    - { type: spin, duration_s: 3.14159265, angular_rad_s: 0.5 }
    - { type: straight, duration_s: 6.0, speed_m_s: 0.05 }
    - { type: spin, duration_s: 3.14159265, angular_rad_s: 0.5 }
    - { type: straight, duration_s: 6.0, speed_m_s: 0.05 }
    - { type: stop, duration_s: 1.0 }

run:
  duration_s: 34.5

services: ../services.yaml
