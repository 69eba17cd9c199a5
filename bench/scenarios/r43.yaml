# Random benchmark scenario 43 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 100.0
    source_xy_m: [505.2, 41.6]
    destination_xy_m: [464.9, 713.0]
    eavesdroppers_xy_m: [434.5, -385.9, -516.0, 433.9]
    start_xy_m: [380.9, -199.9]
    final_xy_m: [28.2, 696.9]
    source_power_avg_dbm: 12.6
    relay_power_avg_dbm: 14.7
