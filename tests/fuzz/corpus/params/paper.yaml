# The paper's Section IV scenario as a ROS 2 parameter file for the relay_planner node.
#
# Doubles are written with a decimal point: to ROS 2 `300` is an integer, which an rclcpp
# node that declares the parameter as a double rejects. `.inf` for a peak power means
# "no per-slot cap".
/**:
  ros__parameters:
    # Mission timing
    horizon_s: 300.0                      # s: mission duration T, a whole number (>= 2) of slots
    slot_s: 1.0                           # s: slot length delta_t

    # Radio
    altitude_m: 100.0                     # m: UAV flight altitude H
    bandwidth_hz: 1.0e+6                  # Hz: channel bandwidth B
    noise_power_dbm: -110.0               # dBm: receiver noise power sigma^2
    reference_gain_db: -50.0              # dB: channel power gain beta0 at 1 m
    ground_path_loss_constant: 0.001      # linear: ground S->E path-loss constant K (>= 0)
    ground_path_loss_exponent: 3.0        # ground S->E path-loss exponent alpha (> 0)
    source_power_avg_dbm: 10.0            # dBm: source average power budget P_bar_s (10 mW)
    relay_power_avg_dbm: 10.0             # dBm: relay average power budget P_bar_r (10 mW)
    source_power_peak_dbm: .inf           # dBm: per-slot source power cap; .inf = no cap
    relay_power_peak_dbm: .inf            # dBm: per-slot relay power cap; .inf = no cap

    # Airframe (fixed-wing propulsion model)
    v_max_mps: 40.0                       # m/s: speed limit V_max
    a_max_mps2: 5.0                       # m/s^2: acceleration limit a_max
    c1: 0.000926                          # W s^3/m^3: propulsion coefficient c1 (parasitic power)
    c2: 2250.0                            # W m/s: propulsion coefficient c2 (induced power)
    gravity_mps2: 9.8                     # m/s^2: gravity g in the propulsion model

    # Geometry, ground plane [x, y]
    start_xy_m: [-900.0, -200.0]          # m: UAV start point q0
    final_xy_m: [900.0, -200.0]           # m: UAV final point qF, within v_max_mps * horizon_s of q0
    source_xy_m: [-750.0, 0.0]            # m: source S
    destination_xy_m: [750.0, 0.0]        # m: destination D
    eavesdroppers_xy_m: [300.0, -300.0]   # m: eavesdroppers E_k, flat [x1, y1, x2, y2, ...], at least one

    # Algorithm 1
    tolerance: 1.0e-5                     # stop when the relative SEE gain falls below epsilon
    max_iterations: 200                   # integer >= 1: outer-iteration cap
    subslots: 100                         # integer >= 1: sub-slots per slot (eta) for rounding the schedule
    multi_start: false                    # try several initial trajectories (1 and 2 laps per circle, straight), keep the best
    joint_step: true                      # after (P1.1) and (P1.2.2), one joint power+trajectory SCA step instead of (P1.3.2) alone
    replan_threshold_m: 10.0              # m: a ground node or eavesdropper moving farther than this triggers a replan
    min_replan_interval_s: 5.0            # s: shortest time between two replan requests
    frame_id: map                         # frame of every published position (header.frame_id)
    replan_max_iterations: 5              # integer >= 1: outer-iteration cap of a (warm-started) replan
    anytime: true                         # a quick plan within a slot of start-up and of each trigger, then improved plans until converged
