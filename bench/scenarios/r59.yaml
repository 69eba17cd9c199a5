# Random benchmark scenario 59 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 110.0
    source_xy_m: [-307.1, -701.2]
    destination_xy_m: [-67.5, 709.6]
    eavesdroppers_xy_m: [836.3, 101.5, 507.2, -738.1]
    start_xy_m: [371.5, -153.9]
    final_xy_m: [983.1, -116.4]
    source_power_avg_dbm: 1.8
    relay_power_avg_dbm: 14.3
