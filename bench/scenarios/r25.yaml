# Random benchmark scenario 25 of 70 (scripts/make_scenarios.py --seed 2026).
relay_planner:
  ros__parameters:
    horizon_s: 60.0
    source_xy_m: [683.8, -872.8]
    destination_xy_m: [-394.7, 64.3]
    eavesdroppers_xy_m: [220.0, -747.0, -30.9, 748.0, -853.7, -474.9]
    start_xy_m: [295.1, -304.4]
    final_xy_m: [819.0, -758.1]
    source_power_avg_dbm: 15.6
    relay_power_avg_dbm: 24.9
