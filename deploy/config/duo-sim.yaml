# duo-sim's defaults (docs/simulator.md explains every value and where it comes from). The
# robot's body, wheels and servos are not here: they are the robot description's
# (deploy/config/robot.yaml, --robot-description FILE). This file holds what only a simulation
# needs. Every key is optional; an unknown key is an error. `duo-sim --print-config` prints the
# effective values with their units and rules.
physics:
  step: 0.001                 # fixed physics step [s] (1 kHz)
  gravity: 9.81               # for the floor's normal loads [m/s^2]
  velocity_iterations: 8      # Box2D solver iterations per step
  position_iterations: 3
  wall_thickness: 0.5         # the closed border outside the map [m]
  robot:                      # tyres and body surface (the paper gives none)
    traction_friction: 1.0    # tyre grip, longitudinal
    lateral_friction: 1.0     # tyre grip, sideways (the no-side-slip constraint)
    rolling_resistance: 0.03  # C_rr per wheel
    body_friction: 0.5        # body against walls and objects
  net:                        # Table I
    link_length: 0.1          # nominal [m]
    link_width: 0.01          # [m]
    link_mass: 0.002          # [kg]
    joint_damping: 0.001      # [N m s/rad]
    floor_friction: 0.2       # mu1 = mu2
  objects:
    default_mass: 0.025       # [kg], when the scenario gives none
    floor_friction: 0.5
    contact_friction: 0.5
rates:                        # [Hz of simulated time]
  pose: 100                   # /duo/<robot>/pose
  objects: 10                 # /duo/sim/objects
  trace: 50                   # --trace FILE
threads:                      # SCHED_FIFO priorities (0: normal scheduling); refused: one warning
  servos: 45                  # the emulated servos' answering threads (the bridge's cycle: 40)
  physics: 30                 # the paced physics loop (never at --speed max)
lidar:                        # each robot's emulated LDS-01 on a pty (<pty-dir>/<robot>-lidar)
  enabled: true
  rpm: 300                    # a revolution every 60/rpm s (5 Hz)
  range_noise: 0.01           # [m] standard deviation of the Gaussian range noise
  dropout: 0                  # probability that a reading is no return
  seed: 1                     # of the noise and the dropouts (a run is repeatable)
