# Random benchmark scenario 30 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 230.0
    source_xy_m: [-346.8, 559.5]
    destination_xy_m: [581.5, 29.9]
    eavesdroppers_xy_m: [260.3, -842.0, -624.7, 537.9]
    start_xy_m: [-688.3, 944.6]
    final_xy_m: [886.2, -587.3]
    source_power_avg_dbm: 20.2
    relay_power_avg_dbm: 21.2
