//! Opening a bag: a folder with `metadata.yaml` (or just storage files), or one file.

use std::path::{Path, PathBuf};

use super::decompress::decompress_bounded;
use super::error::{io, BagError};
use super::metadata;
use super::storage::Storage;
use super::{reader_mcap, reader_sqlite, RawMessage, TopicInfo};

// At its old path too (`bag::reader::MAX_DECOMPRESSED_BYTES`).
pub use super::decompress::MAX_DECOMPRESSED_BYTES;

/// A bag read into memory, messages in log-time order (stable: ties keep storage order).
#[derive(Debug, Clone)]
pub struct Bag {
    pub path: PathBuf,
    pub storage: Storage,
    pub topics: Vec<TopicInfo>,
    pub messages: Vec<RawMessage>,
}

impl Bag {
    /// The topic named `name`.
    pub fn topic(&self, name: &str) -> Option<&TopicInfo> {
        self.topics.iter().find(|t| t.name == name)
    }

    /// The messages of one topic.
    pub fn messages_on<'a>(&'a self, topic: &'a str) -> impl Iterator<Item = &'a RawMessage> {
        self.messages.iter().filter(move |m| m.topic == topic)
    }
}

/// How stored data is compressed (rosbag2's `compression_mode`, format zstd).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Compression {
    None,
    File,
    Message,
}

fn storage_of(path: &Path) -> Result<Storage, BagError> {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
    let name = name.strip_suffix(".zstd").unwrap_or(name);
    if name.ends_with(".mcap") {
        Ok(Storage::Mcap)
    } else if name.ends_with(".db3") {
        Ok(Storage::Sqlite3)
    } else {
        Err(BagError::UnknownStorage {
            path: path.to_path_buf(),
            storage: Path::new(name)
                .extension()
                .and_then(|e| e.to_str())
                .unwrap_or("(no extension)")
                .to_string(),
        })
    }
}

/// Opens and reads a bag.
pub fn open(input: &Path) -> Result<Bag, BagError> {
    if !input.exists() {
        return Err(BagError::NotFound {
            path: input.to_path_buf(),
        });
    }
    let (storage, files, compression) = if input.is_dir() {
        if input.join("metadata.yaml").exists() {
            let info = metadata::read(input)?;
            let storage = match info.storage_identifier.as_str() {
                "mcap" => Storage::Mcap,
                "sqlite3" => Storage::Sqlite3,
                other => {
                    return Err(BagError::UnknownStorage {
                        path: input.join("metadata.yaml"),
                        storage: other.to_string(),
                    })
                }
            };
            let compression = match info.compression_mode.to_ascii_lowercase().as_str() {
                "" | "none" => Compression::None,
                "file" => Compression::File,
                "message" => Compression::Message,
                other => {
                    return Err(BagError::Unsupported {
                        path: input.join("metadata.yaml"),
                        what: format!("compression_mode '{other}'"),
                    })
                }
            };
            if compression != Compression::None && info.compression_format != "zstd" {
                return Err(BagError::Unsupported {
                    path: input.join("metadata.yaml"),
                    what: format!(
                        "compression_format '{}' (only zstd)",
                        info.compression_format
                    ),
                });
            }
            let files: Vec<PathBuf> = info
                .relative_file_paths
                .iter()
                .map(|f| input.join(f))
                .collect();
            // A file listed twice would be read twice: every message doubled.
            if let Some(twice) = files
                .iter()
                .enumerate()
                .find_map(|(i, f)| files[..i].contains(f).then_some(f))
            {
                return Err(BagError::Metadata {
                    path: input.join("metadata.yaml"),
                    reason: format!(
                        "relative_file_paths lists {} twice",
                        twice.strip_prefix(input).unwrap_or(twice).display()
                    ),
                });
            }
            (storage, files, compression)
        } else {
            let mut files: Vec<PathBuf> = std::fs::read_dir(input)
                .map_err(io(input))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| storage_of(p).is_ok())
                .collect();
            files.sort();
            let Some(first) = files.first() else {
                return Err(BagError::UnknownStorage {
                    path: input.to_path_buf(),
                    storage: "(no metadata.yaml, .mcap or .db3 file)".into(),
                });
            };
            let compression = if first.extension().is_some_and(|e| e == "zstd") {
                Compression::File
            } else {
                Compression::None
            };
            (storage_of(first)?, files, compression)
        }
    } else {
        (
            storage_of(input)?,
            vec![input.to_path_buf()],
            Compression::None,
        )
    };
    let mut topics: Vec<TopicInfo> = Vec::new();
    let mut messages = Vec::new();
    for file in &files {
        if !file.exists() {
            return Err(BagError::NotFound { path: file.clone() });
        }
        let (t, mut m) = read_file(file, storage, compression)?;
        for topic in t {
            if !topics.iter().any(|x| x.name == topic.name) {
                topics.push(topic);
            }
        }
        if compression == Compression::Message {
            for msg in &mut m {
                msg.data = zstd::decode_all(msg.data.as_slice()).map_err(|source| {
                    BagError::Decompress {
                        path: file.clone(),
                        what: format!("a message on {} at {} ns", msg.topic, msg.log_time_ns),
                        source,
                    }
                })?;
            }
        }
        messages.append(&mut m);
    }
    messages.sort_by_key(|m| m.log_time_ns);
    Ok(Bag {
        path: input.to_path_buf(),
        storage,
        topics,
        messages,
    })
}

fn read_file(
    file: &Path,
    storage: Storage,
    compression: Compression,
) -> Result<(Vec<TopicInfo>, Vec<RawMessage>), BagError> {
    let mut bytes = std::fs::read(file).map_err(io(file))?;
    if compression == Compression::File {
        bytes = decompress_bounded(file, &bytes)?;
    }
    match storage {
        Storage::Mcap => reader_mcap::read(file, &bytes),
        Storage::Sqlite3 if compression == Compression::File => {
            // SQLite reads files: decompress beside the system's temporary files.
            static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
            let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let tmp = std::env::temp_dir().join(format!(
                "relay_planner-{}-{n}-{}.db3",
                std::process::id(),
                file.file_name().and_then(|n| n.to_str()).unwrap_or("bag")
            ));
            std::fs::write(&tmp, &bytes).map_err(io(&tmp))?;
            let result = reader_sqlite::read(&tmp).map_err(|e| match e {
                BagError::Sqlite { source, .. } => BagError::Sqlite {
                    path: file.to_path_buf(),
                    source,
                },
                other => other,
            });
            let _ = std::fs::remove_file(&tmp);
            result
        }
        Storage::Sqlite3 => reader_sqlite::read(file),
    }
}
