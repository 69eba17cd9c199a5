# Random benchmark scenario 33 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 190.0
    source_xy_m: [163.5, 629.9]
    destination_xy_m: [725.9, 451.8]
    eavesdroppers_xy_m: [322.3, 364.1, 962.1, 232.8, 948.9, 191.7]
    start_xy_m: [-364.1, -320.8]
    final_xy_m: [-637.7, 977.7]
    source_power_avg_dbm: 25.9
    relay_power_avg_dbm: 5.2
