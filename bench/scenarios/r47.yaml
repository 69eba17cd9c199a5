# Random benchmark scenario 47 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 100.0
    source_xy_m: [-441.8, -985.4]
    destination_xy_m: [235.5, -912.8]
    eavesdroppers_xy_m: [-857.4, 401.4, -664.8, 271.4, 80.4, -9.5]
    start_xy_m: [83.3, -543.4]
    final_xy_m: [-214.0, -825.1]
    source_power_avg_dbm: 0.9
    relay_power_avg_dbm: 12.4
