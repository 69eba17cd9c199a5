//! The import graph of each directory: the paths a file names, followed through what the
//! directory files (`mod.rs`, `lib.rs`) import, as edges between sibling files; and its circles.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

use crate::files::rust_files;
use crate::paths::{is_ident, module_of, paths_named, strip};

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
pub(crate) fn graphs(src: &Path) -> Graphs {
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
pub(crate) fn graphs_of(files: &[(String, Vec<String>, String)]) -> Graphs {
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
pub(crate) fn circles(graph: &BTreeMap<String, BTreeMap<String, String>>) -> Vec<Vec<String>> {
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
