# Random benchmark scenario 14 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 170.0
    source_xy_m: [922.4, -296.1]
    destination_xy_m: [-686.5, 124.0]
    eavesdroppers_xy_m: [583.6, -566.9, 432.0, 111.6, 461.9, 139.7]
    start_xy_m: [-463.8, 111.5]
    final_xy_m: [-797.1, -472.6]
    source_power_avg_dbm: 28.6
    relay_power_avg_dbm: 5.1
