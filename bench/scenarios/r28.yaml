# Random benchmark scenario 28 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 200.0
    source_xy_m: [-336.5, -713.1]
    destination_xy_m: [544.8, -464.2]
    eavesdroppers_xy_m: [-83.9, -197.5]
    start_xy_m: [99.5, -341.7]
    final_xy_m: [-180.7, -810.0]
    source_power_avg_dbm: 23.0
    relay_power_avg_dbm: 14.8
