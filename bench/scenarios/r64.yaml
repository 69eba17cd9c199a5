# Random benchmark scenario 64 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 360.0
    source_xy_m: [-980.0, -173.3]
    destination_xy_m: [-912.0, -953.7]
    eavesdroppers_xy_m: [-412.1, 951.3]
    start_xy_m: [-767.7, -338.3]
    final_xy_m: [-476.7, -399.9]
    source_power_avg_dbm: 25.9
    relay_power_avg_dbm: 21.3
