//! The rule of no import circle between sibling files, and the checks that the path reader
//! and the graph see what they must.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use crate::files::src_dir;
use crate::graph::{circles, graphs, graphs_of};
use crate::paths::{module_of, paths_named};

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
