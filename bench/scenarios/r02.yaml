# Random benchmark scenario 2 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 370.0
    source_xy_m: [358.8, -579.6]
    destination_xy_m: [-497.0, 959.8]
    eavesdroppers_xy_m: [610.3, 999.3, 275.4, 446.2]
    start_xy_m: [114.9, -415.8]
    final_xy_m: [-85.1, 752.9]
    source_power_avg_dbm: 21.1
    relay_power_avg_dbm: 17.3
