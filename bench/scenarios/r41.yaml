# Random benchmark scenario 41 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 150.0
    source_xy_m: [119.3, 939.3]
    destination_xy_m: [-88.0, 217.1]
    eavesdroppers_xy_m: [-903.5, 396.4, -347.5, -490.3, -842.3, -62.9]
    start_xy_m: [651.9, 50.8]
    final_xy_m: [60.6, -803.4]
    source_power_avg_dbm: 8.3
    relay_power_avg_dbm: 1.1
