# Random benchmark scenario 7 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 340.0
    source_xy_m: [843.9, -633.9]
    destination_xy_m: [-148.4, 455.9]
    eavesdroppers_xy_m: [297.1, 806.5, -806.7, 495.1]
    start_xy_m: [-707.3, 833.0]
    final_xy_m: [-815.7, -97.5]
    source_power_avg_dbm: 16.4
    relay_power_avg_dbm: 25.1
