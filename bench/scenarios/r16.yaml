# Random benchmark scenario 16 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 220.0
    source_xy_m: [-170.9, -969.1]
    destination_xy_m: [-807.1, -954.0]
    eavesdroppers_xy_m: [-812.3, 122.4, -370.1, -87.9, 309.4, 230.3]
    start_xy_m: [-367.9, -568.7]
    final_xy_m: [-74.7, 958.2]
    source_power_avg_dbm: 26.4
    relay_power_avg_dbm: 20.6
