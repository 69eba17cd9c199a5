# Random benchmark scenario 51 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 60.0
    source_xy_m: [944.9, -314.9]
    destination_xy_m: [472.5, 428.9]
    eavesdroppers_xy_m: [-805.8, 329.0]
    start_xy_m: [214.6, 5.2]
    final_xy_m: [324.3, -773.7]
    source_power_avg_dbm: 3.8
    relay_power_avg_dbm: 18.4
