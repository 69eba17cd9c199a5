# Random benchmark scenario 18 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 320.0
    source_xy_m: [-362.2, 805.9]
    destination_xy_m: [84.3, -315.0]
    eavesdroppers_xy_m: [-887.7, 994.3]
    start_xy_m: [237.9, -763.4]
    final_xy_m: [-748.6, -291.9]
    source_power_avg_dbm: 19.4
    relay_power_avg_dbm: 19.7
