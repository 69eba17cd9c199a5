# Random benchmark scenario 10 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 280.0
    source_xy_m: [292.5, 869.1]
    destination_xy_m: [890.1, -948.8]
    eavesdroppers_xy_m: [-344.5, -392.7, 827.9, -4.9]
    start_xy_m: [143.2, 609.9]
    final_xy_m: [-692.2, 39.2]
    source_power_avg_dbm: 13.0
    relay_power_avg_dbm: 10.1
