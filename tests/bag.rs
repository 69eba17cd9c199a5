//! Bag replay: make-bag -> replay in both storages, what the output holds, determinism,
//! and clear errors for bad bags.

use std::path::{Path, PathBuf};

use relay_planner::bag::make::{make_bag, MakeOptions, ScriptKind};
use relay_planner::bag::replay::{EAVESDROPPERS, SOURCE};
use relay_planner::bag::writer::{partial_path, ChunkCompression, Compression, WriterOptions};
use relay_planner::bag::{
    open, replay, BagError, BagWriter, Qos, ReplayOptions, ReplaySummary, Storage,
};
use relay_planner::model::Scenario;
use relay_planner::msgs::geometry_msgs::{Point, PointStamped, Pose, PoseArray, Quaternion};
use relay_planner::msgs::std_msgs::Header;
use relay_planner::msgs::{validate_message, RelayPlan, RosMessage, SlotSetpoint, Time};
use relay_planner::params::load_scenario;

fn scenario() -> Scenario {
    load_scenario(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/bag/short.yaml"
    )))
    .expect("tests/bag/short.yaml")
}

fn make(dir: &Path, name: &str, writer: WriterOptions) -> PathBuf {
    let out = dir.join(name);
    let mut o = MakeOptions::new(&out, scenario());
    o.writer = writer;
    make_bag(&o).expect("make_bag");
    out
}

fn storage(storage: Storage) -> WriterOptions {
    WriterOptions {
        storage,
        ..WriterOptions::default()
    }
}

fn run(input: &Path, output: &Path) -> Result<ReplaySummary, BagError> {
    replay(&ReplayOptions {
        input: input.to_path_buf(),
        output: output.to_path_buf(),
        scenario: scenario(),
        remaps: Vec::new(),
        dump_json: None,
        verbose: false,
    })
}

fn plans(bag: &Path) -> Vec<RelayPlan> {
    let b = open(bag).expect("output bag");
    b.messages_on("/relay/plan")
        .map(|m| RelayPlan::decode_cdr(&m.data).expect("RelayPlan"))
        .collect()
}

#[test]
fn walking_eavesdropper_replays_in_both_storages() {
    let dir = tempfile::tempdir().unwrap();
    let mut outputs = Vec::new();
    for s in [Storage::Mcap, Storage::Sqlite3] {
        let input = make(dir.path(), &format!("in_{s:?}"), storage(s));
        assert_eq!(open(&input).unwrap().storage, s);
        let out = dir.path().join(format!("out_{s:?}"));
        let summary = run(&input, &out).expect("replay");
        assert!(summary.mission_complete, "{summary}");
        assert_eq!(summary.inputs_rejected, 0);
        assert_eq!(summary.read.get(EAVESDROPPERS), Some(&21));
        assert!(!partial_path(&out).exists());

        let ps = plans(&out);
        assert!(ps.len() >= 3, "{summary}");
        assert_eq!(ps[0].trigger, "startup");
        for p in &ps {
            assert_eq!(
                validate_message(p),
                Vec::<String>::new(),
                "plan {}",
                p.plan_id
            );
            assert!(p.see_bits_per_joule > 0.0);
            assert_eq!(p.first_slot as usize + p.slots.len() - 1, 40);
            // Published at the start of its first slot, on the bag's clock.
            let start = p.mission_start.as_secs_f64() + f64::from(p.first_slot - 1) * p.slot_s;
            assert!((p.header.stamp.as_secs_f64() - start).abs() < 1e-6);
        }
        // Mission starts at the first /clock (1000 s); the eavesdropper walks 5 m/s from
        // x = 100.
        assert!((ps[0].mission_start.as_secs_f64() - 1000.0).abs() < 1e-9);
        // The replay's solves take no time: the start-up plan is the converged one, and the
        // walk has left its position by more than 10 m first at the input of t = 1003 s
        // (slot 4), so the replan flies from the next slot.
        assert!(
            ps[1].trigger.starts_with("eavesdroppers moved"),
            "{}",
            ps[1].trigger
        );
        assert_eq!(ps[1].first_slot, 5);
        let moved = 1;
        for p in &ps[moved..] {
            assert!(
                p.trigger.starts_with("eavesdroppers moved"),
                "{}",
                p.trigger
            );
        }
        // Every slot gets exactly one setpoint, logged at its start.
        let b = open(&out).unwrap();
        let sps: Vec<(u64, SlotSetpoint)> = b
            .messages_on("/relay/setpoint")
            .map(|m| (m.log_time_ns, SlotSetpoint::decode_cdr(&m.data).unwrap()))
            .collect();
        assert_eq!(
            sps.iter().map(|(_, s)| s.slot).collect::<Vec<_>>(),
            (1..=40).collect::<Vec<_>>()
        );
        for (t, sp) in &sps {
            let expected = 1000.0 + f64::from(sp.slot - 1);
            assert!((*t as f64 * 1e-9 - expected).abs() < 1e-6);
            assert!((sp.header.stamp.as_secs_f64() - expected).abs() < 1e-6);
        }
        outputs.push(b.messages);
    }
    // The same inputs in either storage give the same output messages.
    assert_eq!(outputs[0], outputs[1]);
}

#[test]
fn replay_is_deterministic_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    let input = make(dir.path(), "in", storage(Storage::Mcap));
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    run(&input, &a).unwrap();
    run(&input, &b).unwrap();
    assert_eq!(
        std::fs::read(a.join("a_0.mcap")).unwrap(),
        std::fs::read(b.join("b_0.mcap")).unwrap()
    );
    let meta = |p: &Path| std::fs::read_to_string(p.join("metadata.yaml")).unwrap();
    assert_eq!(meta(&a).replace("a_0", "b_0"), meta(&b));
    // The MCAP profile, schemas, encodings and QoS that `ros2 bag play` and rosbags expect.
    let bytes = std::fs::read(a.join("a_0.mcap")).unwrap();
    let first = mcap::read::LinearReader::new(&bytes)
        .unwrap()
        .next()
        .unwrap()
        .unwrap();
    assert!(matches!(first, mcap::records::Record::Header(h) if h.profile == "ros2"));
    let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
    assert_eq!(summary.channels.len(), 5);
    for c in summary.channels.values() {
        let schema = c.schema.as_ref().unwrap();
        assert_eq!(
            (c.message_encoding.as_str(), schema.encoding.as_str()),
            ("cdr", "ros2msg")
        );
        assert!(schema.name.contains("/msg/"), "{}", schema.name);
        let qos = &c.metadata["offered_qos_profiles"];
        let latched = ["/relay/plan", "/relay/path", "/relay/markers"].contains(&c.topic.as_str());
        assert_eq!(
            qos.contains("durability: transient_local"),
            latched,
            "{}",
            c.topic
        );
        assert_eq!(qos.contains("depth: 1\n"), latched, "{}", c.topic);
        assert!(qos.starts_with("- history: keep_last") && qos.contains("reliability: reliable"));
    }
    let m = meta(&a);
    for key in [
        "version: 9",
        "storage_identifier: mcap",
        "ros_distro: jazzy",
        "durability: transient_local",
        "compression_mode: ''",
    ] {
        assert!(m.contains(key), "{key} in\n{m}");
    }
}

#[test]
fn compressed_bags_read_the_same() {
    let dir = tempfile::tempdir().unwrap();
    let base = open(&make(dir.path(), "plain", storage(Storage::Mcap))).unwrap();
    let variants = [
        (Storage::Mcap, Compression::None, ChunkCompression::None),
        (Storage::Mcap, Compression::None, ChunkCompression::Lz4),
        (Storage::Mcap, Compression::File, ChunkCompression::None),
        (Storage::Mcap, Compression::Message, ChunkCompression::Zstd),
        (Storage::Sqlite3, Compression::None, ChunkCompression::None),
        (Storage::Sqlite3, Compression::File, ChunkCompression::None),
        (
            Storage::Sqlite3,
            Compression::Message,
            ChunkCompression::None,
        ),
    ];
    for (k, (storage, compression, chunk_compression)) in variants.into_iter().enumerate() {
        let w = WriterOptions {
            storage,
            compression,
            chunk_compression,
        };
        let bag =
            open(&make(dir.path(), &format!("v{k}"), w)).unwrap_or_else(|e| panic!("{w:?}: {e}"));
        assert_eq!(bag.messages, base.messages, "{w:?}");
        assert_eq!(bag.topics, base.topics, "{w:?}");
    }
    // A single .mcap file is a bag too.
    let file = dir.path().join("plain/plain_0.mcap");
    assert_eq!(open(&file).unwrap().messages, base.messages);
}

/// A small bag written by hand: `topics` (name, type) and raw messages.
fn hand_bag(
    dir: &Path,
    name: &str,
    s: Storage,
    topics: &[(&str, &str)],
    msgs: &[(&str, u64, Vec<u8>)],
) -> PathBuf {
    let out = dir.join(name);
    let mut w = BagWriter::create(&out, storage(s)).unwrap();
    for (t, ty) in topics {
        w.add_topic(t, ty, Qos::VOLATILE).unwrap();
    }
    for (t, time, data) in msgs {
        w.write_raw(t, *time, data).unwrap();
    }
    w.finish().unwrap()
}

fn point_stamped(x: f64, y: f64) -> Vec<u8> {
    PointStamped {
        header: Header::new(Time::default(), "map"),
        point: Point { x, y, z: 0.0 },
    }
    .encode_cdr()
    .unwrap()
}

#[test]
fn bad_bags_give_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let out = d.join("out");
    let msg =
        |r: Result<ReplaySummary, BagError>| r.err().map(|e| e.to_string()).unwrap_or_default();

    let missing = d.join("missing.mcap");
    assert!(matches!(
        run(&missing, &out),
        Err(BagError::NotFound { .. })
    ));

    std::fs::write(d.join("corrupt.mcap"), b"this is not an mcap file").unwrap();
    let e = run(&d.join("corrupt.mcap"), &out);
    assert!(matches!(e, Err(BagError::Mcap { .. })), "{e:?}");
    std::fs::write(d.join("corrupt.db3"), vec![7u8; 4096]).unwrap();
    let e = run(&d.join("corrupt.db3"), &out);
    assert!(matches!(e, Err(BagError::Sqlite { .. })), "{e:?}");
    assert!(msg(run(&d.join("corrupt.db3"), &out)).contains("corrupt.db3"));

    std::fs::write(d.join("x.bag"), b"#ROSBAG V2.0").unwrap();
    assert!(matches!(
        run(&d.join("x.bag"), &out),
        Err(BagError::UnknownStorage { .. })
    ));
    let odd = hand_bag(d, "odd", Storage::Mcap, &[], &[]);
    let m = std::fs::read_to_string(odd.join("metadata.yaml")).unwrap();
    std::fs::write(
        odd.join("metadata.yaml"),
        m.replace("storage_identifier: mcap", "storage_identifier: rosbag_v1"),
    )
    .unwrap();
    let e = msg(run(&odd, &out));
    assert!(
        e.contains("rosbag_v1") && e.contains("metadata.yaml"),
        "{e}"
    );

    for s in [Storage::Mcap, Storage::Sqlite3] {
        let wrong = hand_bag(
            d,
            &format!("wrong_{s:?}"),
            s,
            &[(SOURCE, "geometry_msgs/msg/PoseArray")],
            &[],
        );
        let e = run(&wrong, &out);
        assert!(
            matches!(&e, Err(BagError::TopicType { topic, .. }) if topic == SOURCE),
            "{e:?}"
        );
        assert!(msg(e).contains("expected 'geometry_msgs/msg/PointStamped'"));

        let mut cut = point_stamped(1.0, 2.0);
        cut.truncate(cut.len() - 9);
        let truncated = hand_bag(
            d,
            &format!("truncated_{s:?}"),
            s,
            &[(SOURCE, "geometry_msgs/msg/PointStamped")],
            &[(SOURCE, 5, point_stamped(1.0, 2.0)), (SOURCE, 7, cut)],
        );
        let e = run(&truncated, &out);
        assert!(
            matches!(&e, Err(BagError::Decode { topic, index: 1, log_time_ns: 7, .. }) if topic == SOURCE),
            "{e:?}"
        );
        assert!(msg(e).contains("truncated"));
    }
    // Nothing was written for any of them.
    assert!(!out.exists() && !partial_path(&out).exists());
}

#[test]
fn unknown_topics_are_skipped_and_remaps_apply() {
    let dir = tempfile::tempdir().unwrap();
    let eve = PoseArray {
        header: Header::new(Time::default(), "map"),
        poses: vec![Pose {
            position: Point {
                x: 100.0,
                y: -200.0,
                z: 0.0,
            },
            orientation: Quaternion::IDENTITY,
        }],
    }
    .encode_cdr()
    .unwrap();
    let input = hand_bag(
        dir.path(),
        "in",
        Storage::Sqlite3,
        &[
            ("/eve", "geometry_msgs/msg/PoseArray"),
            ("/chatter", "geometry_msgs/msg/PointStamped"),
        ],
        &[
            ("/eve", 1_000_000_000, eve.clone()),
            ("/chatter", 1_500_000_000, point_stamped(0.0, 0.0)),
            ("/eve", 2_000_000_000, eve),
        ],
    );
    let summary = replay(&ReplayOptions {
        input,
        output: dir.path().join("out"),
        scenario: scenario(),
        remaps: vec![("/eve".into(), EAVESDROPPERS.into())],
        dump_json: Some(dir.path().join("dump.json")),
        verbose: false,
    })
    .unwrap();
    assert_eq!(summary.read.get(EAVESDROPPERS), Some(&2));
    assert_eq!(summary.skipped.get("/chatter"), Some(&1));
    // The start-up legs only: the one eavesdropper message did not move it.
    assert!(summary
        .plans
        .iter()
        .all(|p| p.trigger.starts_with("startup")));
    assert!(summary.mission_complete);
    // Without /clock the log time is the clock: the mission starts at the first message.
    let ps = plans(&dir.path().join("out"));
    assert!((ps[0].mission_start.as_secs_f64() - 1.0).abs() < 1e-9);
    let dump: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("dump.json")).unwrap()).unwrap();
    assert_eq!(
        dump.as_array().map(Vec::len),
        Some(summary.written as usize)
    );
}

#[test]
fn interrupted_output_never_looks_complete() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let mut w = BagWriter::create(&out, storage(Storage::Mcap)).unwrap();
    w.add_topic(SOURCE, "geometry_msgs/msg/PointStamped", Qos::VOLATILE)
        .unwrap();
    w.write_raw(SOURCE, 1, &point_stamped(0.0, 0.0)).unwrap();
    assert_eq!(w.partial(), partial_path(&out));
    drop(w); // interrupted before finish: nothing is left behind
    assert!(!out.exists());
    assert!(!partial_path(&out).exists());
    // A partial folder a killed run left (its lock free) is replaced by the next run.
    std::fs::create_dir(partial_path(&out)).unwrap();
    std::fs::write(partial_path(&out).join("out_0.mcap"), b"half").unwrap();
    let input = make(dir.path(), "in", storage(Storage::Mcap));
    run(&input, &out).unwrap();
    assert!(out.join("metadata.yaml").exists() && !partial_path(&out).exists());
    // An existing output is never overwritten.
    assert!(matches!(run(&input, &out), Err(BagError::Exists { .. })));
}

/// Two runs writing the same output at once: the second is refused while the first holds
/// it, and the first completes alone.
#[test]
fn an_output_in_use_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let mut first = BagWriter::create(&out, storage(Storage::Mcap)).unwrap();
    first
        .add_topic(SOURCE, "geometry_msgs/msg/PointStamped", Qos::VOLATILE)
        .unwrap();
    let input = make(dir.path(), "in", storage(Storage::Mcap));
    let second = run(&input, &out).expect_err("in use");
    assert!(matches!(second, BagError::InUse { .. }), "{second}");
    assert!(second.to_string().contains("another run"), "{second}");
    first
        .write_raw(SOURCE, 1, &point_stamped(0.0, 0.0))
        .unwrap();
    first.finish().unwrap();
    assert_eq!(open(&out).unwrap().messages.len(), 1);
    assert!(!partial_path(&out).exists());
}

/// SIGINT or SIGTERM during a replay: the run stops, exits 128 + the signal, and leaves
/// neither the output bag nor its partial folder nor the JSON.
#[test]
fn a_signal_during_a_replay_removes_the_partial_output() {
    let dir = tempfile::tempdir().unwrap();
    let bin = env!("CARGO_BIN_EXE_relay_planner");
    let params = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/bag/short.yaml");
    let input = dir.path().join("in");
    // Long enough (about 400,000 messages) that the signal lands mid-replay.
    let o = std::process::Command::new(bin)
        .args(["make-bag", "--scenario", "static", "--duration-s", "40"])
        .args(["--rate-hz", "3000", "--clock-hz", "0", "--params", params])
        .arg(&input)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for (signal, code) in [(libc::SIGINT, 130), (libc::SIGTERM, 143)] {
        let out = dir.path().join(format!("out{signal}"));
        let json = dir.path().join(format!("dump{signal}.json"));
        let child = std::process::Command::new(bin)
            .args(["replay", "--params", params, "--output"])
            .arg(&out)
            .arg("--dump-json")
            .arg(&json)
            .arg(&input)
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // Wait until the replay is under way: its partial folder exists.
        let t0 = std::time::Instant::now();
        while !partial_path(&out).exists() && t0.elapsed().as_secs() < 60 {
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
        assert!(partial_path(&out).exists(), "the replay never started");
        // SAFETY: signalling our own child process.
        unsafe { libc::kill(child.id() as libc::pid_t, signal) };
        let o = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(code), "{err}");
        assert!(
            err.contains("interrupted") && err.contains("removed"),
            "{err}"
        );
        assert!(!out.exists() && !partial_path(&out).exists());
        assert!(!json.exists());
    }
}

#[test]
fn cli_reports_errors_and_summary() {
    let dir = tempfile::tempdir().unwrap();
    let bin = env!("CARGO_BIN_EXE_relay_planner");
    let params = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/bag/short.yaml");
    let missing = dir.path().join("nope");
    let o = std::process::Command::new(bin)
        .args(["replay"])
        .arg(&missing)
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("nope") && err.contains("no such file"),
        "{err}"
    );

    let input = dir.path().join("in");
    let o = std::process::Command::new(bin)
        .args([
            "make-bag",
            "--storage",
            "sqlite3",
            "--duration-s",
            "3",
            "--params",
            params,
        ])
        .arg(&input)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = std::process::Command::new(bin)
        .args(["replay", "--params", params, "--output"])
        .arg(dir.path().join("out"))
        .arg(&input)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    for key in [
        "read     /relay/eavesdroppers: 4",
        "plan 1 at 1000.000 s from slot 1: startup",
        "rejected inputs: 0",
        "input messages/s",
        "plans/s",
    ] {
        assert!(err.contains(key), "{key} in\n{err}");
    }
}

#[test]
fn static_positions_never_replan() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("in");
    let mut o = MakeOptions::new(&input, scenario());
    o.kind = ScriptKind::Static;
    o.rate_hz = 50.0;
    o.duration_s = 10.0;
    o.clock_hz = 0.0;
    make_bag(&o).unwrap();
    let summary = run(&input, &dir.path().join("out")).unwrap();
    assert_eq!(summary.input_messages(), 3 * 501);
    assert!(
        summary
            .plans
            .iter()
            .all(|p| p.trigger.starts_with("startup")),
        "{summary}"
    );
    assert!(summary.mission_complete);
    assert!(summary.messages_per_s() > 0.0);
}

#[test]
fn make_bag_refuses_options_out_of_range_before_writing() {
    let dir = tempfile::tempdir().unwrap();
    type Case = (&'static str, fn(&mut MakeOptions));
    let cases: [Case; 7] = [
        ("--duration-s", |o| o.duration_s = f64::INFINITY),
        ("--rate-hz", |o| o.rate_hz = f64::INFINITY),
        ("--clock-hz", |o| o.clock_hz = f64::INFINITY),
        ("--speed-mps", |o| o.speed_mps = f64::NAN),
        ("--start-time-s", |o| o.start_time_s = f64::NAN),
        ("--start-time-s", |o| o.start_time_s = -5.0),
        ("--duration-s", |o| {
            o.duration_s = 1.0e6;
            o.rate_hz = 1.0e3;
        }),
    ];
    for (i, (option, spoil)) in cases.iter().enumerate() {
        let out = dir.path().join(format!("bad{i}"));
        let mut o = MakeOptions::new(&out, relay_planner::model::Scenario::paper());
        spoil(&mut o);
        let err = make_bag(&o).expect_err(option).to_string();
        assert!(err.contains(option), "{err}");
        assert!(!out.exists(), "{option}: nothing is written");
    }
}

/// The `.mcap` file of a bag folder.
fn mcap_file(bag: &Path) -> PathBuf {
    std::fs::read_dir(bag)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.extension().is_some_and(|x| x == "mcap"))
        .expect("an .mcap file")
}

/// Offsets of the bodies of the file's chunk records (opcode 0x06), walking the records.
fn chunk_bodies(bytes: &[u8]) -> Vec<usize> {
    let mut at = 8; // the magic
    let mut out = Vec::new();
    while at + 9 <= bytes.len() {
        let op = bytes[at];
        let len = u64::from_le_bytes(bytes[at + 1..at + 9].try_into().unwrap()) as usize;
        if op == 0x06 {
            out.push(at + 9);
        }
        at += 9 + len;
    }
    out
}

#[test]
fn damaged_chunks_and_doubled_files_are_refused_not_read() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let plain = WriterOptions {
        chunk_compression: ChunkCompression::None,
        ..WriterOptions::default()
    };
    // A flipped byte inside a chunk's messages: the chunk CRC says so.
    let flipped = make(dir.path(), "flipped", plain);
    let file = mcap_file(&flipped);
    let mut bytes = std::fs::read(&file).unwrap();
    let body = chunk_bodies(&bytes)[0];
    // Body: start and end time, uncompressed size (u64 each), CRC (u32), compression
    // string (u32 length + text), records length (u64), then the records.
    let name_len = u32::from_le_bytes(bytes[body + 28..body + 32].try_into().unwrap()) as usize;
    let records = body + 32 + name_len + 8;
    bytes[records + 200] ^= 0x40;
    std::fs::write(&file, &bytes).unwrap();
    let e = run(&flipped, &out)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(e.to_lowercase().contains("crc"), "{e}");

    // A chunk whose uncompressed size says 0: its messages would be skipped unseen.
    let zero = make(dir.path(), "zero", WriterOptions::default());
    let file = mcap_file(&zero);
    let mut bytes = std::fs::read(&file).unwrap();
    let body = chunk_bodies(&bytes)[0];
    bytes[body + 16..body + 24].copy_from_slice(&0u64.to_le_bytes());
    std::fs::write(&file, &bytes).unwrap();
    let e = run(&zero, &out);
    assert!(
        e.is_err(),
        "a damaged chunk was read as {:?}",
        e.map(|s| s.input_messages())
    );

    // A file listed twice in metadata.yaml.
    let twice = make(dir.path(), "twice", WriterOptions::default());
    let meta = std::fs::read_to_string(twice.join("metadata.yaml")).unwrap();
    let name = mcap_file(&twice)
        .file_name()
        .unwrap()
        .to_string_lossy()
        .to_string();
    let line = meta
        .lines()
        .find(|l| l.trim() == format!("- {name}"))
        .expect("the file in relative_file_paths");
    let doubled = meta.replacen(line, &format!("{line}\n{line}"), 1);
    assert_ne!(doubled, meta, "relative_file_paths not found in\n{meta}");
    std::fs::write(twice.join("metadata.yaml"), doubled).unwrap();
    let e = run(&twice, &out)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(e.contains("twice") && e.contains(&name), "{e}");
    assert!(!out.exists() && !partial_path(&out).exists());
}

#[test]
fn an_unwritable_dump_is_refused_before_the_replay() {
    let dir = tempfile::tempdir().unwrap();
    let input = make(dir.path(), "in", WriterOptions::default());
    let out = dir.path().join("out");
    for dump in [
        dir.path().join("no such folder").join("dump.json"),
        dir.path().to_path_buf(),
    ] {
        let e = replay(&ReplayOptions {
            input: input.clone(),
            output: out.clone(),
            scenario: scenario(),
            remaps: Vec::new(),
            dump_json: Some(dump.clone()),
            verbose: false,
        })
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
        assert!(e.contains(&dump.display().to_string()), "{e}");
        // Refused before anything was written.
        assert!(!out.exists() && !partial_path(&out).exists());
    }
}
