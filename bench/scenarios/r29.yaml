# Random benchmark scenario 29 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 400.0
    source_xy_m: [33.4, -151.1]
    destination_xy_m: [296.5, -879.9]
    eavesdroppers_xy_m: [448.9, -979.0, 403.4, -738.8, 288.7, -170.8]
    start_xy_m: [702.7, -34.2]
    final_xy_m: [-976.5, 514.5]
    source_power_avg_dbm: 19.1
    relay_power_avg_dbm: 19.8
