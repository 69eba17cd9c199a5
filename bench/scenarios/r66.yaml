# Random benchmark scenario 66 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 100.0
    source_xy_m: [997.7, 748.8]
    destination_xy_m: [441.4, -926.4]
    eavesdroppers_xy_m: [940.3, 123.7]
    start_xy_m: [512.9, 724.3]
    final_xy_m: [-182.1, -258.0]
    source_power_avg_dbm: 20.3
    relay_power_avg_dbm: 23.8
