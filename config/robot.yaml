# Robot constants, written once and read by every service: graph configs
# point here with `robot: robot.yaml`. Every key is required (none has a
# default); `ddsbot params` lists them with units and ranges. These are the
# seed's robot, for the simulated configs (sim.yaml, simavr.yaml); your
# robot's measured constants go in hardware.yaml, whose comments say how.
#
# wheel_radius_m and wheel_base_m are placeholders: measure your robot.
#   wheel_radius_m: half the tyre's outer diameter.
#   wheel_base_m:   distance between the two tyres' contact lines.
# The motor constants are the first-order model of seed section 3.1,
#   omega(s)/V(s) = K*sigma/(s + sigma),
# fitted from a step response (seed section 3.3). Left and right may differ.
wheel_radius_m: 0.035
wheel_base_m: 0.20
counts_per_rev: 3200      # Pololu 37D 50:1 with 64 CPR encoder, counted at the wheel
battery_v: 7.8
pwm_max: 255              # analogWrite full scale: 8-bit PWM
sample_period_s: 0.01
motors:
  left:
    gain_rad_per_v_s: 2.2   # K, rad/(V*s)
    sigma_per_s: 5.0        # sigma, 1/s
  right:
    gain_rad_per_v_s: 2.2
    sigma_per_s: 5.0
