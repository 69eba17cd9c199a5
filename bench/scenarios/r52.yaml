# Random benchmark scenario 52 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 250.0
    source_xy_m: [-704.7, 880.6]
    destination_xy_m: [-959.4, 217.0]
    eavesdroppers_xy_m: [-237.7, 250.7, 174.5, -807.5]
    start_xy_m: [-112.3, -863.5]
    final_xy_m: [-229.6, -452.6]
    source_power_avg_dbm: 23.1
    relay_power_avg_dbm: 21.8
