# Random benchmark scenario 34 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 220.0
    source_xy_m: [927.9, 921.0]
    destination_xy_m: [56.0, 736.6]
    eavesdroppers_xy_m: [-787.3, 218.7]
    start_xy_m: [-942.2, -518.2]
    final_xy_m: [-142.0, 711.0]
    source_power_avg_dbm: 3.8
    relay_power_avg_dbm: 6.3
