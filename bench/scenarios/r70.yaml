# Random benchmark scenario 70 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 220.0
    source_xy_m: [366.2, -219.3]
    destination_xy_m: [176.0, -58.2]
    eavesdroppers_xy_m: [-624.7, -644.0, -52.6, 818.9, -729.4, 985.4]
    start_xy_m: [-901.6, 110.8]
    final_xy_m: [695.0, -547.3]
    source_power_avg_dbm: 8.3
    relay_power_avg_dbm: 19.1
