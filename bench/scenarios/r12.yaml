# Random benchmark scenario 12 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 390.0
    source_xy_m: [-562.6, 765.3]
    destination_xy_m: [789.2, -724.6]
    eavesdroppers_xy_m: [688.7, -220.1, 66.0, 736.1]
    start_xy_m: [-390.2, -311.9]
    final_xy_m: [-473.1, -4.8]
    source_power_avg_dbm: 23.4
    relay_power_avg_dbm: 12.5
