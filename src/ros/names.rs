//! The node's topic names, once. The node resolves the relative ones in its namespace (as
//! rclcpp does, so `-r __ns:=/uav1` moves `relay/plan` to `/uav1/relay/plan`); bags made and
//! replayed offline use them as resolved in the root namespace.

macro_rules! relative_topics {
    ($($(#[$doc:meta])* $rel:ident, $root:ident = $name:literal;)*) => {$(
        $(#[$doc])*
        pub const $rel: &str = $name;
        /// As resolved in the root namespace.
        pub const $root: &str = concat!("/", $name);
    )*};
}

relative_topics! {
    /// In: the source's position (`geometry_msgs/msg/PointStamped`).
    SOURCE, SOURCE_IN_ROOT = "relay/source";
    /// In: the destination's position (`geometry_msgs/msg/PointStamped`).
    DESTINATION, DESTINATION_IN_ROOT = "relay/destination";
    /// In: one pose per eavesdropper (`geometry_msgs/msg/PoseArray`).
    EAVESDROPPERS, EAVESDROPPERS_IN_ROOT = "relay/eavesdroppers";
    /// In (optional): the UAV's odometry (`nav_msgs/msg/Odometry`).
    ODOMETRY, ODOMETRY_IN_ROOT = "relay/uav/odometry";
    /// Out: the plan in force (`relay_planner/msg/RelayPlan`).
    PLAN, PLAN_IN_ROOT = "relay/plan";
    /// Out: one setpoint per slot (`relay_planner/msg/SlotSetpoint`).
    SETPOINT, SETPOINT_IN_ROOT = "relay/setpoint";
    /// Out: the planned path (`nav_msgs/msg/Path`).
    PATH, PATH_IN_ROOT = "relay/path";
    /// Out: S, D, eavesdroppers and the schedule-coloured path (`visualization_msgs/msg/MarkerArray`).
    MARKERS, MARKERS_IN_ROOT = "relay/markers";
}

/// Out: `diagnostic_msgs/msg/DiagnosticArray`, absolute as diagnostic_updater's.
pub const DIAGNOSTICS: &str = "/diagnostics";
/// In (with `use_sim_time`): `rosgraph_msgs/msg/Clock`, absolute as rcl's.
pub const CLOCK: &str = "/clock";
/// The replan service, private to the node (`std_srvs/srv/Trigger`).
pub const REPLAN_SERVICE: &str = "~/replan";

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros_args::resolve_topic;

    #[test]
    fn relative_names_follow_the_namespace() {
        assert_eq!(PLAN_IN_ROOT, "/relay/plan");
        assert_eq!(
            resolve_topic(PLAN, "/uav1", "relay_planner").unwrap(),
            "/uav1/relay/plan"
        );
        assert_eq!(
            resolve_topic(PLAN, "/", "relay_planner").unwrap(),
            PLAN_IN_ROOT
        );
        assert_eq!(
            resolve_topic(DIAGNOSTICS, "/uav1", "relay_planner").unwrap(),
            "/diagnostics"
        );
        assert_eq!(
            resolve_topic(REPLAN_SERVICE, "/uav1", "relay_planner").unwrap(),
            "/uav1/relay_planner/replan"
        );
    }
}
