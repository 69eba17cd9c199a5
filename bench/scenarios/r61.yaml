# Random benchmark scenario 61 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 330.0
    source_xy_m: [571.8, 389.7]
    destination_xy_m: [-270.2, 504.8]
    eavesdroppers_xy_m: [752.4, -834.5, -471.6, -146.2, 733.5, -378.4]
    start_xy_m: [649.6, 47.5]
    final_xy_m: [55.1, -493.9]
    source_power_avg_dbm: 16.7
    relay_power_avg_dbm: 7.6
