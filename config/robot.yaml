# Robot constants, written once and read by every service, simulated and on
# the hardware: graph configs point here with `robot: robot.yaml`. Every key
# is required (none has a default); `ddsbot params` lists them with units and
# ranges. The simulation predicts your robot only with your robot's numbers:
# measure them, then use them in both modes.

# Half the tyre's outer diameter: measure the diameter across the tread with
# calipers, or roll the wheel one turn and divide the distance by 2*pi.
# (0.035 is a placeholder.)
wheel_radius_m: 0.035
# Between the two tyres' contact lines: centre of one tread to the other's.
# Odometry's heading is only as good as this. (0.20 is a placeholder.)
wheel_base_m: 0.20
# Pololu 37D 50:1 with the 64 CPR encoder, every edge of both channels: turn
# a wheel exactly once by hand and read the counts (seed 2.2, step 3).
counts_per_rev: 3200
# The battery under load: measure it with the motors running.
battery_v: 7.8
pwm_max: 255              # analogWrite full scale: 8-bit PWM
# The encoder sample and control period. On the hardware a telemetry frame
# must fit on the wire in it: 4.8 ms at 115200 baud, 0.55 ms at 1 Mbaud; the
# firmware needs up to 1.7 ms per sample at 1 Mbaud (measured in simavr).
sample_period_s: 0.01
# The first-order model of seed section 3.1, omega(s)/V(s) = K*sigma/(s + sigma),
# fitted from a step response (seed section 3.3). Left and right may differ.
motors:
  left:
    gain_rad_per_v_s: 2.2   # K, rad/(V*s)
    sigma_per_s: 5.0        # sigma, 1/s
  right:
    gain_rad_per_v_s: 2.2
    sigma_per_s: 5.0
