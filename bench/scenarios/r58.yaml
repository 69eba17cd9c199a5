# Random benchmark scenario 58 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 120.0
    source_xy_m: [-167.3, -357.6]
    destination_xy_m: [795.0, -806.6]
    eavesdroppers_xy_m: [523.5, 317.8, 254.7, -800.9]
    start_xy_m: [653.5, -618.6]
    final_xy_m: [595.5, 719.7]
    source_power_avg_dbm: 10.2
    relay_power_avg_dbm: 5.4
