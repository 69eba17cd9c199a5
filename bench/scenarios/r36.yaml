# Random benchmark scenario 36 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 90.0
    source_xy_m: [603.7, 730.8]
    destination_xy_m: [-439.3, -401.3]
    eavesdroppers_xy_m: [-721.6, 926.2, -286.7, -85.4]
    start_xy_m: [386.0, 502.7]
    final_xy_m: [359.9, -172.2]
    source_power_avg_dbm: 18.7
    relay_power_avg_dbm: 27.4
