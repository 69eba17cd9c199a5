// Shared by the stand-in packages in `patches/` (each `build.rs` includes this file and
// calls `build`): copies a crate release from the cargo registry into `OUT_DIR`, applies the
// package's `fixes/*.patch` in order, and leaves a crate root that its `src/lib.rs`
// includes.
//
// The registry's copy is used when cargo has unpacked it already; otherwise cargo itself
// fetches it (`cargo metadata` on a throwaway manifest), so proxies, mirrors and
// `--offline` behave as for any other crate.

use std::env;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Which release a stand-in package builds.
struct Release {
    name: &'static str,
    version: &'static str,
}

/// Builds the patched copy of `release` in `OUT_DIR/<name>`.
fn build(release: Release) {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=../patched_crate.rs");
    println!("cargo:rerun-if-changed=fixes");
    let r = &release;
    let out = PathBuf::from(env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    let pristine = registry_copy(r).unwrap_or_else(|| fetch(r, &out));
    let dest = out.join(r.name);
    if dest.exists() {
        fs::remove_dir_all(&dest).unwrap_or_else(|e| fail(r, &format!("clearing {dest:?}: {e}")));
    }
    copy_tree(r, &pristine.join("src"), &dest.join("src"));

    let fixes_dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixes");
    let mut fixes: Vec<PathBuf> = fs::read_dir(&fixes_dir)
        .unwrap_or_else(|e| fail(r, &format!("reading {fixes_dir:?}: {e}")))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "patch"))
        .collect();
    fixes.sort();
    for fix in &fixes {
        apply(r, fix, &dest);
    }
    let root = dest.join("src/lib.rs");
    let text = fs::read_to_string(&root).unwrap_or_else(|e| fail(r, &format!("{root:?}: {e}")));
    fs::write(&root, without_inner_attributes(&text))
        .unwrap_or_else(|e| fail(r, &format!("{root:?}: {e}")));
}

fn fail(r: &Release, msg: &str) -> ! {
    panic!("patched {} {}: {msg}", r.name, r.version);
}

/// `$CARGO_HOME/registry/src/*/<name>-<version>`, if cargo finished unpacking it.
fn registry_copy(r: &Release) -> Option<PathBuf> {
    let home = env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")))?;
    let dirs = fs::read_dir(home.join("registry/src")).ok()?;
    let mut found: Vec<PathBuf> = dirs
        .filter_map(|d| {
            d.ok()
                .map(|d| d.path().join(format!("{}-{}", r.name, r.version)))
        })
        .filter(|p| p.join(".cargo-ok").exists() && p.join("src/lib.rs").exists())
        .collect();
    found.sort();
    found.into_iter().next()
}

/// Has cargo fetch and unpack the release, and returns where it put it.
fn fetch(r: &Release, out: &Path) -> PathBuf {
    let project = out.join("fetch-pristine");
    fs::create_dir_all(project.join("src"))
        .unwrap_or_else(|e| fail(r, &format!("{project:?}: {e}")));
    fs::write(
        project.join("Cargo.toml"),
        format!(
            "[package]\nname = \"fetch-pristine\"\nversion = \"0.0.0\"\nedition = \"2021\"\n\
             [dependencies]\n{} = \"={}\"\n[workspace]\n",
            r.name, r.version
        ),
    )
    .unwrap_or_else(|e| fail(r, &format!("{project:?}: {e}")));
    fs::write(project.join("src/lib.rs"), "").unwrap_or_else(|e| fail(r, &format!("{e}")));
    let cargo = env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let output = Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--manifest-path"])
        .arg(project.join("Cargo.toml"))
        .env_remove("CARGO_TARGET_DIR")
        .output()
        .unwrap_or_else(|e| fail(r, &format!("running cargo metadata: {e}")));
    if !output.status.success() {
        fail(
            r,
            &format!(
                "cargo metadata could not fetch the release: {}",
                String::from_utf8_lossy(&output.stderr)
            ),
        );
    }
    let meta: serde_json::Value = serde_json::from_slice(&output.stdout)
        .unwrap_or_else(|e| fail(r, &format!("cargo metadata output: {e}")));
    let manifest = meta["packages"]
        .as_array()
        .into_iter()
        .flatten()
        .find(|p| p["name"] == r.name && p["version"] == r.version)
        .and_then(|p| p["manifest_path"].as_str())
        .unwrap_or_else(|| fail(r, "cargo metadata did not list the release"));
    Path::new(manifest)
        .parent()
        .unwrap_or_else(|| fail(r, "manifest path has no parent"))
        .to_path_buf()
}

fn copy_tree(r: &Release, from: &Path, to: &Path) {
    fs::create_dir_all(to).unwrap_or_else(|e| fail(r, &format!("{to:?}: {e}")));
    for entry in fs::read_dir(from).unwrap_or_else(|e| fail(r, &format!("{from:?}: {e}"))) {
        let entry = entry.unwrap_or_else(|e| fail(r, &format!("{from:?}: {e}")));
        let path = entry.path();
        let target = to.join(entry.file_name());
        if path.is_dir() {
            copy_tree(r, &path, &target);
        } else {
            fs::copy(&path, &target).unwrap_or_else(|e| fail(r, &format!("{path:?}: {e}")));
        }
    }
}

/// Applies one unified diff (any number of files, paths `a/...` / `b/...` relative to the
/// crate root); a hunk that does not apply exactly stops the build.
fn apply(r: &Release, fix: &Path, crate_root: &Path) {
    let text = fs::read_to_string(fix).unwrap_or_else(|e| fail(r, &format!("{fix:?}: {e}")));
    for file_diff in split_files(&text) {
        let patch = diffy::Patch::from_str(&file_diff)
            .unwrap_or_else(|e| fail(r, &format!("{}: {e}", fix.display())));
        let rel = patch
            .modified()
            .and_then(|m| m.strip_prefix("b/"))
            .unwrap_or_else(|| fail(r, &format!("{}: no b/ path", fix.display())))
            .to_string();
        let path = crate_root.join(&rel);
        let original =
            fs::read_to_string(&path).unwrap_or_else(|e| fail(r, &format!("{path:?}: {e}")));
        let patched = diffy::apply(&original, &patch).unwrap_or_else(|e| {
            fail(
                r,
                &format!("{} does not apply to {rel}: {e}", fix.display()),
            )
        });
        fs::write(&path, patched).unwrap_or_else(|e| fail(r, &format!("{path:?}: {e}")));
    }
}

/// The per-file parts of a multi-file diff, each starting at its `--- ` line.
fn split_files(text: &str) -> Vec<String> {
    let mut parts: Vec<String> = Vec::new();
    let lines: Vec<&str> = text.lines().collect();
    for (i, line) in lines.iter().enumerate() {
        let starts = line.starts_with("--- ")
            && lines
                .get(i + 1)
                .is_some_and(|next| next.starts_with("+++ "));
        if starts {
            parts.push(String::new());
        }
        if let Some(part) = parts.last_mut() {
            part.push_str(line);
            part.push('\n');
        }
    }
    parts
}

/// The crate root without its inner doc comments and inner attributes, which `include!`
/// cannot take (they are lint levels and docs; `src/lib.rs` sets the lint levels).
fn without_inner_attributes(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut depth = 0usize;
    let mut in_attr = false;
    for line in text.lines() {
        let trimmed = line.trim_start();
        if !in_attr && trimmed.starts_with("//!") {
            continue;
        }
        if !in_attr && trimmed.starts_with("#![") {
            in_attr = true;
            depth = 0;
        }
        if in_attr {
            for c in line.chars() {
                match c {
                    '[' => depth += 1,
                    ']' => depth = depth.saturating_sub(1),
                    _ => {}
                }
            }
            if depth == 0 {
                in_attr = false;
            }
            continue;
        }
        out.push_str(line);
        out.push('\n');
    }
    out
}
