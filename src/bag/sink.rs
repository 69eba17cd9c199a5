//! What a read keeps: the messages of the topics asked for, decompressed (rosbag2's message
//! compression) and counted within [`super::limits`]; the other topics' messages are only
//! counted, never copied nor decompressed, so a bag of camera images costs one record at a
//! time.

use std::collections::{BTreeMap, HashMap};
use std::path::Path;

use super::decompress::read_at_most;
use super::error::BagError;
use super::limits::{KEPT_OVERHEAD_BYTES, MAX_KEPT_BYTES, MAX_MESSAGE_BYTES};
use super::{RawMessage, TopicInfo};

/// Which topics a read keeps.
pub type Keep<'a> = &'a dyn Fn(&str) -> bool;

/// The topics seen, the messages kept and the messages counted, across a bag's files.
pub(super) struct Sink<'a> {
    keep: Keep<'a>,
    /// rosbag2's `compression_mode: message`: each message is a zstd frame.
    zstd_messages: bool,
    pub topics: Vec<TopicInfo>,
    pub messages: Vec<RawMessage>,
    /// Messages not kept, by topic.
    pub skipped: BTreeMap<String, u64>,
    /// Messages seen per topic, kept or not (a message's index in errors).
    seen: HashMap<String, usize>,
    kept_bytes: u64,
}

impl<'a> Sink<'a> {
    pub fn new(keep: Keep<'a>, zstd_messages: bool) -> Self {
        Self {
            keep,
            zstd_messages,
            topics: Vec::new(),
            messages: Vec::new(),
            skipped: BTreeMap::new(),
            seen: HashMap::new(),
            kept_bytes: 0,
        }
    }

    /// The topic, unless one of that name is known (the first gives its type).
    pub fn add_topic(&mut self, topic: TopicInfo) {
        if !self.topics.iter().any(|t| t.name == topic.name) {
            self.topics.push(topic);
        }
    }

    /// Whether messages on `topic` are kept (so their data is worth reading).
    pub fn keeps(&self, topic: &str) -> bool {
        (self.keep)(topic)
    }

    /// Counts `n` messages of a topic not kept, unread.
    pub fn skip(&mut self, topic: &str, n: u64) {
        match self.skipped.get_mut(topic) {
            Some(count) => *count += n,
            None => {
                self.skipped.insert(topic.to_string(), n);
            }
        }
    }

    /// The index the next message on `topic` gets, and counts it.
    fn next_index(&mut self, topic: &str) -> usize {
        let n = match self.seen.get_mut(topic) {
            Some(n) => n,
            None => self.seen.entry(topic.to_string()).or_default(),
        };
        *n += 1;
        *n - 1
    }

    /// The refusal of the next message on `topic`, `stored_bytes` long as stored, over
    /// [`MAX_MESSAGE_BYTES`] (its data need not be read).
    pub fn too_large(&mut self, file: &Path, topic: &str, stored_bytes: u64) -> BagError {
        let index = self.next_index(topic);
        BagError::MessageOverLimit {
            path: file.to_path_buf(),
            topic: topic.to_string(),
            index,
            what: format!("{stored_bytes} bytes stored"),
            limit: MAX_MESSAGE_BYTES,
        }
    }

    /// A message of a kept topic (`data` as stored), refused once past a limit.
    pub fn push(
        &mut self,
        file: &Path,
        topic: &str,
        log_time_ns: u64,
        stored: &[u8],
    ) -> Result<(), BagError> {
        if stored.len() as u64 > MAX_MESSAGE_BYTES {
            return Err(self.too_large(file, topic, stored.len() as u64));
        }
        let index = self.next_index(topic);
        let over = |what: String, limit: u64| BagError::MessageOverLimit {
            path: file.to_path_buf(),
            topic: topic.to_string(),
            index,
            what,
            limit,
        };
        let data = if self.zstd_messages {
            let out =
                inflate(stored, MAX_MESSAGE_BYTES).map_err(|source| BagError::Decompress {
                    path: file.to_path_buf(),
                    what: format!("message {index} on {topic} at {log_time_ns} ns"),
                    source,
                })?;
            if out.len() as u64 > MAX_MESSAGE_BYTES {
                return Err(over(
                    "decompresses to more than the limit".into(),
                    MAX_MESSAGE_BYTES,
                ));
            }
            out
        } else {
            stored.to_vec()
        };
        self.kept_bytes += data.len() as u64 + topic.len() as u64 + KEPT_OVERHEAD_BYTES;
        if self.kept_bytes > MAX_KEPT_BYTES {
            return Err(over(
                format!(
                    "the input topics' messages so far take {} bytes",
                    self.kept_bytes
                ),
                MAX_KEPT_BYTES,
            ));
        }
        self.messages.push(RawMessage {
            topic: topic.to_string(),
            log_time_ns,
            data,
        });
        Ok(())
    }
}

/// A zstd frame decompressed, at most one byte past `limit`.
fn inflate(frame: &[u8], limit: u64) -> std::io::Result<Vec<u8>> {
    read_at_most(zstd::stream::read::Decoder::new(frame)?, limit)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn zeros_zstd(n: usize) -> Vec<u8> {
        zstd::encode_all(std::io::repeat(0).take(n as u64), 19).unwrap()
    }
    use std::io::Read;

    #[test]
    fn a_message_inflating_past_the_limit_is_refused_with_its_topic_and_index() {
        let keep = |_: &str| true;
        let mut sink = Sink::new(&keep, true);
        let small = zstd::encode_all(&[1u8, 2, 3][..], 3).unwrap();
        sink.push(Path::new("b.db3"), "/t", 5, &small).unwrap();
        assert_eq!(sink.messages[0].data, vec![1, 2, 3]);
        let bomb = zeros_zstd((MAX_MESSAGE_BYTES as usize) * 8);
        assert!(bomb.len() < 4096, "{}", bomb.len());
        let e = sink.push(Path::new("b.db3"), "/t", 6, &bomb).unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("b.db3") && text.contains("/t") && text.contains("message 1"),
            "{text}"
        );
        assert!(
            text.contains(&format!("limit {MAX_MESSAGE_BYTES} bytes")),
            "{text}"
        );
    }

    #[test]
    fn topics_not_kept_are_counted_and_their_data_never_read() {
        let keep = |t: &str| t == "/kept";
        let mut sink = Sink::new(&keep, false);
        assert!(!sink.keeps("/image"));
        sink.skip("/image", 1);
        sink.skip("/image", 1);
        sink.push(Path::new("b"), "/kept", 0, &[0; 8]).unwrap();
        assert_eq!(sink.skipped["/image"], 2);
        assert_eq!(sink.messages.len(), 1);
    }

    #[test]
    fn the_kept_total_is_bounded() {
        let keep = |_: &str| true;
        let mut sink = Sink::new(&keep, false);
        let data = vec![0u8; 1 << 20];
        let n = MAX_KEPT_BYTES / (1 << 20);
        let mut refused = None;
        for k in 0..=n {
            if let Err(e) = sink.push(Path::new("b"), "/t", k, &data) {
                refused = Some((k, e));
                break;
            }
        }
        let (k, e) = refused.expect("refused before the limit was passed");
        assert!(k <= n, "{k}");
        assert!(
            e.to_string()
                .contains(&format!("limit {MAX_KEPT_BYTES} bytes")),
            "{e}"
        );
    }
}
