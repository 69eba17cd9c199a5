# Random benchmark scenario 46 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 60.0
    source_xy_m: [-511.4, -897.8]
    destination_xy_m: [503.5, -662.0]
    eavesdroppers_xy_m: [824.3, -830.9]
    start_xy_m: [718.3, -620.0]
    final_xy_m: [302.4, -37.1]
    source_power_avg_dbm: 8.7
    relay_power_avg_dbm: 5.1
