//! The binary run under an address-space limit (RLIMIT_AS, as `prlimit --as=N`).

use std::os::unix::process::CommandExt;
use std::process::{Command, Output};

/// The replay's declared ceiling (docs/replay.md, "Memory"), bytes.
pub const REPLAY_CEILING_BYTES: u64 = 512 << 20;

/// `relay_planner ARGS` with its address space limited to `limit_bytes`.
pub fn run_limited(args: &[&std::ffi::OsStr], limit_bytes: u64) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_relay_planner"));
    cmd.args(args);
    // SAFETY: setrlimit is async-signal-safe; nothing else runs between fork and exec.
    unsafe {
        cmd.pre_exec(move || {
            let lim = libc::rlimit {
                rlim_cur: limit_bytes,
                rlim_max: limit_bytes,
            };
            if libc::setrlimit(libc::RLIMIT_AS, &lim) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    cmd.output().expect("relay_planner runs")
}

/// Asserts that the run ended by its own hand: an exit code (no signal, so no abort and no
/// kill), no panic and no failed allocation, and, when it failed, an `error:` line with
/// every word of `expect` in it. Returns stderr.
pub fn assert_clean(o: &Output, expect_ok: bool, expect: &[&str]) -> String {
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(
        o.status.code().is_some(),
        "killed by a signal: {:?}\n{err}",
        o.status
    );
    assert!(!err.contains("panicked"), "{err}");
    assert!(!err.contains("memory allocation"), "{err}");
    if expect_ok {
        assert!(o.status.success(), "{err}");
    } else {
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(err.starts_with("error: "), "{err}");
    }
    for word in expect {
        assert!(err.contains(word), "expected '{word}' in:\n{err}");
    }
    err
}
