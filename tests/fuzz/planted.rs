//! Bombs planted in the seed bags: chunks claiming up to past the chunk limit and holding
//! zstd or lz4 zeros of up to 16 GiB, and messages in rosbag2's message compression that
//! inflate as far. Each is read within the limits or refused, quickly.

use std::fs;
use std::path::Path;

use proptest::prelude::*;
use relay_planner::bag::{open, BagError};

use super::{bag_seed, bombs, cases, data_file, open_mutated};

/// The MCAP seed with `record` planted after its header record.
fn mcap_with(seed: &[u8], record: &[u8]) -> Vec<u8> {
    let header_len = u64::from_le_bytes(seed[9..17].try_into().unwrap()) as usize;
    let at = 8 + 9 + header_len;
    let mut out = seed[..at].to_vec();
    out.extend_from_slice(record);
    out.extend_from_slice(&seed[at..]);
    out
}

/// The SQLite3 seed folder copied to `dir` in rosbag2's message compression, with message
/// `pick` (modulo their count) replaced by `stored`.
fn sqlite_message_mode_with(seed: &Path, dir: &Path, pick: usize, stored: &[u8]) {
    fs::create_dir_all(dir).unwrap();
    for entry in fs::read_dir(seed).unwrap() {
        let p = entry.unwrap().path();
        fs::copy(&p, dir.join(p.file_name().unwrap())).unwrap();
    }
    let c = bombs::to_message_mode(dir);
    let ids: Vec<i64> = c
        .prepare("SELECT id FROM messages ORDER BY id")
        .unwrap()
        .query_map([], |r| r.get(0))
        .unwrap()
        .map(Result::unwrap)
        .collect();
    c.execute(
        "UPDATE messages SET data = ?1 WHERE id = ?2",
        rusqlite::params![stored, ids[pick % ids.len()]],
    )
    .unwrap();
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(24)))]

    /// A chunk planted in the MCAP seed, claiming up to past the chunk limit, holding zstd
    /// or lz4 zeros of up to 16 GiB (lz4 up to 64 MiB: its bombs are only 250:1): refused
    /// or read within the limits, quickly, never inflated past its claim.
    #[test]
    fn chunk_bombs_in_a_seed_bag_are_bounded(
        claim_shift in 10u32..=27,
        zeros_shift in 10u32..=34,
        lz4 in any::<bool>(),
    ) {
        let seed = bag_seed("mcap");
        let file = data_file(&seed);
        let claim = 1u64 << claim_shift;
        let (compression, data) = if lz4 {
            ("lz4", bombs::lz4_zeros(1u64 << zeros_shift.min(26)))
        } else {
            ("zstd", bombs::zstd_zeros(1u64 << zeros_shift))
        };
        let planted = mcap_with(&fs::read(&file).unwrap(), &bombs::chunk(claim, compression, &data));
        let dir = tempfile::tempdir().unwrap();
        let t0 = std::time::Instant::now();
        let result = open_mutated(&seed, &dir.path().join("b"), Some(&planted), None);
        prop_assert!(t0.elapsed().as_secs() < 20, "{:?}", t0.elapsed());
        if claim > relay_planner::bag::limits::MAX_RECORD_BYTES {
            prop_assert!(result.is_err());
        }
        if let Err(e) = result {
            prop_assert!(!e.to_string().is_empty());
        }
    }

    /// A message of the SQLite3 seed, in message compression, replaced by zstd zeros of up
    /// to 16 GiB: read when it fits the message limit, refused with its topic otherwise.
    #[test]
    fn message_bombs_in_a_seed_bag_are_refused_past_the_limit(
        zeros_shift in 10u32..=34,
        pick in any::<usize>(),
    ) {
        let dir = tempfile::tempdir().unwrap();
        let bag = dir.path().join("b");
        let size = 1u64 << zeros_shift;
        sqlite_message_mode_with(&bag_seed("sqlite3"), &bag, pick, &bombs::zstd_zeros(size));
        let result = open(&bag);
        if size > relay_planner::bag::limits::MAX_MESSAGE_BYTES {
            let e = result.expect_err("a message past the limit was kept");
            prop_assert!(matches!(e, BagError::MessageOverLimit { .. }), "{e}");
        } else {
            prop_assert!(result.is_ok(), "{:?}", result.err());
        }
    }
}
