# Random benchmark scenario 37 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 70.0
    source_xy_m: [-398.7, 29.2]
    destination_xy_m: [776.1, -816.0]
    eavesdroppers_xy_m: [494.3, -690.0, -708.7, 16.5]
    start_xy_m: [626.9, -485.5]
    final_xy_m: [513.5, -672.4]
    source_power_avg_dbm: 5.7
    relay_power_avg_dbm: 24.5
