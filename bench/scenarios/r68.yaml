# Random benchmark scenario 68 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 60.0
    source_xy_m: [-425.1, 561.8]
    destination_xy_m: [592.5, -140.5]
    eavesdroppers_xy_m: [926.7, -76.0, -698.5, -357.3, -409.8, 773.1]
    start_xy_m: [-67.4, -845.9]
    final_xy_m: [-218.2, -850.6]
    source_power_avg_dbm: 29.8
    relay_power_avg_dbm: 11.0
