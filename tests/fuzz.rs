//! Mutation fuzzing of every door that reads outside bytes: the CDR decoders of the node's
//! inputs, parameter services and lifecycle `change_state` requests, the parameter-file parser, the bag readers (MCAP and
//! SQLite3) and the node's mission state file. Each target starts from the seed corpus in `tests/fuzz/corpus/` (regenerated
//! by `cargo test --release --test fuzz -- --ignored write_corpus`), applies random byte
//! mutations, and requires a value or a clear error: never a panic, and nothing accepted
//! that breaks the rules. The `--ros-args` parser has its own in `tests/ros_args/`.
//!
//! Bombs (`tests/ceiling/bombs.rs`: zstd and lz4 data inflating to gigabytes, chunks
//! claiming more than they hold) are planted in the seed bags too; the real binary meets
//! them under its memory ceiling in `tests/ceiling/`.
//!
//! The case count is bounded for CI; `FUZZ_CASES=100000 cargo test --release --test fuzz`
//! runs longer. A crash found becomes a regression test below (`regressions`).

use std::fs;
use std::path::{Path, PathBuf};

use proptest::prelude::*;
use relay_planner::bag::{open, BagError};
use relay_planner::engine::state::MissionState;
use relay_planner::engine::{fallback, Engine};
use relay_planner::msgs::geometry_msgs::{Point, PointStamped, Pose, PoseArray, Quaternion};
use relay_planner::msgs::lifecycle_msgs::{ChangeStateRequest, Transition};
use relay_planner::msgs::nav_msgs::Odometry;
use relay_planner::msgs::rosgraph_msgs::Clock;
use relay_planner::msgs::std_msgs::Header;
use relay_planner::msgs::std_srvs::TriggerRequest;
use relay_planner::msgs::{RosMessage, Time};
use relay_planner::params::{parse_scenario, validate_scenario};
use relay_planner::ros::parameters::set_one;
use ros2_client::parameters::raw;
use ros2_client::rcl_interfaces::{
    DescribeParametersRequest, GetParametersRequest, ListParametersRequest, SetParametersRequest,
};
use ros2_client::ParameterValue as RosValue;

#[allow(dead_code)]
#[path = "ceiling/bombs.rs"]
mod bombs;
#[path = "fuzz/planted.rs"]
mod planted;

fn corpus(kind: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fuzz/corpus")
        .join(kind)
}

/// The seed files of a corpus folder, sorted by name.
fn seeds(kind: &str) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<_> = fs::read_dir(corpus(kind))
        .unwrap_or_else(|e| panic!("{}: {e}", corpus(kind).display()))
        .map(|e| e.expect("corpus entry").path())
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, fs::read(&p).expect("seed"))
        })
        .collect()
}

fn cases(default: u32) -> u32 {
    std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// One byte mutation; positions are taken modulo the current length.
#[derive(Debug, Clone)]
enum Mutation {
    Flip(usize, u8),
    Set(usize, u8),
    Insert(usize, Vec<u8>),
    Delete(usize, usize),
    Truncate(usize),
    /// Overwrite four bytes with a length-like value (CDR sequence lengths, sizes).
    Word(usize, u32),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let pos = any::<usize>();
    prop_oneof![
        (pos, 1u8..).prop_map(|(p, b)| Mutation::Flip(p, b)),
        (pos, any::<u8>()).prop_map(|(p, b)| Mutation::Set(p, b)),
        (pos, proptest::collection::vec(any::<u8>(), 1..16))
            .prop_map(|(p, b)| Mutation::Insert(p, b)),
        (pos, 1usize..64).prop_map(|(p, n)| Mutation::Delete(p, n)),
        pos.prop_map(Mutation::Truncate),
        (
            pos,
            prop_oneof![Just(0u32), Just(u32::MAX), Just(0x7fff_ffff), any::<u32>()]
        )
            .prop_map(|(p, w)| Mutation::Word(p, w)),
    ]
}

fn mutate(seed: &[u8], ops: &[Mutation]) -> Vec<u8> {
    let mut b = seed.to_vec();
    for op in ops {
        let at = |p: usize, len: usize| if len == 0 { 0 } else { p % len };
        match op {
            Mutation::Flip(p, x) if !b.is_empty() => {
                let i = at(*p, b.len());
                b[i] ^= x;
            }
            Mutation::Set(p, x) if !b.is_empty() => {
                let i = at(*p, b.len());
                b[i] = *x;
            }
            Mutation::Insert(p, bytes) => {
                let i = at(*p, b.len() + 1);
                b.splice(i..i, bytes.iter().copied());
            }
            Mutation::Delete(p, n) if !b.is_empty() => {
                let i = at(*p, b.len());
                let end = (i + n).min(b.len());
                b.drain(i..end);
            }
            Mutation::Truncate(p) => {
                let i = at(*p, b.len() + 1);
                b.truncate(i);
            }
            Mutation::Word(p, w) if b.len() >= 4 => {
                let i = at(*p, b.len() - 3);
                b[i..i + 4].copy_from_slice(&w.to_le_bytes());
            }
            _ => {}
        }
    }
    b
}

fn mutations() -> impl Strategy<Value = Vec<Mutation>> {
    proptest::collection::vec(mutation(), 1..6)
}

/// Decodes `bytes` as the input or request type the seed `name` holds; any error is fine.
fn decode_as(name: &str, bytes: &[u8]) -> bool {
    match name.trim_end_matches(".cdr") {
        "point_stamped" => PointStamped::decode_cdr(bytes).is_ok(),
        "pose_array" => {
            // The node's bounded input type agrees with the full one on every input.
            let bounded = relay_planner::msgs::from_cdr_named::<
                relay_planner::msgs::bounded::PoseArrayInput,
            >(bytes, PoseArray::TYPE_NAME);
            match (PoseArray::decode_cdr(bytes), bounded) {
                (Ok(full), Ok(input)) => {
                    assert_eq!(input.count, full.poses.len());
                    let kept = full
                        .poses
                        .len()
                        .min(relay_planner::msgs::bounded::KEPT_POSES);
                    // Compared as printed: a NaN field equals itself there.
                    assert_eq!(
                        format!("{:?}", input.poses),
                        format!("{:?}", &full.poses[..kept])
                    );
                    true
                }
                (Err(_), Err(_)) => false,
                (full, input) => panic!("full {full:?}, bounded {input:?}"),
            }
        }
        "odometry" => Odometry::decode_cdr(bytes).is_ok(),
        "clock" => Clock::decode_cdr(bytes).is_ok(),
        "trigger_request" => TriggerRequest::decode_cdr(bytes).is_ok(),
        "change_state" => decode_service::<ChangeStateRequest>(bytes).is_some(),
        "get_parameters" => decode_service::<GetParametersRequest>(bytes).is_some(),
        "list_parameters" => decode_service::<ListParametersRequest>(bytes).is_some(),
        "describe_parameters" => decode_service::<DescribeParametersRequest>(bytes).is_some(),
        "set_parameters" => match decode_service::<SetParametersRequest>(bytes) {
            Some(req) => {
                apply_set(&req);
                true
            }
            None => false,
        },
        other => panic!("seed {other} has no decoder"),
    }
}

/// A service request as ros2-client decodes it (CDR with the encapsulation header).
fn decode_service<T: serde::de::DeserializeOwned>(bytes: &[u8]) -> Option<T> {
    relay_planner::msgs::from_cdr::<T>(bytes).ok()
}

/// Each parameter of a set request through the node's own path: either refused with a
/// reason, or taken and the scenario still valid.
fn apply_set(req: &SetParametersRequest) {
    let mut s = relay_planner::model::Scenario::paper();
    for p in &req.parameter {
        let value = RosValue::from(p.value.clone());
        let mut next = s.clone();
        match set_one(&mut next, &p.name, &value) {
            Ok(()) => {
                validate_scenario(&next).expect("a set that was taken leaves a valid scenario");
                s = next;
            }
            Err(e) => assert!(!e.to_string().is_empty()),
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(3000)))]

    #[test]
    fn cdr_decoders_never_panic(pick in any::<prop::sample::Index>(), ops in mutations()) {
        let all = seeds("cdr");
        let (name, seed) = &all[pick.index(all.len())];
        decode_as(name, &mutate(seed, &ops));
    }

    #[test]
    fn parameter_files_parse_or_are_refused(pick in any::<prop::sample::Index>(), ops in mutations()) {
        let all = seeds("params");
        let (name, seed) = &all[pick.index(all.len())];
        let text = String::from_utf8_lossy(&mutate(seed, &ops)).into_owned();
        match parse_scenario(&text, name) {
            Ok(s) => prop_assert!(validate_scenario(&s).is_ok(), "{text}"),
            Err(e) => prop_assert!(e.to_string().contains(name.as_str()), "{e}"),
        }
    }
}

/// Copies bag folder `seed` to `dir`, with its data file replaced by `data` (or its
/// `metadata.yaml` by `metadata`), and opens it.
fn open_mutated(
    seed: &Path,
    dir: &Path,
    data: Option<&[u8]>,
    metadata: Option<&[u8]>,
) -> Result<(), BagError> {
    let _ = fs::remove_dir_all(dir);
    fs::create_dir_all(dir).unwrap();
    for entry in fs::read_dir(seed).unwrap() {
        let p = entry.unwrap().path();
        let name = p.file_name().unwrap().to_owned();
        let bytes = fs::read(&p).unwrap();
        let bytes = if name == "metadata.yaml" {
            metadata.map_or(bytes, <[u8]>::to_vec)
        } else {
            data.map_or(bytes, <[u8]>::to_vec)
        };
        fs::write(dir.join(name), bytes).unwrap();
    }
    let bag = open(dir)?;
    // What the replay does with each message: decode it as its topic's type.
    for m in &bag.messages {
        let ty = bag
            .topics
            .iter()
            .find(|t| t.name == m.topic)
            .map(|t| t.type_name.as_str());
        match ty {
            Some("geometry_msgs/msg/PointStamped") => drop(PointStamped::decode_cdr(&m.data)),
            Some("geometry_msgs/msg/PoseArray") => drop(PoseArray::decode_cdr(&m.data)),
            Some("rosgraph_msgs/msg/Clock") => drop(Clock::decode_cdr(&m.data)),
            _ => {}
        }
    }
    Ok(())
}

/// The data file of a seed bag folder.
fn data_file(seed: &Path) -> PathBuf {
    fs::read_dir(seed)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.file_name().is_some_and(|n| n != "metadata.yaml"))
        .expect("a data file")
}

fn bag_seed(storage: &str) -> PathBuf {
    corpus("bags").join(storage)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(400)))]

    #[test]
    fn mutated_bag_files_open_or_are_refused(
        sqlite in any::<bool>(),
        ops in mutations(),
    ) {
        let seed = bag_seed(if sqlite { "sqlite3" } else { "mcap" });
        let data = mutate(&fs::read(data_file(&seed)).unwrap(), &ops);
        let dir = tempfile::tempdir().unwrap();
        if let Err(e) = open_mutated(&seed, &dir.path().join("b"), Some(&data), None) {
            prop_assert!(!e.to_string().is_empty());
        }
    }

    #[test]
    fn mutated_bag_metadata_opens_or_is_refused(
        sqlite in any::<bool>(),
        ops in mutations(),
    ) {
        let seed = bag_seed(if sqlite { "sqlite3" } else { "mcap" });
        let meta = mutate(&fs::read(seed.join("metadata.yaml")).unwrap(), &ops);
        let dir = tempfile::tempdir().unwrap();
        if let Err(e) = open_mutated(&seed, &dir.path().join("b"), None, Some(&meta)) {
            prop_assert!(!e.to_string().is_empty());
        }
    }
}

/// A number as JSON writes it: edge values and any finite double.
fn json_number() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("0".to_string()),
        Just("-1".to_string()),
        Just("1e300".to_string()),
        Just("-1e300".to_string()),
        Just("1e-300".to_string()),
        Just("4294967296".to_string()),
        any::<f64>()
            .prop_filter("finite", |x| x.is_finite())
            .prop_map(|x| format!("{x:e}")),
    ]
}

/// `text` with the picked number tokens (by index among all of them) replaced.
fn replace_numbers(text: &str, picks: &[(prop::sample::Index, String)]) -> String {
    let bytes = text.as_bytes();
    let mut spans = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let starts = bytes[i] == b'-' || bytes[i].is_ascii_digit();
        let inside_word = i > 0 && (bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_');
        if starts && !inside_word {
            let j = (i + 1..bytes.len())
                .find(|&j| !(bytes[j].is_ascii_digit() || b".eE+-".contains(&bytes[j])))
                .unwrap_or(bytes.len());
            spans.push((i, j));
            i = j;
        } else {
            i += 1;
        }
    }
    let mut chosen: Vec<(usize, usize, &str)> = picks
        .iter()
        .filter(|_| !spans.is_empty())
        .map(|(k, v)| {
            let (a, b) = spans[k.index(spans.len())];
            (a, b, v.as_str())
        })
        .collect();
    chosen.sort_by_key(|c| std::cmp::Reverse(c.0));
    chosen.dedup_by_key(|c| c.0);
    let mut out = text.to_string();
    for (a, b, v) in chosen {
        out.replace_range(a..b, v);
    }
    out
}

/// The state seed: a short mission saved at slot 5, and when it is resumed.
fn state_seed() -> (MissionState, f64) {
    let text = fs::read_to_string(corpus("state").join("mission.json")).expect("state seed");
    let state = MissionState::from_json(&text).expect("the seed is a state");
    let now = state.mission_start_s + 7.5;
    (state, now)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(1000)))]

    /// A mutated state file (bytes, or numbers replaced so that it still parses) is
    /// refused, or resumed with a plan that keeps every limit.
    #[test]
    fn mutated_state_files_resume_or_are_refused(
        ops in mutations(),
        numbers in proptest::collection::vec((any::<prop::sample::Index>(), json_number()), 0..4),
        bytewise in any::<bool>(),
    ) {
        let (seed, now) = state_seed();
        let text = if bytewise {
            String::from_utf8_lossy(&mutate(seed.to_json().as_bytes(), &ops)).into_owned()
        } else {
            replace_numbers(&seed.to_json(), &numbers)
        };
        let Ok(state) = MissionState::from_json(&text) else {
            return Ok(());
        };
        match Engine::resume(&seed.scenario, state, &seed.node, now) {
            Ok((e, _)) => {
                let plan = &e.current().expect("a resumed mission has a plan").plan;
                let breaches = fallback::limit_breaches(e.scenario(), plan);
                prop_assert!(breaches.is_empty(), "{breaches:?}");
            }
            Err(err) => prop_assert!(!err.to_string().is_empty()),
        }
    }
}

/// Every seed is a good input: the fuzzers start from accepted bytes, not from noise.
#[test]
fn every_seed_is_accepted_unmutated() {
    for (name, bytes) in seeds("cdr") {
        assert!(decode_as(&name, &bytes), "cdr seed {name}");
    }
    for (name, bytes) in seeds("params") {
        let text = String::from_utf8(bytes).expect("utf-8");
        parse_scenario(&text, &name).unwrap_or_else(|e| panic!("{e}"));
    }
    for storage in ["mcap", "sqlite3"] {
        let bag = open(&bag_seed(storage)).expect("seed bag");
        assert!(bag.messages.len() > 3, "{storage}");
    }
    let (state, now) = state_seed();
    Engine::resume(&state.scenario.clone(), state.clone(), &state.node, now).expect("resumed");
}

/// Writes the state seed (`cargo test --release --test fuzz -- --ignored write_state_corpus`).
#[test]
#[ignore]
fn write_state_corpus() {
    use relay_planner::engine::{EngineConfig, Input, Output};
    let mut s = relay_planner::model::Scenario::paper();
    s.horizon_s = 20.0;
    s.start_xy_m = nalgebra::Vector2::new(-250.0, -200.0);
    s.final_xy_m = nalgebra::Vector2::new(250.0, -200.0);
    s.source_xy_m = nalgebra::Vector2::new(-200.0, 0.0);
    s.destination_xy_m = nalgebra::Vector2::new(200.0, 0.0);
    s.eavesdroppers_xy_m = vec![nalgebra::Vector2::new(50.0, -150.0)];
    s.max_iterations = 5;
    s.anytime = false;
    let mut e = Engine::new(s, EngineConfig::default());
    let mut out = e.start(0.0);
    for t in 0..5 {
        while let Some(req) = out.iter().find_map(|o| match o {
            Output::SolveRequested(r) => Some(r.clone()),
            _ => None,
        }) {
            let result = relay_planner::engine::solve(&req);
            out = e.handle(
                f64::from(t),
                Input::SolveFinished {
                    id: req.id,
                    result,
                    solve_time_s: 0.1,
                },
            );
        }
        out = e.handle(f64::from(t), Input::Tick);
    }
    let state = e.mission_state("/relay_planner").expect("a mission flies");
    let dir = corpus("state");
    fs::create_dir_all(&dir).unwrap();
    fs::write(dir.join("mission.json"), state.to_json()).unwrap();
}

/// Crashes the fuzzers found, kept as tests.
mod regressions {
    use super::*;

    /// The offset of the first chunk record's `uncompressed_size` in an MCAP file.
    fn chunk_uncompressed_size_at(bytes: &[u8]) -> usize {
        let mut at = 8; // magic
        loop {
            let op = bytes[at];
            let len = u64::from_le_bytes(bytes[at + 1..at + 9].try_into().unwrap()) as usize;
            if op == 0x06 {
                // Chunk: message_start_time, message_end_time, then uncompressed_size.
                return at + 9 + 16;
            }
            at += 9 + len;
        }
    }

    /// A chunk claiming 7.5e18 bytes uncompressed aborted the process: the MCAP reader
    /// reserves the claimed size before decompressing. Now refused by its size, unread.
    #[test]
    fn a_chunk_claiming_exabytes_is_refused_not_allocated() {
        let seed = bag_seed("mcap");
        let mut data = fs::read(data_file(&seed)).unwrap();
        let at = chunk_uncompressed_size_at(&data);
        data[at..at + 8].copy_from_slice(&7_575_054_573_237_204_317u64.to_le_bytes());
        let dir = tempfile::tempdir().unwrap();
        let e = open_mutated(&seed, &dir.path().join("b"), Some(&data), None).expect_err("refused");
        let text = e.to_string();
        assert!(
            text.contains("7575054573237204317") && text.contains("limit"),
            "{text}"
        );
    }
}

/// Writes the seed corpus (run by hand after a message or format change).
#[test]
#[ignore]
fn write_corpus() {
    let header = || Header::new(Time::new(1_700_000_000, 5), "map");
    let point = |x, y| Point { x, y, z: 0.0 };
    let cdr = corpus("cdr");
    fs::create_dir_all(&cdr).unwrap();
    let put =
        |name: &str, bytes: Vec<u8>| fs::write(cdr.join(format!("{name}.cdr")), bytes).unwrap();
    put(
        "point_stamped",
        PointStamped {
            header: header(),
            point: point(-750.0, 0.0),
        }
        .encode_cdr()
        .unwrap(),
    );
    let pose = |x, y| Pose {
        position: point(x, y),
        orientation: Quaternion {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        },
    };
    put(
        "pose_array",
        PoseArray {
            header: header(),
            poses: vec![pose(100.0, -200.0), pose(300.0, 50.0)],
        }
        .encode_cdr()
        .unwrap(),
    );
    let mut odo = Odometry {
        header: header(),
        child_frame_id: "base_link".into(),
        ..Default::default()
    };
    odo.pose.pose = pose(-880.0, -200.0);
    odo.twist.twist.linear.x = 25.0;
    put("odometry", odo.encode_cdr().unwrap());
    put(
        "clock",
        Clock {
            clock: Time::new(1_700_000_000, 0),
        }
        .encode_cdr()
        .unwrap(),
    );
    put(
        "trigger_request",
        TriggerRequest::default().encode_cdr().unwrap(),
    );
    let names = vec!["horizon_s".to_string(), "eavesdroppers_xy_m".to_string()];
    let ser = |v: &dyn erased::Cdr| v.bytes();
    put(
        "change_state",
        ser(&ChangeStateRequest {
            transition: Transition {
                id: 1,
                label: "configure".into(),
            },
        }),
    );
    put(
        "get_parameters",
        ser(&GetParametersRequest {
            names: names.clone(),
        }),
    );
    put(
        "list_parameters",
        ser(&ListParametersRequest {
            prefixes: vec![],
            depth: 0,
        }),
    );
    put(
        "describe_parameters",
        ser(&DescribeParametersRequest { names }),
    );
    let param = |name: &str, v: RosValue| raw::Parameter {
        name: name.into(),
        value: v.into(),
    };
    put(
        "set_parameters",
        ser(&SetParametersRequest {
            parameter: vec![
                param("v_max_mps", RosValue::Double(35.0)),
                param(
                    "eavesdroppers_xy_m",
                    RosValue::DoubleArray(vec![100.0, -50.0]),
                ),
                param("frame_id", RosValue::String("odom".into())),
            ],
        }),
    );
    // Parameter files.
    let params = corpus("params");
    fs::create_dir_all(&params).unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    fs::copy(root.join("config/paper.yaml"), params.join("paper.yaml")).unwrap();
    fs::copy(root.join("tests/bag/short.yaml"), params.join("short.yaml")).unwrap();
    // Bags: a few seconds of the walking eavesdropper in each storage.
    use relay_planner::bag::make::{make_bag, MakeOptions};
    use relay_planner::bag::writer::WriterOptions;
    use relay_planner::bag::Storage;
    for (storage, name) in [(Storage::Mcap, "mcap"), (Storage::Sqlite3, "sqlite3")] {
        let out = bag_seed(name);
        let _ = fs::remove_dir_all(&out);
        fs::create_dir_all(out.parent().unwrap()).unwrap();
        let s = relay_planner::params::load_scenario(&root.join("tests/bag/short.yaml")).unwrap();
        let mut o = MakeOptions::new(&out, s);
        o.writer = WriterOptions {
            storage,
            ..WriterOptions::default()
        };
        o.duration_s = 3.0;
        o.clock_hz = 2.0;
        make_bag(&o).unwrap();
    }
}

/// Serialising the ros2-client request types the way they arrive (CDR, little endian).
mod erased {
    pub trait Cdr {
        fn bytes(&self) -> Vec<u8>;
    }
    impl<T: serde::Serialize> Cdr for T {
        fn bytes(&self) -> Vec<u8> {
            relay_planner::msgs::to_cdr(self).expect("CDR")
        }
    }
}
