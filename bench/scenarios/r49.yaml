# Random benchmark scenario 49 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 210.0
    source_xy_m: [645.5, -51.3]
    destination_xy_m: [386.9, 373.4]
    eavesdroppers_xy_m: [-648.6, 100.2]
    start_xy_m: [-997.0, -240.9]
    final_xy_m: [931.6, -4.0]
    source_power_avg_dbm: 12.6
    relay_power_avg_dbm: 17.0
