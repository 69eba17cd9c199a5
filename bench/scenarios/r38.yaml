# Random benchmark scenario 38 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 330.0
    source_xy_m: [326.8, -601.1]
    destination_xy_m: [683.6, -517.8]
    eavesdroppers_xy_m: [935.9, -574.6]
    start_xy_m: [71.7, 740.8]
    final_xy_m: [442.2, -81.2]
    source_power_avg_dbm: 10.9
    relay_power_avg_dbm: 6.3
