# Setpoint for one slot of a relay plan, published at the start of the slot.

# stamp: start of the slot (mission clock); frame_id: the planning frame (e.g. "map").
std_msgs/Header header
# Plan this setpoint belongs to.
uint32 plan_id
# 1-based slot index in the mission.
uint32 slot
# Waypoint at the end of the slot, m; z = flight altitude.
geometry_msgs/Point position
# Velocity at the end of the slot, m/s.
geometry_msgs/Vector3 velocity
# Acceleration applied during the slot, m/s^2.
geometry_msgs/Vector3 acceleration
# Source transmit power during the slot, W.
float64 source_power_w
# Relay transmit power during the slot, W.
float64 relay_power_w
# Share of the slot spent receiving from the source (lambda); the rest forwards to the destination.
float64 receive_fraction
