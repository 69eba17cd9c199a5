# A relay plan: trajectory, powers and receive/forward schedule for the remaining slots.

# stamp: when the plan was published; frame_id: the planning frame.
std_msgs/Header header
# Increases with every plan published by the node.
uint32 plan_id
# Start of slot 1 of the mission.
builtin_interfaces/Time mission_start
# Slot length, s.
float64 slot_s
# Mission slot index of slots[0] (1-based).
uint32 first_slot
# One setpoint per remaining slot.
SlotSetpoint[] slots
# Secrecy energy efficiency of the planned slots, bit/J.
float64 see_bits_per_joule
# Secrecy bits the planned slots deliver, bit.
float64 secrecy_bits
# Propulsion energy of the planned slots, J.
float64 energy_j
# Secure bits held by the relay before first_slot, bit.
float64 buffered_bits_at_start
# Outer iterations of Algorithm 1 on the mission's slots (for a plan first climbed on a
# coarser slot grid, those of its finish on the mission's slots).
uint32 iterations
# Wall time of the solve, s.
float64 solve_time_s
# Why this plan was made, e.g. "startup", "eavesdroppers moved 212.4 m", "parameter v_max_mps", "service".
string trigger
# "ok", or why the plan is kept (e.g. "replan failed: ...; keeping plan 3").
string status
# The mission flown before first_slot, across plans (every setpoint sent, as the model
# evaluated it for the plan it came from): slots flown, secrecy bits delivered, propulsion
# energy, their SEE, and the mean transmit powers (at most the average budgets).
uint32 flown_slots
float64 flown_secrecy_bits
float64 flown_energy_j
float64 flown_see_bits_per_joule
float64 flown_mean_source_power_w
float64 flown_mean_relay_power_w
