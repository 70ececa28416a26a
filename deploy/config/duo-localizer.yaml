# duo-localizer defaults (docs/localization.md explains each setting). --robot and --port on the
# command line override robot and port. The scanner's mount pose is not here: it comes from the
# robot description (--robot-description FILE, deploy/config/robot.yaml, its scanner section).
# `duo-localizer --print-config` shows both as the localiser uses them.
localizer:
  robot: left  # which robot (--robot) (one of left, right)
  port: /dev/ttyUSB0  # the LDS-01's serial device (--port) (not empty)
  tracking:  # when a match is good, when the robot is lost
    min_quality: 0.7  # a scan match of lower quality (fraction of readings on the map) is rejected (in [0, 1])
    start_quality: 0.7  # the coarse search at the start must reach this quality (in [0, 1])
    max_behind_walls: 0.02  # a match with a larger fraction of readings ending inside obstacles is rejected (in [0, 1])
    lost_after: 1  # rejected scan matches for this long: lost (the pose stops) [s] (in (0, 10])
    max_jump: 0.2  # a good match this far from where the odometry puts the robot: lost [m] (in (0, 5])
    max_heading_jump: 0.35  # a good match this far in heading from the odometry's: lost [rad] (in (0, 3.2])
    relocalise_scans: 3  # consecutive good matches that agree with the odometry before the pose resumes (in [1, 50])
    consistent_position: 0.05  # two relocalisation matches agree when this close, after the odometry's motion [m] (in (0, 1])
    consistent_heading: 0.05  # two relocalisation matches agree when this close in heading [rad] (in (0, 1])
    min_beams: 60  # a revolution with fewer usable readings is rejected (in [3, 360])
    other_robot_timeout: 0.5  # the other robot's pose is used while younger than this [s] (in (0, 10])
  matcher:  # scan matching on the map's distance field
    loss: huber  # robust loss of each point's distance: huber or cauchy
    loss_scale: 0.03  # the loss is quadratic up to about this residual, robust beyond [m] (in (0, 1])
    outlier_gate: 0.25  # a point whose residual stays beyond this is dropped from the fit [m] (in (0, 5])
    initial_gate: 1  # the gate of the first iteration; it halves each iteration down to outlier_gate [m] (in (0, 5])
    inlier_band: 0.05  # a point within this of the map counts as matched (the quality) [m] (in (0, 1])
    max_iterations: 40  # Levenberg-Marquardt iterations at most (in [1, 1000])
    step_tolerance: 1e-05  # a step smaller than this (in m and rad) has converged [m] (in (0, 0.1])
    min_sigma: 0.005  # floor of the residual scale the covariance is scaled by [m] (in (0, 1])
    min_points: 20  # fewer points in the fit than this: no match (in [3, 1e+05])
    scan:  # a revolution turned into points
      decimation: 1  # keep every k-th reading (1: all 360) (in [1, 90])
      undistort: true  # move each reading by the robot's odometry motion between its instant and the revolution's end
      other_robot_margin: 0.05  # beams within the other robot's radius plus this are dropped [m] (in [0, 1])
    coarse:  # the coarse search at the start and on relocalisation
      window_xy: 0.3  # searched either side of the centre pose, in x and in y [m] (in [0, 5])
      window_phi: 0.5235987755982988  # searched either side of the centre heading [rad] (in [0, 3.141592653589793])
      step_xy: 0.05  # spacing of the candidate grid [m] (in (0, 1])
      step_phi: 0.017453292519943295  # spacing of the candidate headings [rad] (in (0, 0.5])
      sigma: 0.05  # width of each point's likelihood exp(-d^2 / (2 sigma^2)) on the distance field [m] (in (0, 1])
      decimation: 4  # every k-th point scores a candidate (the refinement uses all) (in [1, 90])
      refine: 5  # best candidates refined by the matcher (in [1, 100])
      separation: 0.1  # refined candidates at least this far apart in position, or 3 heading steps [m] (in [0, 5])
  filter:  # the fusion of scan matches with wheel odometry
    odom_position_noise: 0.03  # wheel odometry's position error per metre driven (1 sigma) [m/m] (in (0, 1])
    odom_heading_noise: 0.03  # wheel odometry's heading error per radian turned (1 sigma) [rad/rad] (in (0, 1])
    odom_heading_drift: 0.02  # wheel odometry's heading error per metre driven (1 sigma) [rad/m] (in (0, 1])
    match_position_std: 0.005  # a scan match's position is never trusted more than this (1 sigma) [m] (in (0, 1])
    match_heading_std: 0.004  # a scan match's heading is never trusted more than this (1 sigma) [rad] (in (0, 1])
    blend_time: 0.2  # a correction reaches the published pose over this time (0: at once) [s] (in [0, 2])
  publish_rate: 100  # the pose's rate; it is published on odometry samples, so at most theirs (100 Hz) [Hz] (in [30, 500])
  status_rate: 2  # the status topic's rate [Hz] (in [0.1, 50])
