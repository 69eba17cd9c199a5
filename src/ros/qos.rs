//! The QoS of the node's own topics: reliable outputs (transient local where a late joiner
//! needs the current value) and best-effort inputs, which match reliable and best-effort
//! publishers alike.

use ros2_client::qos::{Durability, History, Reliability, WhenFull};
use ros2_client::QosProfile;

/// Reliable, with `durability`, keeping the last `depth` samples.
pub(super) const fn reliable(durability: Durability, depth: usize) -> QosProfile {
    QosProfile {
        reliability: Reliability::Reliable {
            when_full: WhenFull::DEFAULT,
        },
        durability,
        history: History::KeepLast { depth },
        ..QosProfile::subscription_default()
    }
}

/// The input topics' QoS: ros2-client's subscription default (best effort), depth 10.
pub(super) const INPUT_QOS: QosProfile = QosProfile {
    history: History::KeepLast { depth: 10 },
    ..QosProfile::subscription_default()
};
