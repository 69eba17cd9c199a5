# Random benchmark scenario 8 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 180.0
    source_xy_m: [-504.3, 242.1]
    destination_xy_m: [503.7, 912.7]
    eavesdroppers_xy_m: [515.3, -285.5]
    start_xy_m: [-373.1, 166.1]
    final_xy_m: [539.1, 899.9]
    source_power_avg_dbm: 14.8
    relay_power_avg_dbm: 21.6
