# Random benchmark scenario 69 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 110.0
    source_xy_m: [-447.1, -562.3]
    destination_xy_m: [-319.6, -814.3]
    eavesdroppers_xy_m: [124.5, 648.3]
    start_xy_m: [379.4, -72.0]
    final_xy_m: [-304.6, 567.9]
    source_power_avg_dbm: 4.1
    relay_power_avg_dbm: 4.5
