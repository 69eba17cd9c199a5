//! The patched RustDDS on the wire between two participants of this process (loopback).
//! The ROS-level consequences are checked against real rclpy in `tests/ros/`.

use std::time::{Duration, Instant};

use rustdds::policy::{Durability, History};
use rustdds::{DomainParticipantBuilder, QosPolicyBuilder, Timestamp, TopicKind};

/// Two participants of `domain` in this process, a String writer on one and a reader on
/// the other of `topic`, with `qos` (the participants are kept alive with them).
struct Pair {
    writer: rustdds::no_key::DataWriter<String>,
    reader: rustdds::no_key::DataReader<String>,
    _participants: [rustdds::DomainParticipant; 2],
}

fn pair(domain: u16, topic: &str, qos: &rustdds::QosPolicies) -> Pair {
    let make = || {
        DomainParticipantBuilder::new(domain)
            .build()
            .expect("participant")
    };
    let (writing, reading) = (make(), make());
    let topic_of = |p: &rustdds::DomainParticipant| {
        p.create_topic(
            topic.into(),
            "std_msgs::msg::dds_::String_".into(),
            qos,
            TopicKind::NoKey,
        )
        .expect("topic")
    };
    let writer = writing
        .create_publisher(qos)
        .expect("publisher")
        .create_datawriter_no_key_cdr::<String>(&topic_of(&writing), None)
        .expect("writer");
    let reader = reading
        .create_subscriber(qos)
        .expect("subscriber")
        .create_datareader_no_key_cdr::<String>(&topic_of(&reading), None)
        .expect("reader");
    Pair {
        writer,
        reader,
        _participants: [writing, reading],
    }
}

/// `fixes/0004-source-timestamp.patch`: a sample written without a timestamp (as RustDDS's
/// own discovery writers write every DATA(p), DATA(w) and DATA(r)) is stamped at write time
/// and reaches the reader with that source timestamp, as DDS `write()` requires. Unstamped,
/// Fast DDS files repaired discovery samples of two participants in the wrong order and
/// never matches some endpoints: a fleet started at once loses a UAV's node name or plans.
#[test]
fn a_sample_written_without_a_timestamp_carries_its_write_time() {
    // A domain of its own (ROS tests use their own ROS_DOMAIN_ID), away from 0.
    let domain = 150 + (std::process::id() % 80) as u16;
    let qos = QosPolicyBuilder::new()
        .reliable(rustdds::Duration::ZERO)
        .durability(Durability::TransientLocal)
        .history(History::KeepLast { depth: 1 })
        .build();
    let Pair {
        writer,
        mut reader,
        _participants,
    } = pair(domain, "relay_planner_stamp", &qos);

    let before = Timestamp::now();
    writer.write("stamped?".to_string(), None).expect("write");
    let after = Timestamp::now();

    let deadline = Instant::now() + Duration::from_secs(20);
    let sample = loop {
        if let Some(s) = reader.take_next_sample().expect("take") {
            break s;
        }
        assert!(Instant::now() < deadline, "no sample within 20 s");
        std::thread::sleep(Duration::from_millis(20));
    };
    assert_eq!(sample.value(), "stamped?");
    let stamp = sample
        .sample_info()
        .source_timestamp()
        .expect("the sample carries a source timestamp");
    assert!(
        before <= stamp && stamp <= after,
        "{stamp:?} not within the write call ({before:?}..{after:?})"
    );
}

/// `fixes/0006-fragment-size-limit.patch`: a fragmented sample larger than 1 MiB is dropped
/// by the reader, not reassembled (a DATA_FRAG's claimed size was allocated and zeroed as
/// claimed, up to 4 GiB from one packet); one under the limit arrives.
#[test]
fn fragmented_samples_over_the_limit_are_dropped_and_smaller_ones_arrive() {
    let domain = 150 + ((std::process::id() + 40) % 80) as u16;
    let qos = QosPolicyBuilder::new()
        .best_effort()
        .history(History::KeepAll)
        .build();
    let Pair {
        writer,
        mut reader,
        _participants,
    } = pair(domain, "relay_planner_big", &qos);
    let small = "s".repeat(512 << 10);
    let big = "b".repeat(2 << 20);
    let deadline = Instant::now() + Duration::from_secs(30);
    let mut got = Vec::new();
    // Best effort: written until the small one arrives (the first ones may precede matching).
    while !got.iter().any(|s: &String| s.starts_with('s')) {
        assert!(Instant::now() < deadline, "no sample within 30 s");
        writer.write(big.clone(), None).expect("write");
        writer.write(small.clone(), None).expect("write");
        std::thread::sleep(Duration::from_millis(200));
        while let Some(s) = reader.take_next_sample().expect("take") {
            got.push(s.value().clone());
        }
    }
    assert!(
        got.iter().all(|s| s.len() == small.len()),
        "a sample over 1 MiB arrived"
    );
}
