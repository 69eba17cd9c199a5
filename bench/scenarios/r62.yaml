# Random benchmark scenario 62 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 350.0
    source_xy_m: [-419.7, 476.9]
    destination_xy_m: [738.2, -584.1]
    eavesdroppers_xy_m: [181.1, -674.0, -382.1, -469.0]
    start_xy_m: [744.5, -506.4]
    final_xy_m: [835.2, 201.7]
    source_power_avg_dbm: 10.1
    relay_power_avg_dbm: 9.5
