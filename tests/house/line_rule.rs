//! The rule of no source file over 700 lines but the few allowed below, with why: the
//! library's and the binary's under `src/`, and the tests' under `tests/`.

use std::fs;

use crate::files::{root, rust_files, src_dir};

/// The most lines a source file (of `src/` or `tests/`) may have.
const MAX_LINES: usize = 700;

/// Files allowed over [`MAX_LINES`], with why (paths from the crate's root).
const LONG_FILES: &[(&str, &str)] = &[];

#[test]
fn no_source_file_over_700_lines() {
    let root = root();
    let mut long = Vec::new();
    let mut files = rust_files(&src_dir());
    let tests = root.join("tests");
    if tests.is_dir() {
        files.extend(rust_files(&tests));
    }
    for file in files {
        let lines = fs::read_to_string(&file)
            .expect("a source file")
            .lines()
            .count();
        let name = file.strip_prefix(&root).unwrap().display().to_string();
        let allowed = LONG_FILES.iter().any(|(p, _)| *p == name);
        if lines > MAX_LINES && !allowed {
            long.push(format!("{name}: {lines} lines"));
        } else if lines <= MAX_LINES && allowed {
            long.push(format!(
                "{name}: {lines} lines, no longer needs its place in LONG_FILES"
            ));
        }
    }
    for (path, _) in LONG_FILES {
        if !root.join(path).exists() {
            long.push(format!(
                "{path}: gone, no longer needs its place in LONG_FILES"
            ));
        }
    }
    assert!(
        long.is_empty(),
        "source files over {MAX_LINES} lines (split them by job, or allow one in LONG_FILES \
         with the reason), or allowed ones that are not:\n{}",
        long.join("\n")
    );
}
