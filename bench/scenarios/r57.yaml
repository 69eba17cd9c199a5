# Random benchmark scenario 57 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 170.0
    source_xy_m: [-18.9, -212.8]
    destination_xy_m: [995.0, -685.4]
    eavesdroppers_xy_m: [-621.0, -937.9]
    start_xy_m: [963.7, -766.2]
    final_xy_m: [-204.9, -85.3]
    source_power_avg_dbm: 10.4
    relay_power_avg_dbm: 15.5
