//! Bomb builders: compressed data that inflates to gigabytes in a few hundred kilobytes,
//! MCAP records that claim more than they hold, and CDR whose lengths claim more than the
//! message has. Built by hand, so that a bomb costs nothing to make; new doors take them
//! too.

/// A zstd frame of `total` zero bytes made of RLE blocks (4 bytes per 128 KiB: 16 GiB in
/// 512 KiB), with no content size in its header, as a hostile writer would make it.
pub fn zstd_zeros(total: u64) -> Vec<u8> {
    const BLOCK: u64 = 128 << 10;
    let mut out = vec![0x28, 0xB5, 0x2F, 0xFD];
    // Frame header: no content size, not single-segment; window 128 KiB (log 17).
    out.push(0x00);
    out.push((17 - 10) << 3);
    let mut left = total;
    while left > 0 {
        let n = left.min(BLOCK);
        left -= n;
        let last = u32::from(left == 0);
        // Block header: last flag, type 1 (RLE), size = repeats.
        let header = last | (1 << 1) | ((n as u32) << 3);
        out.extend_from_slice(&header.to_le_bytes()[..3]);
        out.push(0);
    }
    out
}

/// An lz4 frame of `total` zero bytes (about 1/250 of it).
pub fn lz4_zeros(total: u64) -> Vec<u8> {
    use std::io::Write;
    let mut enc = lz4::EncoderBuilder::new().build(Vec::new()).unwrap();
    let block = vec![0u8; 1 << 20];
    let mut left = total;
    while left > 0 {
        let n = left.min(block.len() as u64) as usize;
        enc.write_all(&block[..n]).unwrap();
        left -= n as u64;
    }
    let (out, r) = enc.finish();
    r.unwrap();
    out
}

/// MCAP's magic.
const MAGIC: &[u8] = b"\x89MCAP0\r\n";

fn string(s: &str) -> Vec<u8> {
    let mut v = (s.len() as u32).to_le_bytes().to_vec();
    v.extend_from_slice(s.as_bytes());
    v
}

/// One MCAP record: opcode, length, content.
pub fn record(opcode: u8, content: &[u8]) -> Vec<u8> {
    let mut v = vec![opcode];
    v.extend_from_slice(&(content.len() as u64).to_le_bytes());
    v.extend_from_slice(content);
    v
}

/// A record whose length field claims `claimed` bytes, followed by `content` only.
pub fn lying_record(opcode: u8, claimed: u64, content: &[u8]) -> Vec<u8> {
    let mut v = vec![opcode];
    v.extend_from_slice(&claimed.to_le_bytes());
    v.extend_from_slice(content);
    v
}

/// Schema `id` named `name` (ros2msg encoding, no text).
pub fn schema(id: u16, name: &str) -> Vec<u8> {
    let mut c = id.to_le_bytes().to_vec();
    c.extend(string(name));
    c.extend(string("ros2msg"));
    c.extend_from_slice(&0u32.to_le_bytes());
    record(0x03, &c)
}

/// Channel `id` of `topic`, CDR-encoded, of schema `schema_id`.
pub fn channel(id: u16, schema_id: u16, topic: &str) -> Vec<u8> {
    let mut c = id.to_le_bytes().to_vec();
    c.extend_from_slice(&schema_id.to_le_bytes());
    c.extend(string(topic));
    c.extend(string("cdr"));
    c.extend_from_slice(&0u32.to_le_bytes());
    record(0x04, &c)
}

/// A message on `channel_id` at `log_time_ns`.
pub fn message(channel_id: u16, log_time_ns: u64, data: &[u8]) -> Vec<u8> {
    let mut c = channel_id.to_le_bytes().to_vec();
    c.extend_from_slice(&0u32.to_le_bytes());
    c.extend_from_slice(&log_time_ns.to_le_bytes());
    c.extend_from_slice(&log_time_ns.to_le_bytes());
    c.extend_from_slice(data);
    record(0x05, &c)
}

/// A chunk claiming `uncompressed_size` bytes, compressed with `compression`, holding
/// `data` (CRC 0: not checked).
pub fn chunk(uncompressed_size: u64, compression: &str, data: &[u8]) -> Vec<u8> {
    let mut c = Vec::new();
    c.extend_from_slice(&0u64.to_le_bytes());
    c.extend_from_slice(&1u64.to_le_bytes());
    c.extend_from_slice(&uncompressed_size.to_le_bytes());
    c.extend_from_slice(&0u32.to_le_bytes());
    c.extend(string(compression));
    c.extend_from_slice(&(data.len() as u64).to_le_bytes());
    c.extend_from_slice(data);
    record(0x06, &c)
}

/// An MCAP file: magic, header, `records`, data end, footer, magic.
pub fn mcap_file(records: &[Vec<u8>]) -> Vec<u8> {
    let mut v = MAGIC.to_vec();
    let mut header = string("");
    header.extend(string("bombs"));
    v.extend(record(0x01, &header));
    for r in records {
        v.extend_from_slice(r);
    }
    v.extend(record(0x0F, &0u32.to_le_bytes()));
    let mut footer = 0u64.to_le_bytes().to_vec();
    footer.extend_from_slice(&0u64.to_le_bytes());
    footer.extend_from_slice(&0u32.to_le_bytes());
    v.extend(record(0x02, &footer));
    v.extend_from_slice(MAGIC);
    v
}

/// CDR (little endian, with its encapsulation) of a `std_msgs/Header` at time 1 s whose
/// frame id claims `frame_len` bytes; nothing follows but `tail`.
fn header_claiming(frame_len: u32, tail: &[u8]) -> Vec<u8> {
    let mut v = vec![0, 1, 0, 0];
    v.extend_from_slice(&1i32.to_le_bytes());
    v.extend_from_slice(&0u32.to_le_bytes());
    v.extend_from_slice(&frame_len.to_le_bytes());
    v.extend_from_slice(tail);
    v
}

/// A `std_msgs/Header` with frame id "map".
fn header_map() -> Vec<u8> {
    header_claiming(4, b"map\0")
}

/// A huge length claimed, none of it present.
pub const HUGE: u32 = 0xFFFF_FFF0;

/// A `geometry_msgs/msg/PointStamped` whose frame id claims [`HUGE`] bytes.
pub fn point_stamped_huge_frame_id() -> Vec<u8> {
    header_claiming(HUGE, &[0; 24])
}

/// A `geometry_msgs/msg/PoseArray` claiming [`HUGE`] poses.
pub fn pose_array_huge_count() -> Vec<u8> {
    let mut v = header_map();
    v.extend_from_slice(&HUGE.to_le_bytes());
    v.extend_from_slice(&[0; 56]);
    v
}

/// A `nav_msgs/msg/Odometry` whose child frame id claims [`HUGE`] bytes.
pub fn odometry_huge_child_frame_id() -> Vec<u8> {
    let mut v = header_map();
    v.extend_from_slice(&HUGE.to_le_bytes());
    v.extend_from_slice(&[0; 64]);
    v
}

/// A `rosgraph_msgs/msg/Clock` (it has no length to claim) followed by `extra` bytes, so
/// that it is larger than any input the node accepts.
pub fn clock_oversized(extra: usize) -> Vec<u8> {
    let mut v = vec![0, 1, 0, 0];
    v.extend_from_slice(&1i32.to_le_bytes());
    v.extend_from_slice(&0u32.to_le_bytes());
    v.resize(v.len() + extra, 0);
    v
}

/// The SQLite3 bag folder `bag` in rosbag2's message compression: every message's data
/// zstd-compressed in place and `metadata.yaml` saying so. The database is returned open,
/// for a bomb to be planted in it.
pub fn to_message_mode(bag: &std::path::Path) -> rusqlite::Connection {
    let db = std::fs::read_dir(bag)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.extension().is_some_and(|e| e == "db3"))
        .expect("a .db3 file");
    let c = rusqlite::Connection::open(&db).unwrap();
    let rows: Vec<(i64, Vec<u8>)> = c
        .prepare("SELECT id, data FROM messages ORDER BY id")
        .unwrap()
        .query_map([], |r| Ok((r.get(0)?, r.get(1)?)))
        .unwrap()
        .map(Result::unwrap)
        .collect();
    for (id, data) in rows {
        let z = zstd::encode_all(&data[..], 3).unwrap();
        c.execute(
            "UPDATE messages SET data = ?1 WHERE id = ?2",
            rusqlite::params![z, id],
        )
        .unwrap();
    }
    let meta = bag.join("metadata.yaml");
    let text = std::fs::read_to_string(&meta).unwrap();
    let text = set_yaml_key(&text, "compression_format", "zstd");
    let text = set_yaml_key(&text, "compression_mode", "message");
    assert!(text.contains("compression_mode: message"), "{text}");
    std::fs::write(&meta, text).unwrap();
    c
}

/// `text` with the YAML key `key`'s value replaced by `value` (one line each).
fn set_yaml_key(text: &str, key: &str, value: &str) -> String {
    text.lines()
        .map(|l| match l.split_once(&format!("{key}:")) {
            Some((indent, _)) => format!("{indent}{key}: {value}"),
            None => l.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn the_zstd_bomb_is_small_and_inflates_to_what_it_says() {
    use std::io::Read;
    let bomb = zstd_zeros(16 << 30);
    assert!(bomb.len() < 600 << 10, "{}", bomb.len());
    let small = zstd_zeros(300 << 10);
    let mut out = Vec::new();
    zstd::stream::read::Decoder::new(&small[..])
        .unwrap()
        .read_to_end(&mut out)
        .unwrap();
    assert_eq!(out.len(), 300 << 10);
    assert!(out.iter().all(|&b| b == 0));
}

#[test]
fn the_mcap_builder_writes_files_the_reader_reads() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("b.mcap");
    std::fs::write(
        &file,
        mcap_file(&[
            schema(1, "rosgraph_msgs/msg/Clock"),
            channel(1, 1, "/clock"),
            message(1, 5, &clock_oversized(0)),
        ]),
    )
    .unwrap();
    let bag = relay_planner::bag::open(&file).unwrap();
    assert_eq!(bag.messages.len(), 1);
    assert_eq!(bag.topics[0].type_name, "rosgraph_msgs/msg/Clock");
}
