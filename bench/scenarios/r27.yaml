# Random benchmark scenario 27 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 280.0
    source_xy_m: [517.7, -299.8]
    destination_xy_m: [663.2, 179.7]
    eavesdroppers_xy_m: [-691.2, 486.1, 472.2, -137.4]
    start_xy_m: [671.3, -359.9]
    final_xy_m: [682.4, -111.1]
    source_power_avg_dbm: 4.4
    relay_power_avg_dbm: 18.8
