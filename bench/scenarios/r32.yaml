# Random benchmark scenario 32 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 270.0
    source_xy_m: [-312.9, -364.4]
    destination_xy_m: [-40.6, -23.4]
    eavesdroppers_xy_m: [677.9, -926.6, -733.5, -38.6]
    start_xy_m: [-492.3, 509.9]
    final_xy_m: [-602.5, -452.7]
    source_power_avg_dbm: 25.3
    relay_power_avg_dbm: 12.0
