# Random benchmark scenario 13 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 350.0
    source_xy_m: [-646.1, 38.7]
    destination_xy_m: [-110.8, 54.5]
    eavesdroppers_xy_m: [593.4, 632.3]
    start_xy_m: [-537.3, 907.3]
    final_xy_m: [757.2, 291.4]
    source_power_avg_dbm: 12.2
    relay_power_avg_dbm: 23.5
