//! The path reader: a file's module path, its text with comments and literals blanked, and
//! every `crate::`, `super::` or `self::` path it names, made absolute.

use std::path::Path;

/// The module path of a library file: `src/bag/reader.rs` is `[bag, reader]`, `src/bag/mod.rs`
/// `[bag]`, `src/lib.rs` `[]`. `None` for the binary's `src/main.rs`.
pub(crate) fn module_of(src: &Path, file: &Path) -> Option<Vec<String>> {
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
pub(crate) fn strip(text: &str) -> String {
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

pub(crate) fn is_ident(ch: char) -> bool {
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
pub(crate) fn paths_named(module: &[String], text: &str) -> Vec<Vec<String>> {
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
