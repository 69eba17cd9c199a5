# Random benchmark scenario 1 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 130.0
    source_xy_m: [-361.0, 902.7]
    destination_xy_m: [294.4, 905.9]
    eavesdroppers_xy_m: [789.6, 243.0, 566.7, 95.6, 553.1, -18.2]
    start_xy_m: [-117.8, -994.9]
    final_xy_m: [-838.6, -425.5]
    source_power_avg_dbm: 2.9
    relay_power_avg_dbm: 0.3
