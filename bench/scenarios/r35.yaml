# Random benchmark scenario 35 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 230.0
    source_xy_m: [551.6, 432.8]
    destination_xy_m: [-726.6, 357.0]
    eavesdroppers_xy_m: [-272.5, 301.8, 230.5, 78.2]
    start_xy_m: [213.5, 409.6]
    final_xy_m: [-693.8, -712.0]
    source_power_avg_dbm: 23.9
    relay_power_avg_dbm: 24.0
