# duo-controller defaults (installed as /etc/duo/duo-controller.yaml). Every key is listed
# with its built-in default; unknown keys are refused. docs/control.md explains each gain.
# The robot's mass, inertia, wheels, torque limit and joint names are not here: they come from
# the robot description (/etc/duo/robot.yaml, --robot-description). `duo-controller
# --print-config` prints the effective values of both.
controller:
  kind: mrac              # mrac | model (--controller overrides)
  partner: ""             # the other agent; "" = the other of left/right
  require_partner: true   # stop when the partner's controller_status goes silent
  rate_hz: 100            # the control loop (wheel_torque), 10-1000
  status_rate_hz: 10      # controller_status, at most rate_hz
  realtime_priority: 0    # SCHED_FIFO priority of the loop thread, 1-99; 0 = normal
  point_offset: 0.0       # [m] the model's pose point P0 ahead of the wheel axle midpoint
  net_length: 0.0         # [m] the net this robot carries (the mission's preflight); 0 = not set

tracking:                 # Eq. 19
  k1: 3.0                 # [1/s]
  k2: 60.0                # [1/m^2]
  k3: 5.0                 # [1/s]

mrac:                     # Eqs. 21-26; [nu channel, omega channel]
  k: [8.0, 8.0]           # reference model bandwidth K [1/s]
  q: [1.0, 1.0]           # Q of the Lyapunov equation
  gamma_x: [200.0, 200.0]
  gamma_m: [50.0, 5.0]
  gamma_b: [400.0, 400.0]
  bound_x: 20.0
  bound_m: 1.0            # at most 1
  bound_b: 10.0
  sigma: 0.1              # sigma-modification leak [1/s]

model:
  velocity_feedback: [0.0, 0.0]   # 0 = the paper's Eq. 18 exactly
  rolling_resistance: 0.03        # C_rr per wheel fed forward (the simulator's); 0 = none

safety:
  pose_timeout: 0.1       # [s]
  velocity_timeout: 0.1   # [s]
  partner_timeout: 0.3    # [s]
  tracking_error_max: 0.2 # [m]
  max_start_delay: 120.0  # [s] plans starting later than this are refused
  clock_jump: 0.1         # [s] wall-clock step that invalidates the running plan
  hold_time: 2.0          # [s] holding the final pose before zero torque
  max_plan_points: 20000  # a plan with more points in a trajectory is refused

velocity:
  source: odom            # odom (twist) | joint_states (the description's wheel joints)
