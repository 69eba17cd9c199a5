//! The bond a nav2 lifecycle manager watches: `bond/msg/Status` on `bond` (relative, so in
//! the node's namespace, as nav2_util's `createBond`), id = the node's name, a unique
//! instance id, `active: true` every heartbeat period while the node is active and one
//! `active: false` as it leaves active (bondcpp's `breakBond`, which nav2's `destroyBond`
//! runs on deactivate).

use std::time::Duration;

use ros2_client::Publisher;
use sha2::{Digest, Sha256};

use crate::msgs::bond::Status;
use crate::msgs::std_msgs::Header;
use crate::msgs::Time;

/// Heartbeat period: nav2_util's `bond_heartbeat_period` default (bondcpp's own default,
/// `DEFAULT_HEARTBEAT_PERIOD`, is 1 s; nav2's lifecycle manager also beats at 0.1 s).
pub const HEARTBEAT_PERIOD: Duration = Duration::from_millis(100);

/// The timeout the node announces: nav2_util's `setHeartbeatTimeout(4.0)`, bondcpp's
/// `DEFAULT_HEARTBEAT_TIMEOUT`.
pub const HEARTBEAT_TIMEOUT_S: f32 = 4.0;

/// bondcpp's publisher depth (`KeepLast(5)`, reliable, volatile).
pub const DEPTH: usize = 5;

/// A UUID-formatted instance id, unique per process and bond (bondcpp: `uuid_generate`).
pub fn instance_id(node: &str, salt: u64) -> String {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    let seed = format!("{node}/{}/{nanos}/{salt}", std::process::id());
    let h = Sha256::digest(seed.as_bytes());
    let hex: String = h.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!(
        "{}-{}-{}-{}-{}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// The heartbeat of one activation.
pub struct Bond {
    id: String,
    instance_id: String,
}

impl Bond {
    /// A new bond of the node named `node` (its name, not its namespace).
    pub fn new(node: &str, salt: u64) -> Self {
        Bond {
            id: node.to_string(),
            instance_id: instance_id(node, salt),
        }
    }

    pub fn status(&self, active: bool, stamp: Time) -> Status {
        Status {
            header: Header::new(stamp, ""),
            id: self.id.clone(),
            instance_id: self.instance_id.clone(),
            active,
            heartbeat_timeout: HEARTBEAT_TIMEOUT_S,
            heartbeat_period: HEARTBEAT_PERIOD.as_secs_f32(),
        }
    }

    /// One heartbeat (best effort: a failed write is not fatal).
    pub fn beat(&self, publisher: &Publisher<Status>, active: bool, stamp: Time) {
        drop(publisher.publish(self.status(active, stamp)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn instance_ids_are_uuid_shaped_and_differ() {
        let a = instance_id("relay_planner", 1);
        let b = instance_id("relay_planner", 2);
        assert_ne!(a, b);
        let lens: Vec<usize> = a.split('-').map(str::len).collect();
        assert_eq!(lens, [8, 4, 4, 4, 12]);
        let s = Bond::new("relay_planner", 0).status(true, Time::default());
        assert_eq!(s.id, "relay_planner");
        assert!(s.active && s.heartbeat_period == 0.1 && s.heartbeat_timeout == 4.0);
    }
}
