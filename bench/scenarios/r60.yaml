# Random benchmark scenario 60 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 120.0
    source_xy_m: [995.4, -184.7]
    destination_xy_m: [-143.7, -862.6]
    eavesdroppers_xy_m: [90.1, -503.9]
    start_xy_m: [-299.8, -662.2]
    final_xy_m: [713.1, 205.0]
    source_power_avg_dbm: 23.7
    relay_power_avg_dbm: 7.7
