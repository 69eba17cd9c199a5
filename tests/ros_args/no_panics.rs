//! No panics: odd and random argument vectors from a vocabulary of options and rules, good
//! and bad; user arguments pass through; accepted remaps round-trip and resolve.

use proptest::prelude::*;
use relay_planner::ros_args::{
    apply_remaps, domain_id_from_env, parse, resolve_topic, validate_namespace, validate_node_name,
    ParamOverride, Remap, RemapKind,
};

use crate::support::{args, remap};

/// Pieces that make up odd argument vectors: every option, rules good and bad, and text that
/// trips up lexers (multi-byte characters, lone colons, backslashes).
const VOCABULARY: &[&str] = &[
    "--ros-args",
    "--",
    "-p",
    "--param",
    "-r",
    "--remap",
    "--params-file",
    "--log-level",
    "--log-config-file",
    "--log-file-name",
    "-e",
    "--enclave",
    "--disable-rosout-logs",
    "--enable-stdout-logs",
    "",
    ":",
    ":=",
    "::=",
    "a:=",
    ":=a",
    "a:=b",
    "__node:=x",
    "__ns:=/",
    "__ns:=",
    "__name:=é",
    "n:__ns:=/a",
    "~",
    "~/",
    "~/:=~",
    "rostopic://",
    "rosservice://:=",
    "r:rostopic://a:=b",
    "\\",
    "\\1:=\\9",
    "*",
    "**:=*",
    "{node}",
    "é:=ü",
    "ünï:cödé:=ß",
    "a.b.:=.",
    "/",
    "//",
    "debug",
    "x:=DEBUG",
    "horizon_s:=[1, [2]]",
    "\u{0}",
    "a\u{0}:=b",
    "-",
    "---ros-args",
];

fn check_no_panic(list: &[String]) {
    if let Ok(parsed) = parse(list) {
        // Whatever parses resolves without panicking too.
        let _ = parsed.resolve_topic("plan");
        let _ = parsed.node_params();
        let _ = parsed.fully_qualified_name();
        for arg in list {
            let _ = parsed.resolve_topic(arg);
        }
    }
    for arg in list {
        let _ = Remap::parse(arg);
        let _ = ParamOverride::parse(arg);
        let _ = resolve_topic(arg, "/uav1", "planner");
        let _ = resolve_topic("plan", arg, "planner");
        let _ = resolve_topic("plan", "/uav1", arg);
        let _ = apply_remaps(arg, &[remap("a:=b"), remap("~/x:=/y")], "/uav1", "planner");
        let _ = domain_id_from_env(Some(arg));
        let _ = validate_namespace(arg);
        let _ = validate_node_name(arg);
    }
}

#[test]
fn odd_argument_vectors_never_panic() {
    let n = VOCABULARY.len();
    // Every pair and a spread of triples of vocabulary words, with and without a section.
    for (a, first) in VOCABULARY.iter().enumerate() {
        for (b, second) in VOCABULARY.iter().enumerate() {
            check_no_panic(&args(&[first, second]));
            check_no_panic(&args(&["--ros-args", first, second]));
            let third = VOCABULARY[(a * 7 + b * 13) % n];
            check_no_panic(&args(&["--ros-args", first, second, third]));
        }
    }
}

fn odd_word() -> impl Strategy<Value = String> {
    prop_oneof![
        proptest::sample::select(VOCABULARY).prop_map(str::to_owned),
        "[-_:=/~{}.*\\\\a-c0-2 é]{0,12}",
        any::<String>(),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn random_argument_vectors_never_panic(words in proptest::collection::vec(odd_word(), 0..10)) {
        check_no_panic(&words);
        let mut sectioned = vec!["--ros-args".to_owned()];
        sectioned.extend(words.iter().cloned());
        check_no_panic(&sectioned);
    }

    #[test]
    fn user_arguments_pass_through_unchanged(
        words in proptest::collection::vec("[a-z0-9=:./-]{0,8}", 0..8)
    ) {
        // Without --ros-args every word is the program's, in order.
        let words: Vec<String> = words.into_iter().filter(|w| w != "--ros-args").collect();
        let parsed = parse(&words).unwrap();
        prop_assert_eq!(parsed.user_args, words);
    }

    #[test]
    fn accepted_remaps_round_trip_and_resolve(rule in "[a-c_/~:=]{1,10}") {
        if let Ok(r) = Remap::parse(&rule) {
            prop_assert_eq!(Remap::parse(&r.to_string()), Ok(r.clone()));
            if let RemapKind::Name { from, to, .. } = &r.kind {
                // Every accepted rule resolves against a valid node.
                prop_assert!(resolve_topic(from, "/uav1", "planner").is_ok(), "{}", from);
                prop_assert!(resolve_topic(to, "/uav1", "planner").is_ok(), "{}", to);
            }
        }
    }
}
