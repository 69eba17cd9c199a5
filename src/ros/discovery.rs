//! How far the node looks for peers, from the environment as rcl reads it:
//! `ROS_AUTOMATIC_DISCOVERY_RANGE` (`SUBNET`, `LOCALHOST`, `OFF`, `SYSTEM_DEFAULT`), the
//! deprecated `ROS_LOCALHOST_ONLY=1` (LOCALHOST when no range is set) and
//! `ROS_STATIC_PEERS` (`;`-separated addresses).

use thiserror::Error;

/// `ROS_AUTOMATIC_DISCOVERY_RANGE`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Range {
    /// Peers on the local subnet (the default).
    Subnet,
    /// Peers on this host only.
    Localhost,
    /// No automatic discovery, static peers only.
    Off,
    /// The middleware's own default (RustDDS: the subnet).
    SystemDefault,
}

impl Range {
    /// The value as `ROS_AUTOMATIC_DISCOVERY_RANGE` spells it.
    pub fn as_env(self) -> &'static str {
        match self {
            Range::Subnet => "SUBNET",
            Range::Localhost => "LOCALHOST",
            Range::Off => "OFF",
            Range::SystemDefault => "SYSTEM_DEFAULT",
        }
    }
}

/// The discovery settings of the environment.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Discovery {
    pub range: Range,
    /// `ROS_STATIC_PEERS`, in order, blanks dropped.
    pub static_peers: Vec<String>,
}

/// A discovery variable the node cannot honour.
#[derive(Debug, Error, PartialEq, Eq)]
pub enum DiscoveryError {
    #[error(
        "ROS_AUTOMATIC_DISCOVERY_RANGE='{0}': expected SUBNET, LOCALHOST, OFF or SYSTEM_DEFAULT"
    )]
    InvalidRange(String),
    #[error(
        "ROS_AUTOMATIC_DISCOVERY_RANGE=OFF (static peers only) is not supported: RustDDS \
         always discovers automatically; use LOCALHOST to stay on this host"
    )]
    OffUnsupported,
}

/// The settings from the variables' values (`None`: unset), as rcl reads them: an empty
/// value counts as unset, and `ROS_LOCALHOST_ONLY=1` means LOCALHOST only when no range is
/// given.
pub fn from_env(
    range: Option<&str>,
    localhost_only: Option<&str>,
    static_peers: Option<&str>,
) -> Result<Discovery, DiscoveryError> {
    let range = match range.map(str::trim).filter(|r| !r.is_empty()) {
        Some("SUBNET") => Range::Subnet,
        Some("LOCALHOST") => Range::Localhost,
        Some("OFF") => return Err(DiscoveryError::OffUnsupported),
        Some("SYSTEM_DEFAULT") => Range::SystemDefault,
        Some(other) => return Err(DiscoveryError::InvalidRange(other.to_string())),
        None if localhost_only.map(str::trim) == Some("1") => Range::Localhost,
        None => Range::Subnet,
    };
    let static_peers = static_peers
        .unwrap_or("")
        .split(';')
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .map(str::to_string)
        .collect();
    Ok(Discovery {
        range,
        static_peers,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_follow_rcl() {
        let range = |r, l| from_env(r, l, None).map(|d| d.range);
        assert_eq!(range(None, None), Ok(Range::Subnet));
        assert_eq!(range(Some(""), None), Ok(Range::Subnet));
        assert_eq!(range(Some("LOCALHOST"), None), Ok(Range::Localhost));
        assert_eq!(
            range(Some("SYSTEM_DEFAULT"), None),
            Ok(Range::SystemDefault)
        );
        assert_eq!(range(None, Some("1")), Ok(Range::Localhost));
        assert_eq!(range(None, Some("0")), Ok(Range::Subnet));
        assert_eq!(range(Some("SUBNET"), Some("1")), Ok(Range::Subnet));
        assert_eq!(
            range(Some("OFF"), None),
            Err(DiscoveryError::OffUnsupported)
        );
        let bad = range(Some("localhost"), None).unwrap_err();
        assert!(bad.to_string().contains("'localhost'"), "{bad}");
    }

    #[test]
    fn static_peers_are_split_on_semicolons() {
        let d = from_env(None, None, Some(" 10.0.0.2; ;uav3.local ")).unwrap();
        assert_eq!(d.static_peers, ["10.0.0.2", "uav3.local"]);
        assert!(from_env(None, None, Some(""))
            .unwrap()
            .static_peers
            .is_empty());
    }
}
