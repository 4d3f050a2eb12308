# The real robot: config/sim.yaml in hardware mode, on the Arduino Uno
# through the serial gateway. Everything about the robot (its port and rate,
# its mirrored right wheel, the constants you measure) is in robot.yaml, the
# one file every config names, so this file, the experiments with
# --mode hardware and sim.yaml drive the same robot. Flash the firmware first
# (firmware/flash.sh PORT; wiring and first drive: firmware/README.md).
#   ddsbot launch config/hardware.yaml
mode: hardware
robot: robot.yaml           # the robot's constants and connection, relative to this file

dds:
  domain_id: 17             # DDSBOT_DOMAIN_ID in the environment overrides this

plant:
  clock: lockstep           # lockstep: as fast as possible, deterministic; realtime: 10 ms wall ticks
  lockstep_timeout_s: 5.0   # seconds a wheel may leave a tick unanswered (a paused graph does not count)
  command_timeout_s: 0.05   # realtime: a command older than this (sim time) applies 0 V
  ground_truth_substeps: 20
  noise:
    enabled: false
    power: 1.0e-4           # course §3.4: band-limited white noise power
    sample_time_s: 0.01
    seed: 1

controller:
  kp_v_s_per_rad: 2.0       # K*Kp = 4.4 >= 4: steady state within 20 % of the setpoint
  ki_v_per_rad: 0.0
  feedforward: false
  setpoint_timeout_s: 0.5
  setpoint_source: any      # any | wheel | body
  velocity_estimator: automatic   # the course's difference quotient here, edge timing on hardware

odometry:
  method: exact             # exact | euler

scenario:
  segments:
    # Course §3.5: the closed-loop velocity step, 0 -> 1 rad/s at t = 1 s.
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
  # Every run on the robot is kept: recorded into runs/robot/<run id> (from
  # the folder you launch in), the oldest removed past the budget.
  record: runs/robot
  record_budget_mib: 2048

# One process per service (plant or gateway, controllers, odometry, scenario).
services: services.yaml
