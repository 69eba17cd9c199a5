# Random benchmark scenario 42 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 80.0
    source_xy_m: [-859.5, 845.1]
    destination_xy_m: [128.8, -227.5]
    eavesdroppers_xy_m: [600.4, 918.9, -42.7, -956.1]
    start_xy_m: [-731.4, -789.7]
    final_xy_m: [-816.3, 69.5]
    source_power_avg_dbm: 7.6
    relay_power_avg_dbm: 29.2
