# Random benchmark scenario 19 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 70.0
    source_xy_m: [-150.5, -747.4]
    destination_xy_m: [-169.4, -245.6]
    eavesdroppers_xy_m: [325.2, 549.8]
    start_xy_m: [85.9, 323.1]
    final_xy_m: [869.3, 367.5]
    source_power_avg_dbm: 11.9
    relay_power_avg_dbm: 7.6
