//! MCAP storage (Jazzy's default): channels are topics, the schema name is the type.

use std::collections::HashMap;
use std::path::Path;

use mcap::records::Record;

use super::error::BagError;
use super::{RawMessage, TopicInfo};

/// The topics and messages of an MCAP file held in `bytes` (chunks lz4, zstd or plain).
pub fn read(path: &Path, bytes: &[u8]) -> Result<(Vec<TopicInfo>, Vec<RawMessage>), BagError> {
    let mut topics: Vec<TopicInfo> = Vec::new();
    // Channels without messages are only in the summary (when there is one).
    let summary = mcap::Summary::read(bytes).ok().flatten();
    if let Some(summary) = &summary {
        let mut channels: Vec<_> = summary.channels.values().collect();
        channels.sort_by_key(|c| c.id);
        for c in channels {
            let type_name = c.schema.as_ref().map(|s| s.name.as_str());
            add_topic(&mut topics, &c.topic, type_name, &c.message_encoding);
        }
    }
    let mut messages = Vec::new();
    read_messages(path, bytes, &mut topics, &mut messages)?;
    // The summary's count, when there is one, is what the file holds: fewer read means
    // records were skipped (a chunk whose sizes lie, say).
    if let Some(stats) = summary.as_ref().and_then(|s| s.stats.as_ref()) {
        if stats.message_count != messages.len() as u64 {
            return Err(BagError::Corrupt {
                path: path.to_path_buf(),
                what: format!(
                    "{} messages read, but the file's statistics record {}: part of the file \
                     was skipped",
                    messages.len(),
                    stats.message_count
                ),
            });
        }
    }
    Ok((topics, messages))
}

/// The topic `name` into `topics`, unless it is there already (the first channel of a
/// topic gives its type).
fn add_topic(topics: &mut Vec<TopicInfo>, name: &str, type_name: Option<&str>, encoding: &str) {
    if topics.iter().any(|t| t.name == name) {
        return;
    }
    topics.push(TopicInfo {
        name: name.to_string(),
        type_name: type_name.unwrap_or_default().to_string(),
        serialization_format: encoding.to_string(),
    });
}

/// Largest uncompressed size one chunk may claim, bytes (1 GiB; rosbag2 writes chunks of
/// about 768 KiB): a larger claim is a damaged or hostile file.
pub const MAX_CHUNK_BYTES: u64 = 1 << 30;

/// Schemas (their names: the message types) and channels seen so far, by id.
#[derive(Default)]
struct Channels {
    schemas: HashMap<u16, String>,
    topics: HashMap<u16, String>,
}

/// Every message of the file, in file order, chunk by chunk. The chunks are decompressed
/// here rather than by the mcap crate's message stream, which reserves whatever size a
/// record claims before reading it: a damaged length aborted the process (found by
/// `tests/fuzz.rs`). Here a record is never longer than the bytes present, a chunk never
/// larger than [`MAX_CHUNK_BYTES`] nor all of them than
/// [`super::decompress::MAX_DECOMPRESSED_BYTES`], and each chunk's CRC is checked: a flipped bit
/// must not become a moved eavesdropper.
fn read_messages(
    path: &Path,
    bytes: &[u8],
    topics: &mut Vec<TopicInfo>,
    messages: &mut Vec<RawMessage>,
) -> Result<(), BagError> {
    let err = |source| BagError::Mcap {
        path: path.to_path_buf(),
        source,
    };
    let mut channels = Channels::default();
    let mut total = 0u64;
    for (k, record) in mcap::read::LinearReader::new(bytes)
        .map_err(err)?
        .enumerate()
    {
        // The reader repeats a fault forever: the first one ends the file.
        match record.map_err(err)? {
            Record::Chunk { header, data } => {
                total = total.saturating_add(header.uncompressed_size);
                let limit = super::decompress::MAX_DECOMPRESSED_BYTES;
                if total > limit {
                    return Err(BagError::OverLimit {
                        path: path.to_path_buf(),
                        what: format!("the chunks claim {total} bytes uncompressed together"),
                        limit: format!("{limit} bytes"),
                    });
                }
                let inner = decompress_chunk(path, k, &header, &data)?;
                for r in mcap::read::LinearReader::sans_magic(&inner) {
                    take(path, r.map_err(err)?, &mut channels, topics, messages)?;
                }
            }
            r => take(path, r, &mut channels, topics, messages)?,
        }
    }
    Ok(())
}

/// One schema, channel or message record into `channels`, `topics` and `messages`.
fn take(
    path: &Path,
    record: Record<'_>,
    channels: &mut Channels,
    topics: &mut Vec<TopicInfo>,
    messages: &mut Vec<RawMessage>,
) -> Result<(), BagError> {
    match record {
        Record::Schema { header, .. } => {
            channels.schemas.insert(header.id, header.name);
        }
        Record::Channel(c) => {
            let type_name = channels.schemas.get(&c.schema_id).map(String::as_str);
            add_topic(topics, &c.topic, type_name, &c.message_encoding);
            channels.topics.insert(c.id, c.topic);
        }
        Record::Message { header, data } => {
            let topic =
                channels
                    .topics
                    .get(&header.channel_id)
                    .ok_or_else(|| BagError::Corrupt {
                        path: path.to_path_buf(),
                        what: format!(
                            "a message on channel {} before that channel's record",
                            header.channel_id
                        ),
                    })?;
            messages.push(RawMessage {
                topic: topic.clone(),
                log_time_ns: header.log_time,
                data: data.into_owned(),
            });
        }
        _ => {}
    }
    Ok(())
}

/// Chunk record `k` decompressed: at most its claimed size (itself at most
/// [`MAX_CHUNK_BYTES`]), exactly that size, and matching its CRC when it has one.
fn decompress_chunk(
    path: &Path,
    k: usize,
    header: &mcap::records::ChunkHeader,
    data: &[u8],
) -> Result<Vec<u8>, BagError> {
    use std::io::Read;
    let corrupt = |what: String| BagError::Corrupt {
        path: path.to_path_buf(),
        what: format!("chunk record {k}: {what}"),
    };
    let size = header.uncompressed_size;
    if size > MAX_CHUNK_BYTES {
        return Err(BagError::OverLimit {
            path: path.to_path_buf(),
            what: format!("chunk record {k} claims {size} bytes uncompressed"),
            limit: format!("{MAX_CHUNK_BYTES} bytes"),
        });
    }
    // Streamed, never reserving more than what comes out, and one byte past the claim at most.
    let bounded = |r: &mut dyn Read| -> std::io::Result<Vec<u8>> {
        let mut out = Vec::new();
        r.take(size + 1).read_to_end(&mut out)?;
        Ok(out)
    };
    let failed = |e: std::io::Error| {
        corrupt(format!(
            "{} data does not decompress: {e}",
            header.compression
        ))
    };
    let out = match header.compression.as_str() {
        "" => data.to_vec(),
        "zstd" => {
            bounded(&mut zstd::stream::read::Decoder::new(data).map_err(failed)?).map_err(failed)?
        }
        "lz4" => bounded(&mut lz4::Decoder::new(data).map_err(failed)?).map_err(failed)?,
        other => return Err(corrupt(format!("unknown compression '{other}'"))),
    };
    if out.len() as u64 != size {
        return Err(corrupt(format!(
            "{} bytes uncompressed, but the chunk claims {size}",
            out.len()
        )));
    }
    let crc = crc32fast::hash(&out);
    if header.uncompressed_crc != 0 && crc != header.uncompressed_crc {
        return Err(corrupt(format!(
            "CRC mismatch (the chunk records {:#010x}, its data gives {crc:#010x})",
            header.uncompressed_crc
        )));
    }
    Ok(out)
}
