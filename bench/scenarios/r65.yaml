# Random benchmark scenario 65 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 60.0
    source_xy_m: [-587.5, -884.7]
    destination_xy_m: [-542.2, -900.5]
    eavesdroppers_xy_m: [870.3, 922.0, -87.7, 351.7, 32.3, 234.8]
    start_xy_m: [-746.1, 748.4]
    final_xy_m: [-541.2, 389.5]
    source_power_avg_dbm: 2.0
    relay_power_avg_dbm: 3.1
