# Random benchmark scenario 11 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 200.0
    source_xy_m: [357.0, -861.0]
    destination_xy_m: [-201.7, -609.0]
    eavesdroppers_xy_m: [-909.5, 89.5]
    start_xy_m: [-96.4, 509.4]
    final_xy_m: [-622.9, 421.9]
    source_power_avg_dbm: 26.3
    relay_power_avg_dbm: 3.9
