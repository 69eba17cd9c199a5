# Random benchmark scenario 22 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 350.0
    source_xy_m: [97.6, -51.9]
    destination_xy_m: [577.3, 161.2]
    eavesdroppers_xy_m: [-683.4, -178.9, 787.6, 900.9, 404.7, 590.7]
    start_xy_m: [-654.9, -401.9]
    final_xy_m: [93.4, -470.0]
    source_power_avg_dbm: 21.4
    relay_power_avg_dbm: 3.0
