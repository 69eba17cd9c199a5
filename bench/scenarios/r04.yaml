# Random benchmark scenario 4 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 390.0
    source_xy_m: [773.6, -794.8]
    destination_xy_m: [244.6, -59.9]
    eavesdroppers_xy_m: [768.6, 699.3]
    start_xy_m: [253.3, -86.4]
    final_xy_m: [-61.2, 858.9]
    source_power_avg_dbm: 29.6
    relay_power_avg_dbm: 16.4
