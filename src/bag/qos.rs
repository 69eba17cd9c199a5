//! The QoS a topic was offered with, as a bag records it; apart from the writer so the
//! metadata, the scripted bags and the replay need not depend on it.

/// The QoS a topic was offered with (the part rosbag2 replays).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Qos {
    pub reliable: bool,
    pub transient_local: bool,
    pub depth: u32,
}

impl Qos {
    /// Reliable, transient local, depth 1: the latched plan, path and markers.
    pub const LATCHED: Qos = Qos {
        reliable: true,
        transient_local: true,
        depth: 1,
    };
    /// Reliable, volatile, depth 10.
    pub const VOLATILE: Qos = Qos {
        reliable: true,
        transient_local: false,
        depth: 10,
    };

    /// The one-profile YAML list rosbag2 stores (policies spelled as Jazzy does).
    pub fn yaml(&self) -> String {
        let infinite = "\n    sec: 9223372036\n    nsec: 854775807";
        format!(
            "- history: keep_last\n  depth: {}\n  reliability: {}\n  durability: {}\n  \
             deadline:{infinite}\n  lifespan:{infinite}\n  liveliness: automatic\n  \
             liveliness_lease_duration:{infinite}\n  avoid_ros_namespace_conventions: false\n",
            self.depth,
            if self.reliable {
                "reliable"
            } else {
                "best_effort"
            },
            if self.transient_local {
                "transient_local"
            } else {
                "volatile"
            },
        )
    }
}
