# Random benchmark scenario 48 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 110.0
    source_xy_m: [-117.7, 245.1]
    destination_xy_m: [-656.9, -670.8]
    eavesdroppers_xy_m: [9.7, -325.8, 967.1, 311.2]
    start_xy_m: [-815.2, -311.3]
    final_xy_m: [495.7, -739.4]
    source_power_avg_dbm: 28.2
    relay_power_avg_dbm: 25.9
