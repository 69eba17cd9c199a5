# Random benchmark scenario 67 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 180.0
    source_xy_m: [861.6, -170.7]
    destination_xy_m: [-700.9, 279.1]
    eavesdroppers_xy_m: [-670.0, -205.6]
    start_xy_m: [-863.0, 931.3]
    final_xy_m: [-174.8, -44.0]
    source_power_avg_dbm: 19.1
    relay_power_avg_dbm: 4.4
