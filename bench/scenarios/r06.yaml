# Random benchmark scenario 6 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 390.0
    source_xy_m: [853.9, -280.1]
    destination_xy_m: [-600.3, 385.3]
    eavesdroppers_xy_m: [22.5, 652.3, 115.7, 814.5]
    start_xy_m: [-366.7, 833.6]
    final_xy_m: [-803.3, 378.7]
    source_power_avg_dbm: 23.6
    relay_power_avg_dbm: 15.5
