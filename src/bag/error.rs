//! Typed errors of bag reading, writing and replay; each names the file, topic or value,
//! its cause its source (printed after it by [`crate::error_chain::Chain`]).

use std::path::PathBuf;

use thiserror::Error;

use crate::msgs::MsgError;
use crate::params::ParamsError;

/// Why a bag could not be read, written or replayed.
#[derive(Debug, Error)]
pub enum BagError {
    #[error("{path}: no such file or folder")]
    NotFound { path: PathBuf },
    #[error("{path}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: invalid metadata.yaml: {reason}")]
    Metadata { path: PathBuf, reason: String },
    #[error("{path}: unknown storage '{storage}' (expected mcap or sqlite3)")]
    UnknownStorage { path: PathBuf, storage: String },
    #[error("{path}: unsupported: {what}")]
    Unsupported { path: PathBuf, what: String },
    #[error("{path}: corrupt: {what}")]
    Corrupt { path: PathBuf, what: String },
    #[error("{path}: {what} (limit {limit})")]
    OverLimit {
        path: PathBuf,
        what: String,
        limit: String,
    },
    #[error("{path}: topic {topic}: message {index}: {what} (limit {limit} bytes)")]
    MessageOverLimit {
        path: PathBuf,
        topic: String,
        index: usize,
        what: String,
        limit: u64,
    },
    #[error("{path}: not a readable MCAP file")]
    Mcap {
        path: PathBuf,
        #[source]
        source: mcap::McapError,
    },
    #[error("{path}: not a readable rosbag2 SQLite3 file")]
    Sqlite {
        path: PathBuf,
        #[source]
        source: rusqlite::Error,
    },
    #[error("{path}: zstd decompression of {what} failed")]
    Decompress {
        path: PathBuf,
        what: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: topic {topic} has type '{found}', expected '{expected}'")]
    TopicType {
        path: PathBuf,
        topic: String,
        expected: &'static str,
        found: String,
    },
    #[error("{path}: topic {topic}: serialization format '{found}', expected 'cdr'")]
    Serialization {
        path: PathBuf,
        topic: String,
        found: String,
    },
    #[error("{path}: topic {topic}: message {index} (log time {log_time_ns} ns)")]
    Decode {
        path: PathBuf,
        topic: String,
        index: usize,
        log_time_ns: u64,
        #[source]
        source: MsgError,
    },
    #[error("{path}: topic {topic}: cannot encode")]
    Encode {
        path: PathBuf,
        topic: String,
        #[source]
        source: MsgError,
    },
    #[error("{path}: writing MCAP")]
    McapWrite {
        path: PathBuf,
        #[source]
        source: mcap::McapError,
    },
    #[error("{path}: already exists; choose another output")]
    Exists { path: PathBuf },
    #[error("{path}: another run is writing this output now; choose another output")]
    InUse { path: PathBuf },
    #[error("interrupted by {signal}: the partial output was removed")]
    Interrupted { signal: &'static str },
    #[error("invalid topic remap '{0}' (expected FROM:=TO)")]
    Remap(String),
    #[error(transparent)]
    Params(#[from] ParamsError),
    /// JSON or YAML that could not be written (`what`: of what).
    #[error("cannot serialize {what}")]
    Serialize {
        what: String,
        #[source]
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    #[error("{0}")]
    Other(String),
}

/// A closure turning an I/O error into [`BagError::Io`] for `path`.
pub(crate) fn io(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> BagError {
    let path = path.into();
    move |source| BagError::Io { path, source }
}
