# Random benchmark scenario 63 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 130.0
    source_xy_m: [322.0, -188.0]
    destination_xy_m: [-151.4, -76.5]
    eavesdroppers_xy_m: [351.3, 951.4, 511.3, -94.2]
    start_xy_m: [138.8, -283.5]
    final_xy_m: [521.3, -227.3]
    source_power_avg_dbm: 10.5
    relay_power_avg_dbm: 7.5
