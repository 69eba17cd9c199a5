# Random benchmark scenario 31 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 110.0
    source_xy_m: [135.3, 423.7]
    destination_xy_m: [362.3, 118.3]
    eavesdroppers_xy_m: [-943.4, 878.1]
    start_xy_m: [-629.5, 468.5]
    final_xy_m: [977.0, 976.8]
    source_power_avg_dbm: 27.3
    relay_power_avg_dbm: 19.7
