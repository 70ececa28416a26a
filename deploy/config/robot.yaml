# The robot: one file that every program reads (installed as /etc/duo/robot.yaml and given
# as --robot-description). These are the built-in defaults, a TurtleBot3 Waffle Pi as in the
# paper's lab; a deployment with another robot changes this file and nothing else.
# Frame: base_footprint, the wheel-axle midpoint on the floor, x forward, y to the left.
# docs/robot.md gives the source of every number. Unknown keys are refused.
robot:
  model: turtlebot3_waffle_pi
  mass: 1.43                  # m [kg], paper Table I
  inertia: 0.146              # J about the axle midpoint [kg m^2], Table I
  com_offset: 0.02            # d [m], centre of mass ahead of the axle midpoint, Table I
  footprint_back: -0.205      # [m] the Waffle Pi's 281 x 306 mm body around its axle
  footprint_front: 0.077      # [m]
  footprint_half_width: 0.153 # [m]
  radius: 0.21                # [m] circumscribed radius the planner keeps clear (scenario.md)
  wheel_radius: 0.033         # r [m], Table I and the TurtleBot3 spec
  wheel_separation: 0.287     # 2R [m], TurtleBot3 URDF and firmware (Table I rounds R to 0.144)
  left:  {servo_id: 1, joint: left_wheel, reverse: false}
  right: {servo_id: 2, joint: right_wheel, reverse: true}   # mounted mirrored: Drive Mode bit 0
  servo_model_number: 1030    # Dynamixel XM430-W210
  torque_constant: 1.3043478260869565  # [N m/A] XM430-W210: 3.0 N m stall / 2.3 A stall at 12 V
  max_current: 2.3            # [A] the stall current; the bridge never commands more
  torque_limit: 1.5           # [N m] per wheel, the most the controller commands
  scanner: {x: -0.064, y: 0.0, yaw: 0.0}   # LDS-01 (base_scan of the Waffle Pi URDF) [m, m, rad]
