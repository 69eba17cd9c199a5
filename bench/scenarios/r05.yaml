# Random benchmark scenario 5 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 310.0
    source_xy_m: [339.5, -384.7]
    destination_xy_m: [599.6, 3.8]
    eavesdroppers_xy_m: [609.8, -196.1]
    start_xy_m: [-411.3, -461.9]
    final_xy_m: [-933.8, 311.3]
    source_power_avg_dbm: 17.9
    relay_power_avg_dbm: 13.7
