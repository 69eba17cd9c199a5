//! MCAP storage (Jazzy's default): channels are topics, the schema name is the type. The
//! file is streamed one record at a time (at most [`MAX_RECORD_BYTES`]), never held whole.

use std::collections::HashMap;
use std::io::Read;
use std::path::Path;

use mcap::records::Record;
use mcap::sans_io::linear_reader::{LinearReadEvent, LinearReader, LinearReaderOptions};

use super::decompress::read_at_most;
use super::error::{io, BagError};
use super::limits::MAX_RECORD_BYTES;
use super::sink::Sink;
use super::TopicInfo;

/// Largest uncompressed size one chunk may claim, bytes: a larger claim is a damaged or
/// hostile file (rosbag2 writes chunks of about 768 KiB).
pub const MAX_CHUNK_BYTES: u64 = MAX_RECORD_BYTES;

/// Bytes asked of the file at a time.
const READ_BYTES: usize = 1 << 20;

/// The topics and messages of the MCAP file `path`, read from `input` (chunks lz4, zstd or
/// plain) into `sink`.
pub(super) fn read(path: &Path, input: &mut dyn Read, sink: &mut Sink) -> Result<(), BagError> {
    let mut state = State::default();
    read_records(path, input, sink, &mut state)?;
    // Channels without messages are only in the summary: topics in channel-id order, as
    // the summary lists them.
    state.channels_seen.sort_by_key(|(id, _)| *id);
    for (_, topic) in state.channels_seen.drain(..) {
        sink.add_topic(topic);
    }
    // The summary's count, when there is one, is what the file holds: fewer read means
    // records were skipped (a chunk whose sizes lie, say).
    if let Some(count) = state.statistics_count {
        if count != state.messages {
            return Err(BagError::Corrupt {
                path: path.to_path_buf(),
                what: format!(
                    "{} messages read, but the file's statistics record {count}: part of the \
                     file was skipped",
                    state.messages
                ),
            });
        }
    }
    Ok(())
}

/// Schemas (their names: the message types) and channels seen so far, by id.
#[derive(Default)]
struct State {
    schemas: HashMap<u16, String>,
    /// Each channel's topic, and whether the sink keeps it (asked once per channel, not per
    /// message).
    topics: HashMap<u16, (String, bool)>,
    /// Every channel record, with its id, in file order.
    channels_seen: Vec<(u16, TopicInfo)>,
    /// Message records read, kept or not.
    messages: u64,
    /// What the statistics record says the file holds.
    statistics_count: Option<u64>,
}

/// Every record of the file, in file order, chunk by chunk. The chunks are decompressed
/// here rather than by the mcap crate's message stream, which reserves whatever size a
/// record claims before reading it: a damaged length aborted the process (found by
/// `tests/fuzz.rs`). Here no record is longer than [`MAX_RECORD_BYTES`], a chunk never
/// larger than [`MAX_CHUNK_BYTES`] uncompressed, and each chunk's CRC is checked: a flipped
/// bit must not become a moved eavesdropper.
fn read_records(
    path: &Path,
    input: &mut dyn Read,
    sink: &mut Sink,
    state: &mut State,
) -> Result<(), BagError> {
    let err = |source| BagError::Mcap {
        path: path.to_path_buf(),
        source,
    };
    let mut reader = LinearReader::new_with_options(
        LinearReaderOptions::default()
            .with_record_length_limit(MAX_RECORD_BYTES as usize)
            .with_emit_chunks(true),
    );
    let mut k = 0usize;
    while let Some(event) = reader.next_event() {
        match event.map_err(err)? {
            LinearReadEvent::ReadRequest(need) => {
                let buf = reader.insert(need.min(READ_BYTES));
                let n = read_some(input, buf).map_err(io(path))?;
                reader.notify_read(n);
            }
            LinearReadEvent::Record { data, opcode } => {
                // The reader repeats a fault forever: the first one ends the file.
                match mcap::parse_record(opcode, data).map_err(err)? {
                    Record::Chunk { header, data } => {
                        let inner = decompress_chunk(path, k, &header, &data)?;
                        for r in mcap::read::LinearReader::sans_magic(&inner) {
                            take(path, r.map_err(err)?, sink, state)?;
                        }
                    }
                    r => take(path, r, sink, state)?,
                }
                k += 1;
            }
        }
    }
    Ok(())
}

/// Reads into `buf` until it is full or the input ends; the count read (0 at the end).
fn read_some(input: &mut dyn Read, buf: &mut [u8]) -> std::io::Result<usize> {
    let mut n = 0;
    while n < buf.len() {
        match input.read(&mut buf[n..]) {
            Ok(0) => break,
            Ok(m) => n += m,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(n)
}

/// One schema, channel, statistics or message record into `state` and `sink`.
fn take(
    path: &Path,
    record: Record<'_>,
    sink: &mut Sink,
    state: &mut State,
) -> Result<(), BagError> {
    match record {
        Record::Schema { header, .. } => {
            state.schemas.insert(header.id, header.name);
        }
        Record::Channel(c) => {
            let type_name = state.schemas.get(&c.schema_id).cloned().unwrap_or_default();
            state.channels_seen.push((
                c.id,
                TopicInfo {
                    name: c.topic.clone(),
                    type_name,
                    serialization_format: c.message_encoding.clone(),
                },
            ));
            let keep = sink.keeps(&c.topic);
            state.topics.insert(c.id, (c.topic, keep));
        }
        Record::Statistics(s) => state.statistics_count = Some(s.message_count),
        Record::Message { header, data } => {
            state.messages += 1;
            let (topic, keep) =
                state
                    .topics
                    .get(&header.channel_id)
                    .ok_or_else(|| BagError::Corrupt {
                        path: path.to_path_buf(),
                        what: format!(
                            "a message on channel {} before that channel's record",
                            header.channel_id
                        ),
                    })?;
            if *keep {
                sink.push(path, topic, header.log_time, &data)?;
            } else {
                sink.skip(topic, 1);
            }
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
    // One byte past the claim at most.
    let bounded = |r: &mut dyn Read| read_at_most(r, size);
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
