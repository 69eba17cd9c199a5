//! Text files at their size limit and one byte past it: a bag's `metadata.yaml` and a
//! parameter file, read under the ceiling.

use std::ffi::OsStr;

use relay_planner::model::limits::MAX_TEXT_FILE_BYTES;

use crate::run::{assert_clean, run_limited, REPLAY_CEILING_BYTES};

/// `text` padded with a YAML comment to exactly `len` bytes.
fn padded(text: &str, len: u64) -> String {
    let mut s = text.to_string();
    s.push('#');
    while (s.len() as u64) < len - 1 {
        s.push('x');
    }
    s.push('\n');
    assert_eq!(s.len() as u64, len);
    s
}

#[test]
fn a_metadata_file_at_its_limit_is_read_and_one_byte_more_refused() {
    let dir = tempfile::tempdir().unwrap();
    let params = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/bag/short.yaml");
    let bag = dir.path().join("in");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_relay_planner"))
        .args([
            "make-bag",
            "--scenario",
            "static",
            "--duration-s",
            "3",
            "--params",
            params,
        ])
        .arg(&bag)
        .output()
        .unwrap();
    assert!(o.status.success());
    let meta = bag.join("metadata.yaml");
    let text = std::fs::read_to_string(&meta).unwrap();
    for (k, (len, ok)) in [
        (MAX_TEXT_FILE_BYTES, true),
        (MAX_TEXT_FILE_BYTES + 1, false),
    ]
    .into_iter()
    .enumerate()
    {
        std::fs::write(&meta, padded(&text, len)).unwrap();
        let out = dir.path().join(format!("out{k}"));
        let args: Vec<&OsStr> = vec![
            "replay".as_ref(),
            "--params".as_ref(),
            params.as_ref(),
            "-o".as_ref(),
            out.as_os_str(),
            bag.as_os_str(),
        ];
        let o = run_limited(&args, REPLAY_CEILING_BYTES);
        let limit = MAX_TEXT_FILE_BYTES.to_string();
        let words: &[&str] = if ok { &[] } else { &["metadata.yaml", &limit] };
        assert_clean(&o, ok, words);
    }
}

#[test]
fn a_parameter_file_at_its_limit_is_read_and_one_byte_more_refused() {
    let dir = tempfile::tempdir().unwrap();
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/bag/short.yaml"))
            .unwrap();
    for (len, ok) in [
        (MAX_TEXT_FILE_BYTES, true),
        (MAX_TEXT_FILE_BYTES + 1, false),
    ] {
        let file = dir.path().join(format!("p{len}.yaml"));
        std::fs::write(&file, padded(&text, len)).unwrap();
        let args: Vec<&OsStr> = vec![
            "plan".as_ref(),
            "--params".as_ref(),
            file.as_os_str(),
            "--json".as_ref(),
        ];
        let o = run_limited(&args, REPLAY_CEILING_BYTES);
        let limit = MAX_TEXT_FILE_BYTES.to_string();
        let name = file.file_name().unwrap().to_string_lossy().into_owned();
        let words: &[&str] = if ok { &[] } else { &[&name, &limit] };
        assert_clean(&o, ok, words);
    }
}
