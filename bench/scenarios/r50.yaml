# Random benchmark scenario 50 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 380.0
    source_xy_m: [885.2, -833.6]
    destination_xy_m: [363.3, -958.0]
    eavesdroppers_xy_m: [-524.0, -245.5]
    start_xy_m: [886.8, 189.3]
    final_xy_m: [152.5, 987.7]
    source_power_avg_dbm: 5.4
    relay_power_avg_dbm: 22.4
