# Random benchmark scenario 40 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 330.0
    source_xy_m: [-621.4, 896.0]
    destination_xy_m: [966.1, -939.0]
    eavesdroppers_xy_m: [296.4, 827.3, -425.8, -269.5]
    start_xy_m: [-46.9, -79.6]
    final_xy_m: [-453.8, -291.6]
    source_power_avg_dbm: 29.5
    relay_power_avg_dbm: 3.2
