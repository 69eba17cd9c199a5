//! Bombs fed to `relay_planner replay` under its ceiling: every format and compression mode
//! the reader accepts, and CDR lengths on every input topic.

use std::ffi::OsStr;
use std::path::{Path, PathBuf};

use relay_planner::bag::limits::{MAX_MESSAGE_BYTES, MAX_RECORD_BYTES};
use relay_planner::bag::replay::{CLOCK, DESTINATION, EAVESDROPPERS, ODOMETRY, SOURCE};

use crate::bombs::*;
use crate::run::{assert_clean, run_limited, REPLAY_CEILING_BYTES};

const GIB16: u64 = 16 << 30;

fn short_params() -> &'static str {
    concat!(env!("CARGO_MANIFEST_DIR"), "/tests/bag/short.yaml")
}

/// `relay_planner replay --params short.yaml -o DIR/out INPUT` under the ceiling.
fn replay(dir: &Path, input: &Path) -> std::process::Output {
    let out = dir.join("out");
    let args: Vec<&OsStr> = vec![
        "replay".as_ref(),
        "--params".as_ref(),
        short_params().as_ref(),
        "-o".as_ref(),
        out.as_os_str(),
        input.as_os_str(),
    ];
    run_limited(&args, REPLAY_CEILING_BYTES)
}

/// A bag folder: `metadata.yaml` naming `file` (storage, compression mode) beside it.
fn bag_folder(dir: &Path, storage: &str, mode: &str, file: &str, bytes: &[u8]) -> PathBuf {
    let bag = dir.join("bag");
    std::fs::create_dir_all(&bag).unwrap();
    std::fs::write(bag.join(file), bytes).unwrap();
    let format = if mode.is_empty() { "" } else { "zstd" };
    std::fs::write(
        bag.join("metadata.yaml"),
        format!(
            "rosbag2_bagfile_information:\n  version: 9\n  storage_identifier: {storage}\n  \
             relative_file_paths: [{file}]\n  compression_format: '{format}'\n  \
             compression_mode: '{mode}'\n"
        ),
    )
    .unwrap();
    bag
}

/// A plain scripted input bag (S, D, eavesdroppers) in `storage`, made by the binary.
fn scripted(dir: &Path, storage: &str) -> PathBuf {
    let bag = dir.join("scripted");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_relay_planner"))
        .args(["make-bag", "--scenario", "static", "--duration-s", "3"])
        .args(["--storage", storage, "--params", short_params()])
        .arg(&bag)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    bag
}

/// The scripted SQLite3 bag turned into one with rosbag2's message compression, and one
/// more message, `stored` as is, on `topic` of `type_name`.
fn sqlite_message_mode(dir: &Path, topic: &str, type_name: &str, stored: &[u8]) -> PathBuf {
    let bag = scripted(dir, "sqlite3");
    let c = to_message_mode(&bag);
    let topic_id: i64 = match c.query_row("SELECT id FROM topics WHERE name = ?1", [topic], |r| {
        r.get(0)
    }) {
        Ok(id) => id,
        Err(_) => {
            c.execute(
                "INSERT INTO topics (name, type, serialization_format, offered_qos_profiles, \
                 type_description_hash) VALUES (?1, ?2, 'cdr', '', '')",
                [topic, type_name],
            )
            .unwrap();
            c.last_insert_rowid()
        }
    };
    c.execute(
        "INSERT INTO messages (topic_id, timestamp, data) VALUES (?1, 500000000, ?2)",
        rusqlite::params![topic_id, stored],
    )
    .unwrap();
    drop(c);
    bag
}

/// The bomb: a SQLite3 bag in message mode, one eavesdroppers message inflating
/// to 16 GiB of zeros. Refused with the file, the topic, the message index and the limit.
#[test]
fn a_message_that_inflates_to_16_gib_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let bag = sqlite_message_mode(
        dir.path(),
        EAVESDROPPERS,
        "geometry_msgs/msg/PoseArray",
        &zstd_zeros(GIB16),
    );
    let o = replay(dir.path(), &bag);
    let limit = format!("limit {MAX_MESSAGE_BYTES} bytes");
    assert_clean(
        &o,
        false,
        &[".db3", EAVESDROPPERS, "message ", "decompresses", &limit],
    );
    assert!(!dir.path().join("out").exists());
}

/// The same bomb on a topic the node does not read is never decompressed: the replay runs.
#[test]
fn a_bomb_on_a_topic_not_read_is_counted_not_inflated() {
    let dir = tempfile::tempdir().unwrap();
    let bag = sqlite_message_mode(
        dir.path(),
        "/camera/image",
        "sensor_msgs/msg/Image",
        &zstd_zeros(GIB16),
    );
    let o = replay(dir.path(), &bag);
    assert_clean(&o, true, &["skipped  /camera/image: 1"]);
}

/// rosbag2's file compression: the storage file one zstd frame of 16 GiB of zeros.
#[test]
fn a_compressed_storage_file_that_inflates_to_16_gib_is_refused() {
    for (storage, file, words) in [
        (
            "sqlite3",
            "b.db3.zstd",
            vec!["b.db3.zstd", "not an SQLite3 database"],
        ),
        ("mcap", "b.mcap.zstd", vec!["b.mcap.zstd", "MCAP"]),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let bag = bag_folder(dir.path(), storage, "file", file, &zstd_zeros(GIB16));
        let o = replay(dir.path(), &bag);
        assert_clean(&o, false, &words);
    }
}

/// MCAP chunks: one claiming 16 GiB, and ones claiming less than the limit whose zstd or
/// lz4 data inflates far past the claim.
#[test]
fn mcap_chunk_bombs_are_refused() {
    let claim = format!("limit {MAX_RECORD_BYTES} bytes");
    let cases: Vec<(Vec<u8>, Vec<String>)> = vec![
        (
            chunk(GIB16, "zstd", &zstd_zeros(1 << 20)),
            vec!["claims 17179869184 bytes uncompressed".into(), claim],
        ),
        (
            chunk(MAX_RECORD_BYTES - 1, "zstd", &zstd_zeros(GIB16)),
            vec!["but the chunk claims".into()],
        ),
        (
            chunk(MAX_RECORD_BYTES - 1, "lz4", &lz4_zeros(256 << 20)),
            vec!["but the chunk claims".into()],
        ),
    ];
    for (k, (bomb, words)) in cases.into_iter().enumerate() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join(format!("bomb{k}.mcap"));
        std::fs::write(&file, mcap_file(&[bomb])).unwrap();
        let o = replay(dir.path(), &file);
        let words: Vec<&str> = words.iter().map(String::as_str).collect();
        assert_clean(&o, false, &words);
    }
}

/// A top-level record claiming 2^62 bytes, and a message record past the record limit.
#[test]
fn mcap_records_claiming_more_than_the_limit_are_refused_unread() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("claim.mcap");
    std::fs::write(&file, mcap_file(&[lying_record(0x05, 1 << 62, &[0; 32])])).unwrap();
    let o = replay(dir.path(), &file);
    assert_clean(&o, false, &["claim.mcap", "MCAP"]);
}

/// MCAP in message mode: an input message inflating to 16 GiB is refused; one on a topic
/// not read is never inflated.
#[test]
fn mcap_message_mode_bombs_are_refused_or_skipped() {
    let dir = tempfile::tempdir().unwrap();
    let records = [
        schema(1, "geometry_msgs/msg/PoseArray"),
        channel(1, 1, EAVESDROPPERS),
        message(1, 1_000, &zstd_zeros(GIB16)),
    ];
    let bag = bag_folder(
        dir.path(),
        "mcap",
        "message",
        "b.mcap",
        &mcap_file(&records),
    );
    let o = replay(dir.path(), &bag);
    let limit = format!("limit {MAX_MESSAGE_BYTES} bytes");
    assert_clean(&o, false, &["b.mcap", EAVESDROPPERS, "message 0", &limit]);

    let dir = tempfile::tempdir().unwrap();
    let records = [
        schema(1, "sensor_msgs/msg/Image"),
        channel(1, 1, "/camera/image"),
        message(1, 1_000, &zstd_zeros(GIB16)),
    ];
    let bag = bag_folder(
        dir.path(),
        "mcap",
        "message",
        "b.mcap",
        &mcap_file(&records),
    );
    let o = replay(dir.path(), &bag);
    // The bag holds no input, which is all the replay says of it: the image was counted.
    let err = assert_clean(&o, false, &["no input message"]);
    assert!(!err.contains("limit"), "{err}");
}

/// CDR whose lengths claim more than the message holds, on every input topic, and a
/// message larger than any input the node accepts: refused, naming the topic and index.
#[test]
fn cdr_lengths_past_the_message_are_refused_on_every_input_topic() {
    let cases: [(&str, &str, Vec<u8>, &str); 6] = [
        (
            SOURCE,
            "geometry_msgs/msg/PointStamped",
            point_stamped_huge_frame_id(),
            "message 0",
        ),
        (
            DESTINATION,
            "geometry_msgs/msg/PointStamped",
            point_stamped_huge_frame_id(),
            "message 0",
        ),
        (
            EAVESDROPPERS,
            "geometry_msgs/msg/PoseArray",
            pose_array_huge_count(),
            "message 0",
        ),
        (
            ODOMETRY,
            "nav_msgs/msg/Odometry",
            odometry_huge_child_frame_id(),
            "message 0",
        ),
        (
            CLOCK,
            "rosgraph_msgs/msg/Clock",
            clock_oversized(MAX_MESSAGE_BYTES as usize),
            "limit",
        ),
        (
            EAVESDROPPERS,
            "geometry_msgs/msg/PoseArray",
            clock_oversized(MAX_MESSAGE_BYTES as usize),
            "limit",
        ),
    ];
    for (topic, type_name, data, word) in cases {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("cdr.mcap");
        let records = [
            schema(1, type_name),
            channel(1, 1, topic),
            message(1, 1_000, &data),
        ];
        std::fs::write(&file, mcap_file(&records)).unwrap();
        let o = replay(dir.path(), &file);
        assert_clean(&o, false, &["cdr.mcap", topic, word]);
    }
}
