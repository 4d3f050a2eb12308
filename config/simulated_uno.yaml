# The simulated Uno of config/simavr.yaml, as a robot: the course robot's
# constants (as config/robot.yaml ships them), behind the pseudo-terminal
# that ddsbot-simavr makes. Its right wheel is mounted mirrored
# (simavr.mirrored_right), as on the real robot, so its hardware block
# inverts the right motor and encoder exactly as robot.yaml's does.
wheel_radius_m: 0.035
wheel_base_m: 0.20
counts_per_rev: 3200
battery_v: 7.8
pwm_max: 255
sample_period_s: 0.01
motors:
  left: { gain_rad_per_v_s: 2.2, sigma_per_s: 5.0 }
  right: { gain_rad_per_v_s: 2.2, sigma_per_s: 5.0 }

hardware:
  # ddsbot-simavr links this path to its pty; it replaces only a link of
  # its own there and refuses to touch anything else.
  port: /tmp/ddsbot-simavr-uno
  baud: 115200
  invert_left_encoder: false
  invert_right_encoder: true
  invert_left_motor: false
  invert_right_motor: true
