# Random benchmark scenario 23 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 70.0
    source_xy_m: [66.8, 699.6]
    destination_xy_m: [391.2, -386.6]
    eavesdroppers_xy_m: [911.1, -238.8, 624.1, 323.5, -790.2, -716.2]
    start_xy_m: [-332.8, -477.1]
    final_xy_m: [-916.8, 185.4]
    source_power_avg_dbm: 23.6
    relay_power_avg_dbm: 4.9
