# Random benchmark scenario 56 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 380.0
    source_xy_m: [-299.7, 980.0]
    destination_xy_m: [502.5, 51.5]
    eavesdroppers_xy_m: [-157.4, -141.5, 784.6, -271.6]
    start_xy_m: [118.4, -244.2]
    final_xy_m: [727.2, 730.1]
    source_power_avg_dbm: 0.9
    relay_power_avg_dbm: 7.1
