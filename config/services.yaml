# The graph's services, shared by sim.yaml, hardware.yaml and the experiments
# (`services: services.yaml`): one process each. Each mode needs exactly one
# clock, the service whose end is the run's end.
- { name: plant, executable: ddsbot-plant, only_in_mode: simulated, clock: true }
- { name: controller_left, executable: ddsbot-wheel-controller, args: [--wheel, left], control_path: true,
    restart: on-failure, max_restarts: 3, backoff_s: 0.2 }
- { name: controller_right, executable: ddsbot-wheel-controller, args: [--wheel, right], control_path: true,
    restart: on-failure, max_restarts: 3, backoff_s: 0.2 }
- { name: odometry, executable: ddsbot-odometry, restart: on-failure }
- { name: scenario, executable: ddsbot-scenario, control_path: true }   # the controllers need its references on time
# Hardware mode: the serial gateway to the Arduino takes the plant's place
# (its port and rate: the robot file's hardware block, config/robot.yaml).
- { name: gateway, executable: ddsbot-serial-gateway, only_in_mode: hardware, clock: true }
