# Random benchmark scenario 15 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 90.0
    source_xy_m: [518.2, 444.7]
    destination_xy_m: [-629.0, 260.2]
    eavesdroppers_xy_m: [-372.9, 176.2]
    start_xy_m: [-417.9, -370.8]
    final_xy_m: [-478.3, -874.2]
    source_power_avg_dbm: 12.3
    relay_power_avg_dbm: 26.9
