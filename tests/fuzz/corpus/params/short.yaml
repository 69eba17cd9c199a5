# A short scenario for the bag tests: T = 40 s, a few outer iterations.
/**:
  ros__parameters:
    horizon_s: 40.0
    start_xy_m: [-400.0, -200.0]
    final_xy_m: [400.0, -200.0]
    source_xy_m: [-300.0, 0.0]
    destination_xy_m: [300.0, 0.0]
    eavesdroppers_xy_m: [100.0, -200.0]
    max_iterations: 20
    min_replan_interval_s: 0.0
