//! MCAP storage (Jazzy's default): channels are topics, the schema name is the type.

use std::path::Path;

use super::error::BagError;
use super::{RawMessage, TopicInfo};

/// The topics and messages of an MCAP file held in `bytes` (chunks lz4, zstd or plain).
pub fn read(path: &Path, bytes: &[u8]) -> Result<(Vec<TopicInfo>, Vec<RawMessage>), BagError> {
    let err = |source| BagError::Mcap {
        path: path.to_path_buf(),
        source,
    };
    let mut topics: Vec<TopicInfo> = Vec::new();
    let mut add_topic = |channel: &mcap::Channel<'_>| {
        if topics.iter().any(|t| t.name == channel.topic) {
            return;
        }
        topics.push(TopicInfo {
            name: channel.topic.clone(),
            type_name: channel
                .schema
                .as_ref()
                .map(|s| s.name.clone())
                .unwrap_or_default(),
            serialization_format: channel.message_encoding.clone(),
        });
    };
    // Channels without messages are only in the summary (when there is one).
    let summary = mcap::Summary::read(bytes).ok().flatten();
    if let Some(summary) = &summary {
        let mut channels: Vec<_> = summary.channels.values().collect();
        channels.sort_by_key(|c| c.id);
        for c in channels {
            add_topic(c);
        }
    }
    let mut messages = Vec::new();
    // Chunk CRCs are checked: a flipped bit must not become a moved eavesdropper.
    let checked = mcap::read::Options::ValidateChunkCrcs.into();
    for m in mcap::MessageStream::new_with_options(bytes, checked).map_err(err)? {
        let m = m.map_err(err)?;
        add_topic(&m.channel);
        messages.push(RawMessage {
            topic: m.channel.topic.clone(),
            log_time_ns: m.log_time,
            data: m.data.into_owned(),
        });
    }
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
