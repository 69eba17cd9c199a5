# Random benchmark scenario 20 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 150.0
    source_xy_m: [-543.5, -966.8]
    destination_xy_m: [82.3, -164.2]
    eavesdroppers_xy_m: [-722.7, 253.6]
    start_xy_m: [679.1, 106.0]
    final_xy_m: [300.4, 922.6]
    source_power_avg_dbm: 15.4
    relay_power_avg_dbm: 8.0
