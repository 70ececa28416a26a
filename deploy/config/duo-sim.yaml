# duo-sim's defaults (docs/simulator.md explains every value and where it comes from).
# Every key is optional; an unknown key is an error.
physics:
  step: 0.001                 # fixed physics step [s] (1 kHz)
  gravity: 9.81               # for the floor's normal loads [m/s^2]
  velocity_iterations: 8      # Box2D solver iterations per step
  position_iterations: 3
  wall_thickness: 0.5         # the closed border outside the map [m]
  robot:                      # TurtleBot3 Waffle Pi; Table I of the paper
    mass: 1.43                # m [kg]
    inertia: 0.146            # J [kg m^2]
    wheel_radius: 0.033       # r [m]
    wheel_separation: 0.288   # 2R [m] (Table I: R = 0.144)
    com_offset: 0.02          # d [m], CoM ahead of the wheel axle
    footprint_back: -0.205    # footprint in the body frame, axle at 0 [m]
    footprint_front: 0.077
    footprint_half_width: 0.153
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
