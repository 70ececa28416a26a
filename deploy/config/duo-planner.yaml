# duo-planner: the planning service on /duo/plan (installed as /etc/duo/duo-planner.yaml).
workers: 0              # planning workers; 0 = cores - 1, at least 1
queue_limit: 8          # requests that may wait beyond the running ones; more get "busy"
progress_rate_hz: 10    # progress messages per request, at most
limits:                 # a request beyond any of these gets an error reply
  max_grid_cells: 4000000     # 100 m x 100 m at 5 cm
  max_objects: 1000
  max_obstacles: 10000
  max_N: 2000
  max_iterations: 64
  max_planning_time_s: 120
