# Random benchmark scenario 17 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 380.0
    source_xy_m: [362.8, 847.5]
    destination_xy_m: [-221.9, 894.1]
    eavesdroppers_xy_m: [-884.7, 430.3]
    start_xy_m: [-437.1, -338.9]
    final_xy_m: [454.3, 538.3]
    source_power_avg_dbm: 27.5
    relay_power_avg_dbm: 8.9
