# Random benchmark scenario 24 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 240.0
    source_xy_m: [-409.4, -428.8]
    destination_xy_m: [-732.0, -222.8]
    eavesdroppers_xy_m: [259.6, 694.6, -40.0, -154.7, -658.2, 32.4]
    start_xy_m: [-370.7, -710.5]
    final_xy_m: [-943.2, -766.6]
    source_power_avg_dbm: 20.0
    relay_power_avg_dbm: 21.1
