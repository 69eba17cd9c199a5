# Random benchmark scenario 54 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 270.0
    source_xy_m: [289.1, -210.8]
    destination_xy_m: [232.8, -394.2]
    eavesdroppers_xy_m: [76.4, -243.9, -304.7, 844.4]
    start_xy_m: [-648.7, -396.0]
    final_xy_m: [469.9, 649.6]
    source_power_avg_dbm: 9.0
    relay_power_avg_dbm: 25.4
