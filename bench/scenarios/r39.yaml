# Random benchmark scenario 39 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 250.0
    source_xy_m: [258.7, -119.0]
    destination_xy_m: [895.9, 213.2]
    eavesdroppers_xy_m: [757.4, -577.9]
    start_xy_m: [-768.3, -842.4]
    final_xy_m: [429.6, 244.4]
    source_power_avg_dbm: 4.7
    relay_power_avg_dbm: 5.2
