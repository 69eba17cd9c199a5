# Random benchmark scenario 26 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 350.0
    source_xy_m: [835.4, -309.8]
    destination_xy_m: [-861.9, 950.9]
    eavesdroppers_xy_m: [555.9, -469.4, -547.9, -350.0, 123.2, -354.6]
    start_xy_m: [314.1, -13.6]
    final_xy_m: [-372.6, -607.0]
    source_power_avg_dbm: 13.9
    relay_power_avg_dbm: 26.0
