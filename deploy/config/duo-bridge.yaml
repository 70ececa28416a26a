# duo-bridge defaults (docs/hardware_bridge.md explains each number and where it comes from).
# --port and --baud on the command line override port and baud.
bridge:
  port: /dev/ttyUSB0
  baud: 1000000              # the TurtleBot3's Dynamixel bus rate
  low_latency: true          # ASYNC_LOW_LATENCY and the FTDI latency timer at 1 ms
  cycle_rate: 500            # [Hz] bus exchange and joint_states
  odom_rate: 100             # [Hz]
  status_rate: 10            # [Hz]
  command_timeout: 0.050     # [s] without wheel_torque -> zero current
  reply_margin: 0.0015       # [s] added to each exchange's wire time (USB latency)
  max_missed_cycles: 25      # unanswered cycles in a row (50 ms) before reopening the port
  reconnect_backoff_min: 0.1 # [s]
  reconnect_backoff_max: 2.0 # [s]
  reboot_on_hardware_error: true
  max_reboots: 3             # per servo, then stay in fault (wheels off) for a human
  health_period: 0.1         # [s] hardware error, bus watchdog, voltage, temperature
  realtime_priority: 40      # SCHED_FIFO priority of the 500 Hz thread (0: normal scheduling)
  servos:
    torque_constant: 1.304348 # [N·m/A] XM430-W210: 3.0 N·m stall / 2.3 A stall at 12 V
    max_current: 2.3         # [A] the stall current; also held to the servo's Current Limit
    bus_watchdog: 0.1        # [s] the servos stop by themselves 100 ms after the bridge dies
    model_number: 1030       # XM430-W210
    init_retries: 2
    left:  {id: 1, joint: left_wheel, reverse: false}
    right: {id: 2, joint: right_wheel, reverse: true}   # mounted mirrored: Drive Mode bit 0
  odometry:
    wheel_radius: 0.033      # [m] TurtleBot3 Waffle Pi
    wheel_separation: 0.287  # [m]
