//! How much memory a bag read may take, by what it holds: the replay keeps only the input
//! topics' messages, so the ceiling is theirs plus one storage record in flight
//! (docs/replay.md, "Memory"). Every decompression is bounded by one of these.

/// Largest message the replay keeps, bytes (1 MiB), after any decompression: the node
/// accepts no larger sample (its DDS reader refuses fragmented samples above this), and the
/// largest input it reads, 64 eavesdroppers' poses, is under 4 KiB.
pub const MAX_MESSAGE_BYTES: u64 = 1 << 20;

/// Largest total the replay keeps of the input topics' messages, bytes (256 MiB, counting
/// each message's bookkeeping as [`KEPT_OVERHEAD_BYTES`]): a mission of the envelope's
/// 3600 slots with every input at 50 Hz keeps about 140 MiB.
pub const MAX_KEPT_BYTES: u64 = 256 << 20;

/// What a kept message costs beside its data (its topic, time and vector), bytes.
pub const KEPT_OVERHEAD_BYTES: u64 = 96;

/// Largest storage record read at once (an MCAP chunk or top-level record, compressed),
/// and largest chunk uncompressed, bytes (64 MiB). rosbag2 writes chunks of about 768 KiB;
/// a chunk holds whole messages, so this is also the largest message of any topic an MCAP
/// bag may hold, the input topics' or not.
pub const MAX_RECORD_BYTES: u64 = 64 << 20;

/// Largest storage file a zstd-compressed bag may expand to, bytes (4 GiB). It is streamed
/// (MCAP) or written to a temporary file (SQLite3, which reads files), never held whole.
pub const MAX_DECOMPRESSED_BYTES: u64 = 4 << 30;
