# Random benchmark scenario 44 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 170.0
    source_xy_m: [-123.0, 537.6]
    destination_xy_m: [176.7, 181.1]
    eavesdroppers_xy_m: [59.8, -2.1]
    start_xy_m: [-230.6, -931.9]
    final_xy_m: [-69.2, -719.4]
    source_power_avg_dbm: 7.2
    relay_power_avg_dbm: 15.6
