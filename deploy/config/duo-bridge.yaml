# duo-bridge defaults (docs/hardware_bridge.md explains each number and where it comes from).
# --port and --baud on the command line override port and baud. The robot's numbers (wheel
# radius and separation, servo IDs, joints, reverse flags, model, torque constant, current
# limit) are not here: they come from the robot description (--robot-description FILE,
# deploy/config/robot.yaml). `duo-bridge --print-config` shows both as the bridge uses them.
bridge:
  port: /dev/ttyUSB0
  baud: 1000000              # the TurtleBot3's Dynamixel bus rate
  low_latency: true          # ASYNC_LOW_LATENCY and the FTDI latency timer at 1 ms
  cycle_rate: 500            # [Hz] bus exchange and joint_states, in [10, 2000]
  odom_rate: 100             # [Hz], at most cycle_rate
  status_rate: 10            # [Hz], at most cycle_rate
  command_timeout: 0.050     # [s] without wheel_torque -> zero current; < servos.bus_watchdog
  reply_margin: 0.0015       # [s] added to each exchange's wire time (USB latency)
  max_missed_cycles: 25      # unanswered cycles in a row (50 ms) before reopening the port
  reconnect_backoff_min: 0.1 # [s]
  reconnect_backoff_max: 2.0 # [s], at least reconnect_backoff_min
  reboot_on_hardware_error: true
  max_reboots: 3             # per servo, then stay in fault (wheels off) for a human
  health_period: 0.1         # [s] hardware error, bus watchdog, voltage, temperature
  realtime_priority: 40      # SCHED_FIFO priority of the 500 Hz thread (0: normal scheduling)
  servos:
    bus_watchdog: 0.1        # [s] the servos stop by themselves 100 ms after the bridge dies
    init_retries: 2          # retries of each start-up exchange on a timeout
