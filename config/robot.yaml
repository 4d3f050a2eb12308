# Your robot, in one place: its constants and how it is connected. Every
# config that drives or simulates it names this file (`robot: robot.yaml`):
# sim.yaml, hardware.yaml and the experiments, so that a run on the robot
# always has its port, its rate and its mirrored wheel. Until you measure
# yours, the values are the course robot's (an Uno, the Pololu MC33926
# shield, two Pololu 37D 50:1 motors). `ddsbot params` lists every key with
# its unit and range; none has a default but the baud rate.

# Its name among other robots on one network: its ROS 2 namespace and frames
# with `ddsbot launch --ros2` (/ddsbot/odom, ddsbot/base_link; docs/ros2.md).
name: ddsbot

# Half the tyre's outer diameter: measure the diameter across the tread with
# calipers, or roll the wheel one turn and divide the distance by 2*pi.
wheel_radius_m: 0.035
# Between the two tyres' contact lines: centre of one tread to the other's.
# Odometry's heading is only as good as this.
wheel_base_m: 0.20
# Pololu 37D 50:1 with the 64 CPR encoder, every edge of both channels: turn
# a wheel exactly once by hand and read the counts (firmware/README.md).
counts_per_rev: 3200
# The battery under load: measure it with the motors running.
battery_v: 7.8
pwm_max: 255              # analogWrite's full scale: 8-bit PWM
# A telemetry frame must fit on the wire in a period: 4.8 ms at 115200
# baud, 0.55 ms at 1 Mbaud. The firmware needs up to 1.7 ms per sample.
sample_period_s: 0.01
# K and sigma of each motor's first-order model omega(s)/V(s) = K*sigma/(s+sigma):
# record config/experiments/open_loop_step.yaml on the robot, then
# `ddsbot sysid` writes them (docs/experiments.md). Left and right may differ.
motors:
  left:
    gain_rad_per_v_s: 2.2   # K, rad/(V*s)
    sigma_per_s: 5.0        # sigma, 1/s
  right:
    gain_rad_per_v_s: 2.2
    sigma_per_s: 5.0

# How it is connected (hardware mode).
hardware:
  # The Uno's port: ls /dev/ttyACM* before and after plugging it in. Opening
  # it resets the board; the gateway waits for the firmware's hello.
  port: /dev/ttyACM0
  baud: 115200              # up to 1000000; the firmware switches once set up
  # The two motors face each other, so one wheel turns and counts the other
  # way: with the robot on blocks, drive it forward and set these for a wheel
  # that turns backwards or counts down (firmware/README.md, first drive).
  invert_left_encoder: false
  invert_right_encoder: true
  invert_left_motor: false
  invert_right_motor: true
