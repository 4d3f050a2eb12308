# The real robot: config/sim.yaml, but on the Arduino Uno through the serial
# gateway. It differs from sim.yaml only where the hardware does: the mode,
# the port and its rate, the mirrored right wheel, and the robot constants
# you measure (below). Flash the firmware first (firmware/flash.sh PORT;
# wiring and first drive: firmware/README.md).
#   ddsbot launch config/hardware.yaml
# The same file simulates your robot, with the constants you measured:
#   ddsbot launch config/hardware.yaml --mode simulated
mode: hardware

# Robot constants you measure. Every one is required.
robot:
  # Half the tyre's outer diameter: measure the diameter across the tread with
  # calipers, or roll the wheel one turn and divide the distance by 2*pi.
  wheel_radius_m: 0.035
  # Between the two tyres' contact lines: centre of one tread to the other's.
  # Odometry's heading is only as good as this.
  wheel_base_m: 0.20
  # Pololu 37D 50:1 with the 64 CPR encoder, every edge of both channels:
  # turn a wheel exactly once by hand and read the counts (seed 2.2, step 3).
  counts_per_rev: 3200
  # The battery under load: measure it with the motors running.
  battery_v: 7.8
  pwm_max: 255              # analogWrite's full scale
  # A telemetry frame must fit on the wire in a period: 4.8 ms at 115200
  # baud, 0.55 ms at 1 Mbaud. The firmware needs up to 1.7 ms per sample.
  sample_period_s: 0.01
  # K and sigma of each motor, from a step response (seed 3.3; the experiment
  # tools fit them from a recording).
  motors:
    left: { gain_rad_per_v_s: 2.2, sigma_per_s: 5.0 }
    right: { gain_rad_per_v_s: 2.2, sigma_per_s: 5.0 }

gateway:
  # The Uno's port: ls /dev/ttyACM* before and after plugging it in. Opening
  # it resets the board; the gateway waits for the firmware's hello.
  port: /dev/ttyACM0
  baud: 115200              # up to 1000000; the firmware switches once set up
  # The two motors face each other, so one wheel turns and counts the other
  # way: with the robot on blocks, drive it forward (the scenario's first
  # step) and set these for a wheel that turns backwards or counts down.
  invert_right_encoder: true
  invert_right_motor: true

dds:
  domain_id: 17             # DDSBOT_DOMAIN_ID in the environment overrides this

controller:
  kp_v_s_per_rad: 2.0       # K*Kp = 4.4 >= 4: steady state within 20 % of the setpoint
  ki_v_per_rad: 0.0
  feedforward: false
  setpoint_timeout_s: 0.5
  setpoint_source: any      # any | wheel | body
  velocity_estimator: automatic   # the seed's difference quotient here, edge timing on hardware

odometry:
  method: exact             # exact | euler

scenario:
  segments:
    # Seed 3.5: the closed-loop velocity step, 0 -> 1 rad/s at t = 1 s.
    - { type: hold, duration_s: 1.0, velocity_rad_s: 0.0 }
    - { type: step, duration_s: 3.0, velocity_rad_s: 1.0 }
    - { type: stop, duration_s: 1.0 }
    # A short path: straight, arc, spin in place.
    - { type: straight, duration_s: 3.0, speed_m_s: 0.03 }
    - { type: arc, duration_s: 3.0, speed_m_s: 0.03, angular_rad_s: 0.3 }
    - { type: spin, duration_s: 2.0, angular_rad_s: 0.5 }
    - { type: stop, duration_s: 1.0 }

run:
  duration_s: 14.0
  startup_timeout_s: 20.0   # wall seconds for every service to say READY
  trace_dir: ""             # a folder for CSV traces; empty: none

# One process per service (plant or gateway, controllers, odometry, scenario).
services: services.yaml
