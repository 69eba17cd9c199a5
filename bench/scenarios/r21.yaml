# Random benchmark scenario 21 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 390.0
    source_xy_m: [509.1, -365.0]
    destination_xy_m: [315.7, -977.2]
    eavesdroppers_xy_m: [-58.9, 940.4, 17.2, -698.3, 812.1, -201.9]
    start_xy_m: [902.0, -535.0]
    final_xy_m: [658.1, -312.6]
    source_power_avg_dbm: 6.0
    relay_power_avg_dbm: 10.8
