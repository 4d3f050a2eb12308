# Seed 4: odometry on a square, 0.3 m a side, turning in place at each corner.
#   ddsbot launch config/experiments/square_path.yaml --out runs/square
#   ddsbot plot runs/square          (path.png, path.gif, path.html)
# Each side: 0.05 m/s for 6 s; each corner: 0.5 rad/s for pi s (a quarter
# turn is pi/2 rad). The P loop's steady-state error makes the real path
# shorter and its corners rounder than asked: odometry sees that, and the
# ground truth shows how well it sees it.
mode: simulated
robot: ../robot.yaml

dds:
  domain_id: 21

plant:
  clock: lockstep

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
