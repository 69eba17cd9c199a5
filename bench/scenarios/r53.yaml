# Random benchmark scenario 53 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 250.0
    source_xy_m: [-498.2, 479.3]
    destination_xy_m: [-179.1, -407.1]
    eavesdroppers_xy_m: [636.1, -796.7, -938.7, -573.3, -411.1, 957.4]
    start_xy_m: [-550.3, 384.7]
    final_xy_m: [-349.1, 600.2]
    source_power_avg_dbm: 6.9
    relay_power_avg_dbm: 3.9
