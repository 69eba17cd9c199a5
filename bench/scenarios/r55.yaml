# Random benchmark scenario 55 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 140.0
    source_xy_m: [-110.3, -249.7]
    destination_xy_m: [-6.2, -881.7]
    eavesdroppers_xy_m: [475.8, 599.3, -325.1, -404.1]
    start_xy_m: [-548.3, 382.3]
    final_xy_m: [763.7, 763.6]
    source_power_avg_dbm: 28.4
    relay_power_avg_dbm: 15.3
