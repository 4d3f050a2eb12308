# Course §3.3: the open-loop step experiment, recorded for identification.
#   ddsbot launch config/experiments/open_loop_step.yaml --out runs/step
#   ddsbot sysid runs/step/recording.mat
# 0 V, then 3 V on both motors from 1 s to 3 s, then 0 V: the voltage goes
# straight to the motors (the controllers pass it through, with no velocity
# loop), so when the run ends, is interrupted or a process dies, the wheels
# fall back to 0 V as in any run. Add --mode hardware to step the real robot.
mode: simulated
robot: ../robot.yaml

dds:
  domain_id: 19

plant:
  clock: lockstep
  # The simulated robot's true motors differ from robot.yaml's model, as a
  # real robot's do: identification has something to find. (sysid should
  # report these, within its uncertainty.)
  true_motors:
    left: { gain_rad_per_v_s: 2.05, sigma_per_s: 4.6 }
    right: { gain_rad_per_v_s: 2.35, sigma_per_s: 5.4 }
  noise:
    enabled: true           # course §3.4's measurement noise
    power: 1.0e-4
    sample_time_s: 0.01

scenario:
  segments:
    - { type: voltage, duration_s: 1.0, voltage_v: 0.0 }
    - { type: voltage, duration_s: 2.0, voltage_v: 3.0 }
    - { type: voltage, duration_s: 1.0, voltage_v: 0.0 }

run:
  duration_s: 4.0

services: ../services.yaml
