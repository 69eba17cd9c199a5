# Random benchmark scenario 45 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 230.0
    source_xy_m: [534.0, 727.3]
    destination_xy_m: [160.7, -293.1]
    eavesdroppers_xy_m: [-667.3, 60.8, -263.0, -566.4]
    start_xy_m: [109.3, -85.4]
    final_xy_m: [615.5, 603.5]
    source_power_avg_dbm: 24.2
    relay_power_avg_dbm: 12.5
