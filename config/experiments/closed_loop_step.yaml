# Course §3.5: the closed-loop velocity step, 0 -> 1 rad/s at 1 s, recorded.
#   ddsbot launch config/experiments/closed_loop_step.yaml --out runs/cl
#   ddsbot plot runs/cl
# The gain is the course's (K*Kp = 4.4 >= 4: steady state within 20 %); paste
# the `controller:` block that ddsbot design prints to try yours.
mode: simulated
robot: ../robot.yaml

dds:
  domain_id: 20

plant:
  clock: lockstep
  noise:
    enabled: true
    power: 1.0e-4
    sample_time_s: 0.01

controller:
  kp_v_s_per_rad: 2.0
  ki_v_per_rad: 0.0

scenario:
  segments:
    - { type: hold, duration_s: 1.0, velocity_rad_s: 0.0 }
    - { type: step, duration_s: 3.0, velocity_rad_s: 1.0 }

run:
  duration_s: 4.0

services: ../services.yaml
