//! The house rules the source tree keeps, read from `src/` as text: no import circle between
//! sibling files (a path through what a directory's `mod.rs` imports counts as one into the
//! file it names), and no source file over 700 lines but the few allowed below.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

/// The most lines a source file may have.
const MAX_LINES: usize = 700;

/// Files allowed over [`MAX_LINES`], with why (paths from the crate's root).
const LONG_FILES: &[(&str, &str)] = &[];

/// The package's root: cargo sets `CARGO_MANIFEST_DIR` when it runs the test; set by hand
/// for the built test binary, it points the rules at another tree (an older commit's, say).
fn root() -> PathBuf {
    std::env::var_os("CARGO_MANIFEST_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")))
}

fn src_dir() -> PathBuf {
    root().join("src")
}

/// Every `.rs` file under `dir`, sorted.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut entries: Vec<PathBuf> = fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("reading {}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            out.extend(rust_files(&p));
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
    out
}

/// The module path of a library file: `src/bag/reader.rs` is `[bag, reader]`, `src/bag/mod.rs`
/// `[bag]`, `src/lib.rs` `[]`. `None` for the binary's `src/main.rs`.
fn module_of(src: &Path, file: &Path) -> Option<Vec<String>> {
    let rel = file.strip_prefix(src).expect("under src");
    let mut parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    let last = parts.pop().expect("a file name");
    let stem = last.strip_suffix(".rs").expect(".rs");
    match (parts.is_empty(), stem) {
        (true, "main") => None,
        (true, "lib") | (false, "mod") => Some(parts),
        _ => {
            parts.push(stem.to_string());
            Some(parts)
        }
    }
}

/// `text` with comments, string and character literals blanked out (so that neither a path
/// in a comment nor a brace in a string counts), lines kept.
fn strip(text: &str) -> String {
    let c: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    let blank = |out: &mut String, ch: char| out.push(if ch == '\n' { '\n' } else { ' ' });
    while i < c.len() {
        let next = c.get(i + 1).copied();
        if c[i] == '/' && next == Some('/') {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if c[i] == '/' && next == Some('*') {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    blank(&mut out, c[i]);
                    i += 1;
                }
            }
        } else if c[i] == 'r'
            && (next == Some('"') || next == Some('#'))
            && (i == 0 || !is_ident(c[i - 1]))
        {
            // A raw string: r"..." or r#"..."#.
            let mut j = i + 1;
            let mut hashes = 0;
            while c.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if c.get(j) != Some(&'"') {
                out.push(c[i]);
                i += 1;
                continue;
            }
            j += 1;
            while j < c.len() {
                if c[j] == '"' && (1..=hashes).all(|k| c.get(j + k) == Some(&'#')) {
                    j += 1 + hashes;
                    break;
                }
                blank(&mut out, c[j]);
                j += 1;
            }
            i = j;
        } else if c[i] == '"' {
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    i += 1;
                }
                if let Some(&ch) = c.get(i) {
                    blank(&mut out, ch);
                }
                i += 1;
            }
            i += 1;
        } else if c[i] == '\'' && next == Some('\\') {
            // An escaped character literal.
            i += 2;
            while i < c.len() && c[i] != '\'' {
                i += 1;
            }
            i += 1;
        } else if c[i] == '\'' && c.get(i + 2) == Some(&'\'') {
            i += 3;
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out
}

fn is_ident(ch: char) -> bool {
    ch.is_alphanumeric() || ch == '_'
}

/// Reads a path's segments from `c[*i..]` after a leading `crate::`, `super::` or `self::`
/// has been resolved to `base`; a `{...}` group gives one path per element.
fn read_path(c: &[char], i: &mut usize, base: Vec<String>, out: &mut Vec<Vec<String>>) {
    let skip_ws = |i: &mut usize| {
        while *i < c.len() && c[*i].is_whitespace() {
            *i += 1;
        }
    };
    let mut path = base;
    loop {
        skip_ws(i);
        if c.get(*i) == Some(&'{') {
            *i += 1;
            loop {
                skip_ws(i);
                match c.get(*i) {
                    None => return,
                    Some('}') => {
                        *i += 1;
                        return;
                    }
                    Some(',') => *i += 1,
                    Some(_) => {
                        let before = *i;
                        read_path(c, i, path.clone(), out);
                        if *i == before {
                            *i += 1;
                        }
                    }
                }
            }
        }
        let start = *i;
        while *i < c.len() && is_ident(c[*i]) {
            *i += 1;
        }
        if *i == start {
            break;
        }
        let word: String = c[start..*i].iter().collect();
        if word != "self" {
            path.push(word);
        }
        skip_ws(i);
        if c.get(*i) == Some(&':') && c.get(*i + 1) == Some(&':') {
            *i += 2;
        } else {
            break;
        }
    }
    out.push(path);
}

/// Every path the file of module `module` names through `crate::`, `super::` or `self::`,
/// made absolute. `super` counts from the module the path is written in, inline modules
/// (`mod tests { ... }`) included.
fn paths_named(module: &[String], text: &str) -> Vec<Vec<String>> {
    let c: Vec<char> = strip(text).chars().collect();
    let mut out = Vec::new();
    // Inline modules open at this point: name and the brace depth they opened at.
    let mut inline: Vec<(String, usize)> = Vec::new();
    let mut depth = 0usize;
    let mut pending_mod: Option<String> = None;
    let mut i = 0;
    while i < c.len() {
        let ch = c[i];
        if ch == '{' {
            if let Some(name) = pending_mod.take() {
                inline.push((name, depth));
            }
            depth += 1;
            i += 1;
            continue;
        }
        if ch == '}' {
            depth = depth.saturating_sub(1);
            if inline.last().is_some_and(|(_, d)| *d == depth) {
                inline.pop();
            }
            i += 1;
            continue;
        }
        if ch == ';' {
            pending_mod = None;
        }
        if !is_ident(ch) || (i > 0 && is_ident(c[i - 1])) {
            i += 1;
            continue;
        }
        let start = i;
        while i < c.len() && is_ident(c[i]) {
            i += 1;
        }
        let word: String = c[start..i].iter().collect();
        if word == "mod" {
            let mut j = i;
            while j < c.len() && c[j].is_whitespace() {
                j += 1;
            }
            let s = j;
            while j < c.len() && is_ident(c[j]) {
                j += 1;
            }
            if j > s {
                pending_mod = Some(c[s..j].iter().collect());
                i = j;
            }
            continue;
        }
        if !matches!(word.as_str(), "crate" | "super" | "self") {
            continue;
        }
        let mut base: Vec<String> = if word == "crate" {
            Vec::new()
        } else {
            module
                .iter()
                .cloned()
                .chain(inline.iter().map(|(n, _)| n.clone()))
                .collect()
        };
        if word == "super" {
            base.pop();
        }
        // `::` must follow (not so in `pub(super)` or `self.x`); then any further `super`s.
        let mut j = i;
        let is_path = loop {
            while j < c.len() && c[j].is_whitespace() {
                j += 1;
            }
            if !(c.get(j) == Some(&':') && c.get(j + 1) == Some(&':')) {
                break false;
            }
            j += 2;
            while j < c.len() && c[j].is_whitespace() {
                j += 1;
            }
            let s = j;
            while j < c.len() && is_ident(c[j]) {
                j += 1;
            }
            if c[s..j].iter().collect::<String>() == "super" {
                base.pop();
                continue;
            }
            j = s;
            break true;
        };
        if !is_path {
            continue;
        }
        i = j;
        read_path(&c, &mut i, base, &mut out);
    }
    out
}

/// The directories' import graphs: for each directory (its module path), the edges between
/// its files and subdirectories, each with the file that makes it.
type Graphs = BTreeMap<Vec<String>, BTreeMap<String, BTreeMap<String, String>>>;

/// Sibling nodes of each directory: its files (not `mod.rs`, `lib.rs`, `main.rs`) and its
/// subdirectories, by module name.
fn nodes(files: &[(PathBuf, Vec<String>)]) -> BTreeMap<Vec<String>, BTreeSet<String>> {
    let mut out: BTreeMap<Vec<String>, BTreeSet<String>> = BTreeMap::new();
    for (_, module) in files {
        for n in 1..=module.len() {
            out.entry(module[..n - 1].to_vec())
                .or_default()
                .insert(module[n - 1].clone());
        }
    }
    out
}

/// What a directory's `mod.rs` (or `lib.rs`) holds at its top level that its children can
/// name through it: the names its `use` declarations bind (of any visibility, as a child sees
/// its parent's private imports too), each to the absolute path it binds; the modules it
/// glob-imports (`use b::*`); and the names it defines itself.
#[derive(Debug, Default)]
struct Imports {
    named: BTreeMap<String, Vec<String>>,
    globs: Vec<Vec<String>>,
    defined: BTreeSet<String>,
}

/// The tokens of a `use` tree: identifiers, `::`, `{`, `}`, `,` and `*`.
fn use_tokens(c: &[char]) -> Vec<String> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < c.len() {
        if is_ident(c[i]) {
            let s = i;
            while i < c.len() && is_ident(c[i]) {
                i += 1;
            }
            out.push(c[s..i].iter().collect());
        } else if c[i] == ':' && c.get(i + 1) == Some(&':') {
            out.push("::".to_string());
            i += 2;
        } else {
            if !c[i].is_whitespace() {
                out.push(c[i].to_string());
            }
            i += 1;
        }
    }
    out
}

/// Reads one `use` tree from `t[*i..]` under `prefix`: each path it names, as written, with
/// the name it binds (`None` for a glob); `self` in a group binds the group's module.
fn use_tree(
    t: &[String],
    i: &mut usize,
    mut prefix: Vec<String>,
    out: &mut Vec<(Vec<String>, Option<String>)>,
) {
    loop {
        let Some(tok) = t.get(*i) else { return };
        *i += 1;
        match tok.as_str() {
            "{" => {
                while let Some(tok) = t.get(*i) {
                    match tok.as_str() {
                        "}" => {
                            *i += 1;
                            break;
                        }
                        "," => *i += 1,
                        _ => {
                            let before = *i;
                            use_tree(t, i, prefix.clone(), out);
                            if *i == before {
                                *i += 1;
                            }
                        }
                    }
                }
                return;
            }
            "*" => {
                out.push((prefix, None));
                return;
            }
            w if w.chars().all(is_ident) => {
                // `self` in a group (`b::{self, X}`) names the group's module.
                if w != "self" || prefix.is_empty() {
                    prefix.push(w.to_string());
                }
                if t.get(*i).map(String::as_str) == Some("::") {
                    *i += 1;
                    continue;
                }
                let mut name = prefix.last().cloned();
                if t.get(*i).map(String::as_str) == Some("as") {
                    name = t.get(*i + 1).cloned();
                    *i += 2;
                }
                out.push((prefix, name));
                return;
            }
            // A leading `::` (an extern crate) or anything unexpected.
            _ => return,
        }
    }
}

/// The top-level [`Imports`] of the directory file of module `module`, whose subdirectories
/// and files are `children`. A `use` path is made absolute from `crate`, `self`, `super` or a
/// child's name (2018 paths); a path into another crate is left out.
fn imports_of(module: &[String], children: &BTreeSet<String>, text: &str) -> Imports {
    let c: Vec<char> = strip(text).chars().collect();
    let absolute = |raw: &[String]| -> Option<Vec<String>> {
        let (first, rest) = raw.split_first()?;
        let mut base = match first.as_str() {
            "crate" => Vec::new(),
            "self" => module.to_vec(),
            "super" => module[..module.len().checked_sub(1)?].to_vec(),
            w if children.contains(w) => module.iter().cloned().chain([w.to_string()]).collect(),
            _ => return None,
        };
        for w in rest {
            if w == "super" {
                base.pop()?;
            } else {
                base.push(w.clone());
            }
        }
        Some(base)
    };
    let mut out = Imports::default();
    let mut depth = 0usize;
    let mut i = 0;
    while i < c.len() {
        match c[i] {
            '{' => depth += 1,
            '}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        if !is_ident(c[i]) || (i > 0 && is_ident(c[i - 1])) {
            i += 1;
            continue;
        }
        let start = i;
        while i < c.len() && is_ident(c[i]) {
            i += 1;
        }
        if depth > 0 {
            continue;
        }
        let word: String = c[start..i].iter().collect();
        if word == "use" {
            let end = (i..c.len()).find(|&j| c[j] == ';').unwrap_or(c.len());
            let tokens = use_tokens(&c[i..end]);
            let mut paths = Vec::new();
            use_tree(&tokens, &mut 0, Vec::new(), &mut paths);
            for (raw, name) in paths {
                let Some(path) = absolute(&raw) else { continue };
                match name {
                    Some(name) if name != "_" => {
                        out.named.insert(name, path);
                    }
                    Some(_) => {}
                    None => out.globs.push(path),
                }
            }
            i = end;
        } else if matches!(
            word.as_str(),
            "fn" | "struct"
                | "enum"
                | "union"
                | "trait"
                | "type"
                | "const"
                | "static"
                | "mod"
                | "macro_rules"
        ) {
            let mut j = i;
            while j < c.len() && (c[j].is_whitespace() || c[j] == '!') {
                j += 1;
            }
            let s = j;
            while j < c.len() && is_ident(c[j]) {
                j += 1;
            }
            if j > s {
                out.defined.insert(c[s..j].iter().collect());
            }
        }
    }
    out
}

/// The paths `path` names once the directory files' imports are followed: a step
/// `dir::X` where `X` is no file or subdirectory of `dir` goes to what `dir`'s `mod.rs`
/// binds `X` to. An `X` it neither binds nor defines itself goes to each module it
/// glob-imports (one path per glob; a single glob is the usual case); an `X` it defines
/// itself stays where it is.
fn resolve(
    path: Vec<String>,
    imports: &BTreeMap<Vec<String>, Imports>,
    nodes: &BTreeMap<Vec<String>, BTreeSet<String>>,
) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let mut todo = vec![(path, 0)];
    while let Some((path, steps)) = todo.pop() {
        let mut next = Vec::new();
        for k in 0..path.len() {
            let (dir, name) = (&path[..k], &path[k]);
            if nodes.get(dir).is_some_and(|n| n.contains(name)) {
                continue;
            }
            if let Some(imp) = imports.get(dir) {
                if let Some(target) = imp.named.get(name) {
                    next.push(target.iter().chain(&path[k + 1..]).cloned().collect());
                } else if !imp.defined.contains(name) {
                    for glob in &imp.globs {
                        next.push(glob.iter().chain(&path[k..]).cloned().collect());
                    }
                }
            }
            break;
        }
        // A bound on the steps, in case two files' imports name each other.
        if next.is_empty() || steps >= 16 {
            out.push(path);
        } else {
            todo.extend(next.into_iter().map(|p| (p, steps + 1)));
        }
    }
    out
}

/// The graphs of the tree at `src`; see [`graphs_of`].
fn graphs(src: &Path) -> Graphs {
    let files: Vec<(String, Vec<String>, String)> = rust_files(src)
        .into_iter()
        .filter_map(|f| {
            let module = module_of(src, &f)?;
            let text = fs::read_to_string(&f).expect("a source file");
            let name = f.strip_prefix(src.parent().unwrap()).unwrap();
            Some((name.display().to_string(), module, text))
        })
        .collect();
    graphs_of(&files)
}

/// The graphs of a tree given as its files (name, module path, text): an edge `a -> b` in a
/// directory where a file in `a` names a path into sibling `b` (a file of the directory or a
/// subdirectory), directly or through what a directory's `mod.rs` (or `lib.rs`) imports
/// (`super::X` where `mod.rs` has `pub use b::X`). A directory's own `mod.rs` (or `lib.rs`)
/// using its children, and a child using what its parent's `mod.rs` defines, make no edge.
fn graphs_of(files: &[(String, Vec<String>, String)]) -> Graphs {
    let modules: Vec<(PathBuf, Vec<String>)> = files
        .iter()
        .map(|(name, module, _)| (PathBuf::from(name), module.clone()))
        .collect();
    let nodes = nodes(&modules);
    let imports: BTreeMap<Vec<String>, Imports> = files
        .iter()
        .filter(|(name, module, _)| {
            module.is_empty() || Path::new(name).file_name().is_some_and(|f| f == "mod.rs")
        })
        .map(|(_, module, text)| {
            let none = BTreeSet::new();
            let children = nodes.get(module).unwrap_or(&none);
            (module.clone(), imports_of(module, children, text))
        })
        .collect();
    let mut out = Graphs::new();
    for (name, module, text) in files {
        for path in paths_named(module, text)
            .into_iter()
            .flat_map(|p| resolve(p, &imports, &nodes))
        {
            let common = module.iter().zip(&path).take_while(|(a, b)| a == b).count();
            let (Some(from), Some(to)) = (module.get(common), path.get(common)) else {
                continue;
            };
            let dir = module[..common].to_vec();
            if !nodes.get(&dir).is_some_and(|n| n.contains(to)) {
                continue;
            }
            out.entry(dir)
                .or_default()
                .entry(from.clone())
                .or_default()
                .entry(to.clone())
                .or_insert_with(|| name.clone());
        }
    }
    out
}

/// Circles in one directory's graph, each as its nodes in order (first repeated at the
/// end); every circular part of the graph gives at least one.
fn circles(graph: &BTreeMap<String, BTreeMap<String, String>>) -> Vec<Vec<String>> {
    fn visit(
        n: &str,
        graph: &BTreeMap<String, BTreeMap<String, String>>,
        done: &mut BTreeSet<String>,
        stack: &mut Vec<String>,
        found: &mut Vec<Vec<String>>,
    ) {
        if done.contains(n) {
            return;
        }
        if let Some(at) = stack.iter().position(|s| s == n) {
            let mut circle = stack[at..].to_vec();
            circle.push(n.to_string());
            found.push(circle);
            return;
        }
        stack.push(n.to_string());
        for to in graph.get(n).into_iter().flat_map(|e| e.keys()) {
            visit(to, graph, done, stack, found);
        }
        stack.pop();
        done.insert(n.to_string());
    }
    let mut done = BTreeSet::new();
    let mut found = Vec::new();
    for n in graph.keys() {
        visit(n, graph, &mut done, &mut Vec::new(), &mut found);
    }
    found
}

#[test]
fn no_import_circle_between_sibling_files() {
    let graphs = graphs(&src_dir());
    let mut report = Vec::new();
    for (dir, graph) in &graphs {
        let dir = if dir.is_empty() {
            "src/".to_string()
        } else {
            format!("src/{}/", dir.join("/"))
        };
        for circle in circles(graph) {
            let why: Vec<String> = circle
                .windows(2)
                .map(|w| format!("{} -> {} ({})", w[0], w[1], graph[&w[0]][&w[1]]))
                .collect();
            report.push(format!(
                "in {dir}: {} [{}]",
                circle.join(" -> "),
                why.join("; ")
            ));
        }
    }
    assert!(
        report.is_empty(),
        "import circles between sibling files (a shared item belongs in a lower file both \
         use):\n{}",
        report.join("\n")
    );
}

#[test]
fn the_checker_sees_the_ways_a_file_names_a_sibling() {
    let m = |s: &str| s.split('/').map(String::from).collect::<Vec<_>>();
    let named = |module: &str, text: &str| -> BTreeSet<String> {
        paths_named(&m(module), text)
            .into_iter()
            .map(|p| p.join("/"))
            .collect()
    };
    let text = "use super::b::X;\nuse super::{c, d::Y};\nfn f() { super::e::g(); }\n\
                use crate::a::h::Z; // super::commented::Out\nlet s = \"super::quoted::Out\";\n\
                pub(super) fn k() {}\nmod tests { use super::*; use super::super::i::W; }";
    let got = named("a/f", text);
    for want in ["a/b/X", "a/c", "a/d/Y", "a/e/g", "a/h/Z", "a/f", "a/i/W"] {
        assert!(got.contains(want), "{want} missing from {got:?}");
    }
    assert!(got
        .iter()
        .all(|p| !p.contains("commented") && !p.contains("quoted")));
    assert_eq!(named("output", "use crate::plot::{self, PlotError};"), {
        ["plot", "plot/PlotError"].map(String::from).into()
    });
    let mut graph = BTreeMap::new();
    for (a, b) in [("a", "b"), ("b", "c"), ("c", "a"), ("c", "d")] {
        graph
            .entry(a.to_string())
            .or_insert_with(BTreeMap::new)
            .insert(b.to_string(), String::new());
    }
    assert_eq!(circles(&graph), vec![m("a/b/c/a")]);
}

#[test]
fn the_checker_follows_what_a_parent_mod_rs_imports() {
    let file = |name: &str, text: &str| {
        let module = module_of(Path::new("src"), Path::new(name)).expect("a library file");
        (name.to_string(), module, text.to_string())
    };
    let files = [
        file("src/lib.rs", "pub mod d;\npub mod e;\npub use d::X as Top;"),
        file(
            "src/d/mod.rs",
            "mod a; mod b; mod c; mod h; mod k;\n\
             pub use b::X;\npub(crate) use c::{Y as Z, W};\npub use self::k::K;\n\
             use crate::d::h::H;\npub struct Own;\npub fn own() {}\n\
             mod tests { pub use super::h::NotTop; }",
        ),
        // An import of `mod.rs` is an edge to the file it names, aliases and groups
        // included; what `mod.rs` defines itself is no edge.
        file(
            "src/d/a.rs",
            "use super::{X, Own};\n\
             fn f() -> super::Z { crate::d::W; super::own(); super::K }",
        ),
        file("src/d/b.rs", "pub struct X; fn f() { super::a::f() }"),
        // Only `mod.rs`'s top level counts, not its inline modules.
        file(
            "src/d/c.rs",
            "pub struct Y; pub struct W; use super::NotTop;",
        ),
        // Through `lib.rs`'s alias and then `d`'s import; through a private import.
        file("src/d/h.rs", "use crate::Top;"),
        file("src/d/k.rs", "use super::{H, Own}; pub struct K;"),
        // A glob import: an edge for what `mod.rs` does not define itself.
        file(
            "src/e/mod.rs",
            "mod f; mod g; mod j;\npub use g::*;\npub struct Own;",
        ),
        file("src/e/f.rs", "use super::G;"),
        file("src/e/g.rs", "pub struct G; pub struct Own;"),
        file("src/e/j.rs", "use super::Own;"),
    ];
    let graphs = graphs_of(&files);
    let edges = |dir: &str, from: &str| -> Vec<String> {
        graphs[&vec![dir.to_string()]]
            .get(from)
            .map(|e| e.keys().cloned().collect())
            .unwrap_or_default()
    };
    assert_eq!(edges("d", "a"), ["b", "c", "k"]);
    assert_eq!(edges("d", "b"), ["a"]);
    assert!(edges("d", "c").is_empty());
    assert_eq!(edges("d", "h"), ["b"]);
    assert_eq!(edges("d", "k"), ["h"]);
    assert_eq!(edges("e", "f"), ["g"]);
    assert!(edges("e", "j").is_empty());
    let m = |s: &str| s.split('/').map(String::from).collect::<Vec<_>>();
    assert_eq!(circles(&graphs[&m("d")]), vec![m("a/b/a")]);
}

#[test]
fn no_source_file_over_700_lines() {
    let root = root();
    let mut long = Vec::new();
    for file in rust_files(&src_dir()) {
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
