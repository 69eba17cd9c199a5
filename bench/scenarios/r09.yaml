# Random benchmark scenario 9 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 140.0
    source_xy_m: [91.6, -54.0]
    destination_xy_m: [-737.6, 196.3]
    eavesdroppers_xy_m: [9.4, -831.1, -679.8, -729.3, -388.0, -175.9]
    start_xy_m: [40.1, -606.6]
    final_xy_m: [-971.7, -787.7]
    source_power_avg_dbm: 26.6
    relay_power_avg_dbm: 1.5
