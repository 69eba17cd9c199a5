# Random benchmark scenario 3 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 70.0
    source_xy_m: [695.6, -262.3]
    destination_xy_m: [-77.9, -818.6]
    eavesdroppers_xy_m: [108.9, 734.5, 12.7, 500.3, -482.7, -160.1]
    start_xy_m: [25.9, 610.3]
    final_xy_m: [151.0, 531.7]
    source_power_avg_dbm: 24.5
    relay_power_avg_dbm: 28.9
