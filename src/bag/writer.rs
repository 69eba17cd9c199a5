//! Writing rosbag2 bags as Jazzy does: a folder with `metadata.yaml` (version 9) and one
//! storage file, MCAP (profile `ros2`, `ros2msg` schemas, `cdr` messages with the 4-byte
//! header, `offered_qos_profiles` channel metadata) or SQLite3 (Jazzy's schema 4).
//!
//! The folder is written as `OUT.partial/` and renamed to `OUT` by [`BagWriter::finish`], so
//! an interrupted write never leaves a bag that looks complete.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use rusqlite::Connection;

use super::error::{io, BagError};
use super::metadata::{self, BagInfo, FileInfo, StartingTime, TopicMetadata, TopicWithCount};
use crate::msgs::{full_definition, type_hash, RosMessage};

// At their old paths too (`bag::writer::Qos`, `bag::writer::Storage`).
pub use super::qos::Qos;
pub use super::storage::Storage;

/// rosbag2 compression (format zstd) of a written bag.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Compression {
    /// No rosbag2 compression (MCAP chunks may still be compressed).
    #[default]
    None,
    /// The storage file is compressed whole (`bag_0.mcap.zstd`).
    File,
    /// Every message is compressed.
    Message,
}

/// MCAP chunk compression.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum ChunkCompression {
    None,
    Lz4,
    #[default]
    Zstd,
}

/// How to write a bag.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WriterOptions {
    pub storage: Storage,
    pub compression: Compression,
    pub chunk_compression: ChunkCompression,
}

impl Default for WriterOptions {
    fn default() -> Self {
        WriterOptions {
            storage: Storage::Mcap,
            compression: Compression::None,
            chunk_compression: ChunkCompression::Zstd,
        }
    }
}

enum Backend {
    Mcap(Box<mcap::Writer<BufWriter<File>>>),
    Sqlite(Connection),
}

struct Topic {
    name: String,
    type_name: String,
    qos: Qos,
    /// MCAP channel id or SQLite topic id.
    id: u16,
    count: u64,
}

/// A rosbag2 bag being written.
pub struct BagWriter {
    out: PathBuf,
    file: PathBuf,
    options: WriterOptions,
    backend: Backend,
    topics: Vec<Topic>,
    bounds: Option<(u64, u64)>,
    /// The partial folder and its lock, held until the bag is complete.
    guard: PartialGuard,
}

/// The lock on a partial folder (see [`claim_partial`]). Dropped before the bag is complete
/// (an error, a signal), it removes the folder: an unfinished bag leaves nothing behind.
struct PartialGuard {
    partial: PathBuf,
    lock: Option<File>,
}

impl Drop for PartialGuard {
    fn drop(&mut self) {
        if self.lock.is_some() {
            let _ = std::fs::remove_dir_all(&self.partial);
        }
    }
}

/// The lock file inside a partial folder, locked by the run writing it.
const LOCK_FILE: &str = ".relay_planner.lock";

/// Makes `partial` ours: refused while another run holds its lock; a partial folder left by
/// an interrupted run (its lock free) is removed and started afresh.
fn claim_partial(out: &Path, partial: &Path) -> Result<File, BagError> {
    let in_use = || BagError::InUse {
        path: out.to_path_buf(),
    };
    let lock_path = partial.join(LOCK_FILE);
    if partial.exists() {
        if let Ok(f) = File::open(&lock_path) {
            if matches!(f.try_lock(), Err(std::fs::TryLockError::WouldBlock)) {
                return Err(in_use());
            }
        }
        std::fs::remove_dir_all(partial).map_err(io(partial))?;
    }
    if let Some(parent) = partial.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(io(parent))?;
    }
    // Only one run creates the folder; a second one starting at the same moment is refused.
    match std::fs::create_dir(partial) {
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => return Err(in_use()),
        r => r.map_err(io(partial))?,
    }
    let lock = File::create(&lock_path).map_err(io(&lock_path))?;
    match lock.try_lock() {
        Ok(()) => Ok(lock),
        Err(std::fs::TryLockError::WouldBlock) => Err(in_use()),
        Err(std::fs::TryLockError::Error(e)) => Err(io(&lock_path)(e)),
    }
}

/// `OUT.partial`, where `OUT` is written until it is complete.
pub fn partial_path(out: &Path) -> PathBuf {
    let mut name = out.file_name().unwrap_or_default().to_os_string();
    name.push(".partial");
    out.with_file_name(name)
}

impl BagWriter {
    /// Starts the bag `out` (which must not exist) in `out.partial/`.
    pub fn create(out: &Path, options: WriterOptions) -> Result<Self, BagError> {
        if out.exists() {
            return Err(BagError::Exists {
                path: out.to_path_buf(),
            });
        }
        let partial = partial_path(out);
        let lock = claim_partial(out, &partial)?;
        let stem = out
            .file_name()
            .and_then(|n| n.to_str())
            .filter(|n| !n.is_empty())
            .unwrap_or("bag");
        let file = partial.join(format!("{stem}_0.{}", options.storage.extension()));
        let backend = match options.storage {
            Storage::Mcap => {
                let f = File::create(&file).map_err(io(&file))?;
                let compression = match options.chunk_compression {
                    ChunkCompression::None => None,
                    ChunkCompression::Lz4 => Some(mcap::Compression::Lz4),
                    ChunkCompression::Zstd => Some(mcap::Compression::Zstd),
                };
                let w = mcap::WriteOptions::new()
                    .profile("ros2")
                    .library("relay_planner")
                    .compression(compression)
                    .compression_threads(0)
                    .create(BufWriter::new(f))
                    .map_err(|source| BagError::McapWrite {
                        path: file.clone(),
                        source,
                    })?;
                Backend::Mcap(Box::new(w))
            }
            Storage::Sqlite3 => {
                let sql = |source| BagError::Sqlite {
                    path: file.clone(),
                    source,
                };
                let db = Connection::open(&file).map_err(sql)?;
                db.execute_batch(SQLITE_SCHEMA).map_err(sql)?;
                Backend::Sqlite(db)
            }
        };
        Ok(BagWriter {
            out: out.to_path_buf(),
            file,
            options,
            backend,
            topics: Vec::new(),
            bounds: None,
            guard: PartialGuard {
                partial,
                lock: Some(lock),
            },
        })
    }

    /// Where the bag is written until [`Self::finish`].
    pub fn partial(&self) -> &Path {
        &self.guard.partial
    }

    /// Adds a topic of a registered message type (its schema from
    /// [`crate::msgs::full_definition`]).
    pub fn add_topic(&mut self, name: &str, type_name: &str, qos: Qos) -> Result<(), BagError> {
        if self.topics.iter().any(|t| t.name == name) {
            return Ok(());
        }
        let definition = full_definition(type_name).ok_or_else(|| {
            BagError::Other(format!(
                "topic {name}: no message definition for {type_name}"
            ))
        })?;
        let qos_yaml = qos.yaml();
        let id = match &mut self.backend {
            Backend::Mcap(w) => {
                let err = |source| BagError::McapWrite {
                    path: self.file.clone(),
                    source,
                };
                let schema = w
                    .add_schema(type_name, "ros2msg", definition.as_bytes())
                    .map_err(err)?;
                let meta = BTreeMap::from([("offered_qos_profiles".to_string(), qos_yaml)]);
                w.add_channel(schema, name, "cdr", &meta).map_err(err)?
            }
            Backend::Sqlite(db) => {
                let id = self.topics.len() as u16 + 1;
                let sql = |source| BagError::Sqlite {
                    path: self.file.clone(),
                    source,
                };
                let hash = type_hash::rihs01(type_name).unwrap_or_default();
                db.execute(
                    "INSERT INTO topics VALUES (?1, ?2, ?3, 'cdr', ?4, ?5)",
                    rusqlite::params![id, name, type_name, qos_yaml, hash],
                )
                .map_err(sql)?;
                db.execute(
                    "INSERT INTO message_definitions (topic_type, encoding, \
                     encoded_message_definition, type_description_hash) VALUES (?1, 'ros2msg', ?2, ?3)",
                    rusqlite::params![type_name, definition, hash],
                )
                .map_err(sql)?;
                id
            }
        };
        self.topics.push(Topic {
            name: name.to_string(),
            type_name: type_name.to_string(),
            qos,
            id,
            count: 0,
        });
        Ok(())
    }

    /// Writes one CDR message (with its encapsulation header) on an added topic.
    pub fn write_raw(
        &mut self,
        topic: &str,
        log_time_ns: u64,
        data: &[u8],
    ) -> Result<(), BagError> {
        let Some(t) = self.topics.iter_mut().find(|t| t.name == topic) else {
            return Err(BagError::Other(format!("topic {topic} was not added")));
        };
        let compressed;
        let data = if self.options.compression == Compression::Message {
            compressed = zstd::encode_all(data, 0).map_err(io(&self.file))?;
            compressed.as_slice()
        } else {
            data
        };
        match &mut self.backend {
            Backend::Mcap(w) => {
                let header = mcap::records::MessageHeader {
                    channel_id: t.id,
                    sequence: u32::try_from(t.count).unwrap_or(u32::MAX),
                    log_time: log_time_ns,
                    publish_time: log_time_ns,
                };
                w.write_to_known_channel(&header, data)
                    .map_err(|source| BagError::McapWrite {
                        path: self.file.clone(),
                        source,
                    })?;
            }
            Backend::Sqlite(db) => {
                let time = i64::try_from(log_time_ns).unwrap_or(i64::MAX);
                db.prepare_cached(
                    "INSERT INTO messages (topic_id, timestamp, data) VALUES (?1, ?2, ?3)",
                )
                .and_then(|mut s| s.execute(rusqlite::params![t.id, time, data]))
                .map_err(|source| BagError::Sqlite {
                    path: self.file.clone(),
                    source,
                })?;
            }
        }
        t.count += 1;
        self.bounds = Some(match self.bounds {
            None => (log_time_ns, log_time_ns),
            Some((a, b)) => (a.min(log_time_ns), b.max(log_time_ns)),
        });
        Ok(())
    }

    /// Encodes and writes a typed message.
    pub fn write<M: RosMessage>(
        &mut self,
        topic: &str,
        log_time_ns: u64,
        msg: &M,
    ) -> Result<(), BagError> {
        let data = msg.encode_cdr().map_err(|source| BagError::Encode {
            path: self.file.clone(),
            topic: topic.to_string(),
            source,
        })?;
        self.write_raw(topic, log_time_ns, &data)
    }

    /// Messages written so far.
    pub fn message_count(&self) -> u64 {
        self.topics.iter().map(|t| t.count).sum()
    }

    /// Closes the storage file, writes `metadata.yaml` and renames the folder to `OUT`.
    pub fn finish(mut self) -> Result<PathBuf, BagError> {
        let (start, end) = self.bounds.unwrap_or((0, 0));
        let count = self.message_count();
        let info_text = |files: &[String]| -> Result<String, BagError> {
            let duration = metadata::Duration {
                nanoseconds: end - start,
            };
            let starting_time = StartingTime {
                nanoseconds_since_epoch: start,
            };
            let compressed = self.options.compression != Compression::None;
            metadata::to_yaml(&BagInfo {
                version: 9,
                storage_identifier: self.options.storage.identifier().into(),
                relative_file_paths: files.to_vec(),
                duration,
                starting_time,
                message_count: count,
                topics_with_message_count: self
                    .topics
                    .iter()
                    .map(|t| TopicWithCount {
                        topic_metadata: TopicMetadata {
                            name: t.name.clone(),
                            type_name: t.type_name.clone(),
                            serialization_format: "cdr".into(),
                            offered_qos_profiles: metadata::qos_value(&t.qos),
                            type_description_hash: type_hash::rihs01(&t.type_name)
                                .unwrap_or_default(),
                        },
                        message_count: t.count,
                    })
                    .collect(),
                compression_format: if compressed { "zstd" } else { "" }.into(),
                compression_mode: match self.options.compression {
                    Compression::None => "",
                    Compression::File => "file",
                    Compression::Message => "message",
                }
                .into(),
                files: files
                    .iter()
                    .map(|f| FileInfo {
                        path: f.clone(),
                        starting_time,
                        duration,
                        message_count: count,
                    })
                    .collect(),
                custom_data: None,
                ros_distro: "jazzy".into(),
            })
        };
        let file_name = self
            .file
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or_default()
            .to_string();
        let text = info_text(std::slice::from_ref(&file_name))?;
        match self.backend {
            Backend::Mcap(mut w) => {
                w.finish().map_err(|source| BagError::McapWrite {
                    path: self.file.clone(),
                    source,
                })?;
                drop(w);
            }
            Backend::Sqlite(db) => {
                let sql = |source| BagError::Sqlite {
                    path: self.file.clone(),
                    source,
                };
                db.execute(
                    "INSERT INTO metadata (metadata_version, metadata) VALUES (9, ?1)",
                    [&text],
                )
                .map_err(sql)?;
                db.execute_batch("COMMIT").map_err(sql)?;
                db.close().map_err(|(_, source)| sql(source))?;
            }
        }
        let mut files = vec![file_name];
        if self.options.compression == Compression::File {
            let data = std::fs::read(&self.file).map_err(io(&self.file))?;
            let packed = zstd::encode_all(data.as_slice(), 0).map_err(io(&self.file))?;
            let name = format!("{}.zstd", files[0]);
            let path = self.guard.partial.join(&name);
            std::fs::write(&path, packed).map_err(io(&path))?;
            std::fs::remove_file(&self.file).map_err(io(&self.file))?;
            files = vec![name];
        }
        let meta = self.guard.partial.join("metadata.yaml");
        std::fs::write(&meta, info_text(&files)?).map_err(io(&meta))?;
        if self.out.exists() {
            return Err(BagError::Exists {
                path: self.out.clone(),
            });
        }
        // The lock file goes before the rename (the lock itself is held until the end).
        let lock_path = self.guard.partial.join(LOCK_FILE);
        std::fs::remove_file(&lock_path).map_err(io(&lock_path))?;
        std::fs::rename(&self.guard.partial, &self.out).map_err(io(&self.out))?;
        self.guard.lock = None;
        Ok(self.out)
    }
}

/// Jazzy's rosbag2 SQLite3 schema (version 4); messages go in one transaction.
const SQLITE_SCHEMA: &str = "
CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);
CREATE TABLE metadata(id INTEGER PRIMARY KEY, metadata_version INTEGER NOT NULL, metadata TEXT NOT NULL);
CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL,
  serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL,
  type_description_hash TEXT NOT NULL);
CREATE TABLE message_definitions(id INTEGER PRIMARY KEY, topic_type TEXT NOT NULL,
  encoding TEXT NOT NULL, encoded_message_definition TEXT NOT NULL,
  type_description_hash TEXT NOT NULL);
CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL,
  timestamp INTEGER NOT NULL, data BLOB NOT NULL);
CREATE INDEX timestamp_idx ON messages (timestamp ASC);
INSERT INTO schema(schema_version, ros_distro) VALUES (4, 'jazzy');
BEGIN;
";
