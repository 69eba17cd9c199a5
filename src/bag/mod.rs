//! Offline rosbag2 replay: the same [`crate::engine`] the node runs, driven by a bag.
//!
//! - [`reader`] opens a bag (a folder with `metadata.yaml`, or a single `.mcap` / `.db3`
//!   file) in either storage ([`reader_mcap`], [`reader_sqlite`]), with rosbag2's zstd
//!   file or message compression and MCAP's lz4 / zstd chunks.
//! - [`writer`] writes rosbag2 bags as Jazzy does (MCAP, or SQLite3 for inputs).
//! - [`replay`](mod@replay) feeds the messages to the engine in log-time order on the bag's clock, runs
//!   solves inline (so outputs never depend on wall time) and records what the node would
//!   publish.
//! - [`make`] writes scripted input bags (a walking eavesdropper, static positions).
//! - Below them: [`storage`] and [`qos`] (a bag's storage plugin, a topic's QoS),
//!   [`limits`] (how much memory a read may take), [`decompress`] (a zstd file as a
//!   bounded stream), `sink` (what a read keeps), [`metadata`] (`metadata.yaml`)
//!   and [`error`].

pub mod decompress;
pub mod error;
pub mod limits;
pub mod make;
pub mod metadata;
pub mod qos;
pub mod reader;
pub mod reader_mcap;
pub mod reader_sqlite;
pub mod replay;
mod sink;
pub mod storage;
pub mod writer;

pub use error::BagError;
pub use qos::Qos;
pub use reader::{open, open_topics, Bag};
pub use replay::{replay, ReplayOptions, ReplaySummary};
pub use storage::Storage;
pub use writer::BagWriter;

/// One topic of a bag.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TopicInfo {
    pub name: String,
    /// `pkg/msg/Type`.
    pub type_name: String,
    /// `cdr` for ROS 2 bags.
    pub serialization_format: String,
}

/// One stored message (CDR with its 4-byte encapsulation header).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RawMessage {
    pub topic: String,
    pub log_time_ns: u64,
    pub data: Vec<u8>,
}
