//! Scripted input bags: S and D where the scenario puts them, eavesdroppers that walk (or
//! stand), and `/clock`, for demos, tests and throughput figures.

use std::path::{Path, PathBuf};

use nalgebra::Vector2;

use super::error::BagError;
use super::qos::Qos;
use super::replay::{CLOCK, DESTINATION, EAVESDROPPERS, SOURCE};
use super::writer::{BagWriter, WriterOptions};
use crate::model::Scenario;
use crate::msgs::builtin_interfaces::Time;
use crate::msgs::geometry_msgs::{Point, PointStamped, Pose, PoseArray, Quaternion};
use crate::msgs::rosgraph_msgs::Clock;
use crate::msgs::sensor_msgs::CompressedImage;
use crate::msgs::std_msgs::Header;
use crate::msgs::RosMessage;

/// What the bag scripts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ScriptKind {
    /// Every eavesdropper walks along +x at `speed_mps`.
    WalkingEavesdropper,
    /// Nothing moves (many inputs, no replan: a throughput figure).
    Static,
}

/// How to make the bag.
#[derive(Debug, Clone)]
pub struct MakeOptions {
    pub output: PathBuf,
    pub writer: WriterOptions,
    pub kind: ScriptKind,
    /// Positions of S, D and the eavesdroppers at the start.
    pub scenario: Scenario,
    /// Bag length, s.
    pub duration_s: f64,
    /// Position messages per second (each topic).
    pub rate_hz: f64,
    /// `/clock` messages per second (0: no `/clock`, log time is the clock).
    pub clock_hz: f64,
    /// Walking speed, m/s.
    pub speed_mps: f64,
    /// Bag time of the first message, s.
    pub start_time_s: f64,
    /// Size of each message on [`PAYLOAD_TOPIC`], bytes of data (0: no such topic): a bag
    /// that is mostly another sensor's, as a recording of a real vehicle is.
    pub payload_bytes: usize,
    /// [`PAYLOAD_TOPIC`] messages per second.
    pub payload_hz: f64,
}

/// A topic the node does not read: a camera's images, of incompressible bytes
/// (`sensor_msgs/msg/CompressedImage`).
pub const PAYLOAD_TOPIC: &str = "/camera/image/compressed";

/// Largest `payload_bytes`, bytes (a chunk holds whole messages; see `limits`).
pub const MAX_PAYLOAD_BYTES: usize = 16 << 20;

impl MakeOptions {
    /// A walking eavesdropper for `scenario`: 20 s, 1 Hz positions, 10 Hz clock, 5 m/s.
    pub fn new(output: &Path, scenario: Scenario) -> Self {
        MakeOptions {
            output: output.to_path_buf(),
            writer: WriterOptions::default(),
            kind: ScriptKind::WalkingEavesdropper,
            scenario,
            duration_s: 20.0,
            rate_hz: 1.0,
            clock_hz: 10.0,
            speed_mps: 5.0,
            start_time_s: 1000.0,
            payload_bytes: 0,
            payload_hz: 0.0,
        }
    }
}

fn point(p: Vector2<f64>) -> Point {
    Point {
        x: p.x,
        y: p.y,
        z: 0.0,
    }
}

/// Most timestamps a scripted bag may hold (position rounds and `/clock` messages together):
/// about 2 GB of bag.
pub const MAX_SCRIPTED_STEPS: f64 = 1.0e8;

/// Latest bag time of a scripted message, s (rosbag2 stores nanoseconds in an i64).
pub const MAX_BAG_TIME_S: f64 = 9.0e9;

/// Checks the options before anything is written; the error names the option, its value and
/// the limit.
fn check(o: &MakeOptions) -> Result<(), BagError> {
    let bad = |what: &str, v: f64, limit: &str| {
        Err(BagError::Other(format!(
            "make-bag: {what} = {v} is out of range: {limit}"
        )))
    };
    if !(o.rate_hz.is_finite() && o.rate_hz > 0.0) {
        return bad("--rate-hz", o.rate_hz, "must be finite and > 0");
    }
    if !(o.duration_s.is_finite() && o.duration_s >= 0.0) {
        return bad("--duration-s", o.duration_s, "must be finite and >= 0");
    }
    if !(o.clock_hz.is_finite() && o.clock_hz >= 0.0) {
        return bad(
            "--clock-hz",
            o.clock_hz,
            "must be finite and >= 0 (0: no /clock)",
        );
    }
    if !o.speed_mps.is_finite() {
        return bad("--speed-mps", o.speed_mps, "must be finite");
    }
    if !(o.start_time_s.is_finite() && (0.0..=MAX_BAG_TIME_S).contains(&o.start_time_s)) {
        let limit = format!("must be from 0 to {MAX_BAG_TIME_S:e} s");
        return bad("--start-time-s", o.start_time_s, &limit);
    }
    if o.start_time_s + o.duration_s > MAX_BAG_TIME_S {
        let limit = format!("the bag must end by {MAX_BAG_TIME_S:e} s of bag time");
        return bad("--duration-s", o.duration_s, &limit);
    }
    if !(o.payload_hz.is_finite() && o.payload_hz >= 0.0) {
        return bad("--payload-hz", o.payload_hz, "must be finite and >= 0");
    }
    if o.payload_bytes > MAX_PAYLOAD_BYTES {
        let limit = format!("must be at most {MAX_PAYLOAD_BYTES} bytes");
        return bad("--payload-bytes", o.payload_bytes as f64, &limit);
    }
    let steps = o.duration_s * (o.rate_hz + o.clock_hz + o.payload_hz);
    if steps > MAX_SCRIPTED_STEPS {
        let limit = format!(
            "duration_s * (rate_hz + clock_hz + payload_hz) = {steps:e} messages per topic, more than \
             {MAX_SCRIPTED_STEPS:e}"
        );
        return bad("--duration-s", o.duration_s, &limit);
    }
    Ok(())
}

/// Writes the bag; returns the number of messages.
pub fn make_bag(o: &MakeOptions) -> Result<u64, BagError> {
    check(o)?;
    let frame = o.scenario.frame_id.clone();
    let mut w = BagWriter::create(&o.output, o.writer)?;
    if o.clock_hz > 0.0 {
        w.add_topic(CLOCK, Clock::TYPE_NAME, Qos::VOLATILE)?;
    }
    w.add_topic(SOURCE, PointStamped::TYPE_NAME, Qos::VOLATILE)?;
    w.add_topic(DESTINATION, PointStamped::TYPE_NAME, Qos::VOLATILE)?;
    w.add_topic(EAVESDROPPERS, PoseArray::TYPE_NAME, Qos::VOLATILE)?;
    // (time, order within a time, topic): clock first so inputs see the new time.
    let mut times: Vec<(u64, u8)> = Vec::new();
    let steps = |hz: f64| (o.duration_s * hz).floor() as u64;
    if o.clock_hz > 0.0 {
        times.extend(
            (0..=steps(o.clock_hz)).map(|k| (ns(o.start_time_s + k as f64 / o.clock_hz), 0)),
        );
    }
    times.extend((0..=steps(o.rate_hz)).map(|k| (ns(o.start_time_s + k as f64 / o.rate_hz), 1)));
    let payload = o.payload_bytes > 0 && o.payload_hz > 0.0;
    if payload {
        w.add_topic(PAYLOAD_TOPIC, CompressedImage::TYPE_NAME, Qos::VOLATILE)?;
        times.extend(
            (0..=steps(o.payload_hz)).map(|k| (ns(o.start_time_s + k as f64 / o.payload_hz), 2)),
        );
    }
    times.sort_unstable();
    let mut noise = Noise(0x9E37_79B9_7F4A_7C15);
    for (t, what) in times {
        if let Some((signal, _)) = crate::interrupt::caught() {
            // The writer's guard removes the partial bag as `w` drops.
            return Err(BagError::Interrupted { signal });
        }
        let header = Header::new(Time::from_nanos(t as i64), frame.clone());
        if what == 2 {
            let image = CompressedImage {
                header,
                format: "jpeg".into(),
                data: noise.bytes(o.payload_bytes),
            };
            w.write(PAYLOAD_TOPIC, t, &image)?;
            continue;
        }
        if what == 0 {
            w.write(
                CLOCK,
                t,
                &Clock {
                    clock: Time::from_nanos(t as i64),
                },
            )?;
            continue;
        }
        let elapsed = t.saturating_sub(ns(o.start_time_s)) as f64 * 1e-9;
        let walk = match o.kind {
            ScriptKind::WalkingEavesdropper => Vector2::new(o.speed_mps * elapsed, 0.0),
            ScriptKind::Static => Vector2::zeros(),
        };
        for (topic, p) in [
            (SOURCE, o.scenario.source_xy_m),
            (DESTINATION, o.scenario.destination_xy_m),
        ] {
            w.write(
                topic,
                t,
                &PointStamped {
                    header: header.clone(),
                    point: point(p),
                },
            )?;
        }
        let poses = o
            .scenario
            .eavesdroppers_xy_m
            .iter()
            .map(|e| Pose {
                position: point(e + walk),
                orientation: Quaternion::IDENTITY,
            })
            .collect();
        w.write(EAVESDROPPERS, t, &PoseArray { header, poses })?;
    }
    let n = w.message_count();
    w.finish()?;
    Ok(n)
}

/// Seeded xorshift bytes: a payload no compressor shrinks, the same in every run.
struct Noise(u64);

impl Noise {
    /// `n` noise bytes.
    fn bytes(&mut self, n: usize) -> Vec<u8> {
        let mut v = Vec::with_capacity(n);
        while v.len() < n {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            let take = (n - v.len()).min(8);
            v.extend_from_slice(&self.0.to_le_bytes()[..take]);
        }
        v
    }
}

fn ns(t: f64) -> u64 {
    (t * 1e9).round().max(0.0) as u64
}
