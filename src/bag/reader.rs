//! Opening a bag: a folder with `metadata.yaml` (or just storage files), or one file; its
//! storage files streamed into a `Sink`, which keeps the topics asked for.

use std::path::{Path, PathBuf};

use std::collections::BTreeMap;
use std::io::{Read, Write};

use super::decompress::{check_expanded, failed, open_zstd};
use super::error::{io, BagError};
use super::metadata;
use super::sink::{Keep, Sink};
use super::storage::Storage;
use super::{reader_mcap, reader_sqlite, RawMessage, TopicInfo};

// At its old path too (`bag::reader::MAX_DECOMPRESSED_BYTES`).
pub use super::limits::MAX_DECOMPRESSED_BYTES;

/// A bag read into memory, messages in log-time order (stable: ties keep storage order).
#[derive(Debug, Clone)]
pub struct Bag {
    pub path: PathBuf,
    pub storage: Storage,
    pub topics: Vec<TopicInfo>,
    /// The messages kept (all, or those of the topics asked for).
    pub messages: Vec<RawMessage>,
    /// How many messages each topic not kept holds (their data was not read).
    pub skipped: BTreeMap<String, u64>,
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

/// Opens and reads a bag, every topic's messages kept (within [`super::limits`]).
pub fn open(input: &Path) -> Result<Bag, BagError> {
    open_topics(input, &|_| true)
}

/// Opens a bag and reads the messages of the topics `keep` accepts; the others are
/// counted in [`Bag::skipped`], their data neither read nor decompressed.
pub fn open_topics(input: &Path, keep: Keep) -> Result<Bag, BagError> {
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
    let mut sink = Sink::new(keep, compression == Compression::Message);
    for file in &files {
        if !file.exists() {
            return Err(BagError::NotFound { path: file.clone() });
        }
        read_file(file, storage, compression, &mut sink)?;
    }
    let mut messages = sink.messages;
    messages.sort_by_key(|m| m.log_time_ns);
    Ok(Bag {
        path: input.to_path_buf(),
        storage,
        topics: sink.topics,
        messages,
        skipped: sink.skipped,
    })
}

/// What every SQLite3 database file starts with.
const SQLITE_MAGIC: &[u8] = b"SQLite format 3\0";

fn read_file(
    file: &Path,
    storage: Storage,
    compression: Compression,
    sink: &mut Sink,
) -> Result<(), BagError> {
    match storage {
        Storage::Mcap if compression == Compression::File => {
            let mut stream = open_zstd(file)?;
            // A fault of the stream is the decompression's, not the MCAP reader's.
            let result = reader_mcap::read(file, &mut stream, sink).map_err(|e| match e {
                BagError::Io { source, .. } => failed(file)(source),
                other => other,
            });
            check_expanded(file, stream.bytes)?;
            result
        }
        Storage::Mcap => {
            let f = std::fs::File::open(file).map_err(io(file))?;
            reader_mcap::read(file, &mut std::io::BufReader::new(f), sink)
        }
        Storage::Sqlite3 if compression == Compression::File => {
            // SQLite reads files: decompress beside the system's temporary files.
            let tmp = tempfile::Builder::new()
                .prefix("relay_planner-")
                .suffix(".db3")
                .tempfile()
                .map_err(io(std::env::temp_dir()))?;
            let mut stream = open_zstd(file)?;
            // Zeros or noise are refused at once, not after gigabytes were written.
            let mut head = Vec::with_capacity(SQLITE_MAGIC.len());
            (&mut stream)
                .take(SQLITE_MAGIC.len() as u64)
                .read_to_end(&mut head)
                .map_err(failed(file))?;
            if head != SQLITE_MAGIC {
                return Err(BagError::Corrupt {
                    path: file.to_path_buf(),
                    what: "it decompresses to something that is not an SQLite3 database".into(),
                });
            }
            tmp.as_file().write_all(&head).map_err(io(tmp.path()))?;
            // Copied by hand: a fault reading is the decompression's, one writing the disk's.
            let mut buf = vec![0u8; 1 << 20];
            loop {
                let n = match stream.read(&mut buf) {
                    Ok(0) => break,
                    Ok(n) => n,
                    Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                    Err(e) => return Err(failed(file)(e)),
                };
                tmp.as_file().write_all(&buf[..n]).map_err(io(tmp.path()))?;
            }
            check_expanded(file, stream.bytes)?;
            reader_sqlite::read(tmp.path(), sink).map_err(|e| match e {
                BagError::Sqlite { source, .. } => BagError::Sqlite {
                    path: file.to_path_buf(),
                    source,
                },
                other => other,
            })
        }
        Storage::Sqlite3 => reader_sqlite::read(file, sink),
    }
}
