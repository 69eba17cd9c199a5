//! The replay driver: a bag's inputs through the [`Engine`], its outputs into a bag.
//!
//! - Inputs are fed in log-time order on the bag's clock: the latest `/clock` when the bag
//!   has one (inputs before the first `/clock` wait for it, as the node waits with
//!   `use_sim_time`), else the log time.
//! - Solves run inline at the bag time they are requested and report `solve_time_s: 0.0`,
//!   so the outputs never depend on wall time: the same bag and parameters give the same
//!   bag out, byte for byte. The engine knows ([`Engine::with_instant_solves`]): a
//!   sequence's first plan is a whole one (converged at start-up, `replan_max_iterations`
//!   after a trigger), then anytime legs go on while they gain.
//! - Between inputs the engine is ticked at every slot boundary, so each setpoint is logged
//!   at the start of its slot; after the last input it runs on until the mission completes.
//! - Every message the node would publish is written through [`crate::ros::outputs`], the
//!   conversion the node itself uses.

use std::collections::{BTreeMap, VecDeque};
use std::fmt;
use std::path::{Path, PathBuf};
use std::time::Instant;

use nalgebra::Vector2;

use super::error::{io, BagError};
use super::qos::Qos;
use super::reader::{open_topics, Bag};
use super::writer::{BagWriter, WriterOptions};
use crate::engine::{self, Engine, EngineConfig, Input, Ledger, Level, Output};
use crate::model::Scenario;
use crate::msgs::bounded::PoseArrayInput;
use crate::msgs::geometry_msgs::{PointStamped, PoseArray};
use crate::msgs::nav_msgs::Odometry;
use crate::msgs::rosgraph_msgs::Clock;
use crate::msgs::RosMessage;
use crate::ros::names;
use crate::ros::outputs::{self, OutMessage};

/// Input topics and their types.
pub use crate::ros::names::{
    CLOCK, DESTINATION_IN_ROOT as DESTINATION, EAVESDROPPERS_IN_ROOT as EAVESDROPPERS,
    ODOMETRY_IN_ROOT as ODOMETRY, SOURCE_IN_ROOT as SOURCE,
};
pub const INPUT_TOPICS: [(&str, &str); 5] = [
    (SOURCE, PointStamped::TYPE_NAME),
    (DESTINATION, PointStamped::TYPE_NAME),
    (EAVESDROPPERS, PoseArray::TYPE_NAME),
    (ODOMETRY, Odometry::TYPE_NAME),
    (CLOCK, Clock::TYPE_NAME),
];

/// The diagnostics' `hardware_id` in a replay: the node's name in the root namespace.
const REPLAY_HARDWARE_ID: &str = "/relay_planner";

/// Output topics: name, type, QoS (the latched ones transient local, depth 1).
pub const OUTPUT_TOPICS: [(&str, &str, Qos); 5] = [
    (
        names::PLAN_IN_ROOT,
        "relay_planner/msg/RelayPlan",
        Qos::LATCHED,
    ),
    (
        names::SETPOINT_IN_ROOT,
        "relay_planner/msg/SlotSetpoint",
        Qos::VOLATILE,
    ),
    (names::PATH_IN_ROOT, "nav_msgs/msg/Path", Qos::LATCHED),
    (
        names::MARKERS_IN_ROOT,
        "visualization_msgs/msg/MarkerArray",
        Qos::LATCHED,
    ),
    (
        names::DIAGNOSTICS,
        "diagnostic_msgs/msg/DiagnosticArray",
        Qos::VOLATILE,
    ),
];

/// Ticks after the last input before giving up on the mission completing.
const MAX_TRAILING_TICKS: u64 = 10_000_000;

/// What to replay.
#[derive(Debug, Clone)]
pub struct ReplayOptions {
    pub input: PathBuf,
    pub output: PathBuf,
    pub scenario: Scenario,
    /// Bag topic name -> node topic name.
    pub remaps: Vec<(String, String)>,
    /// Also write every output message as JSON here.
    pub dump_json: Option<PathBuf>,
    /// Print the engine's info lines too (warnings and errors always go to stderr).
    pub verbose: bool,
}

/// Parses `FROM:=TO`.
pub fn parse_remap(s: &str) -> Result<(String, String), BagError> {
    match s.split_once(":=") {
        Some((a, b)) if !a.is_empty() && !b.is_empty() => Ok((a.to_string(), b.to_string())),
        _ => Err(BagError::Remap(s.to_string())),
    }
}

/// One plan the replay published.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanRecord {
    pub plan_id: u32,
    pub first_slot: u32,
    /// Bag time it was published, s.
    pub bag_time_s: f64,
    pub trigger: String,
}

/// What a replay did.
#[derive(Debug, Clone, Default)]
pub struct ReplaySummary {
    pub output: PathBuf,
    /// Messages read per (node) topic.
    pub read: BTreeMap<String, u64>,
    /// Messages skipped per unknown topic (the caller warns about them).
    pub skipped: BTreeMap<String, u64>,
    pub plans: Vec<PlanRecord>,
    pub inputs_rejected: u64,
    /// The mission flown (every setpoint the replay sent, across plans).
    pub flown: Ledger,
    pub written: u64,
    pub mission_complete: bool,
    /// Bag time covered, s (first input to last output).
    pub bag_span_s: f64,
    /// Wall time of the replay, and of its solves, s.
    pub wall_s: f64,
    pub solve_wall_s: f64,
}

impl ReplaySummary {
    /// Input messages replayed.
    pub fn input_messages(&self) -> u64 {
        self.read.values().sum()
    }

    /// Input messages per second of wall time.
    pub fn messages_per_s(&self) -> f64 {
        self.input_messages() as f64 / self.wall_s.max(1e-9)
    }

    /// Plans per second of wall time.
    pub fn plans_per_s(&self) -> f64 {
        self.plans.len() as f64 / self.wall_s.max(1e-9)
    }
}

impl fmt::Display for ReplaySummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "replay summary")?;
        for (topic, n) in &self.read {
            writeln!(f, "  read     {topic}: {n}")?;
        }
        for (topic, n) in &self.skipped {
            writeln!(f, "  skipped  {topic}: {n} (unknown topic)")?;
        }
        writeln!(f, "  plans    {}", self.plans.len())?;
        for p in &self.plans {
            writeln!(
                f,
                "    plan {} at {:.3} s from slot {}: {}",
                p.plan_id, p.bag_time_s, p.first_slot, p.trigger
            )?;
        }
        writeln!(f, "  rejected inputs: {}", self.inputs_rejected)?;
        let l = &self.flown;
        writeln!(
            f,
            "  flown: {} slots, {:.4e} secrecy bits, {:.1} J, SEE {:.3} kbit/J, mean powers {:.3} mW (source) {:.3} mW (relay)",
            l.slots,
            l.secrecy_bits,
            l.propulsion_j,
            l.see_bits_per_joule() / 1e3,
            l.mean_source_power_w() * 1e3,
            l.mean_relay_power_w() * 1e3
        )?;
        writeln!(
            f,
            "  mission complete: {}; {} messages written to {}",
            self.mission_complete,
            self.written,
            self.output.display()
        )?;
        writeln!(
            f,
            "  time: {:.3} s of bag in {:.3} s wall ({:.3} s solving)",
            self.bag_span_s, self.wall_s, self.solve_wall_s
        )?;
        let outside = (self.wall_s - self.solve_wall_s).max(1e-9);
        write!(
            f,
            "  throughput: {:.0} input messages/s ({:.0}/s outside solves), {:.2} plans/s",
            self.messages_per_s(),
            self.input_messages() as f64 / outside,
            self.plans_per_s()
        )
    }
}

/// A decoded input at its log time.
enum Event {
    Clock(f64),
    Input(Input),
}

fn normalize_type(t: &str) -> String {
    match t.split('/').collect::<Vec<_>>().as_slice() {
        [pkg, ty] => format!("{pkg}/msg/{ty}"),
        _ => t.to_string(),
    }
}

fn decode<M: RosMessage>(
    path: &Path,
    topic: &str,
    index: usize,
    m: &super::RawMessage,
) -> Result<M, BagError> {
    decode_named(path, topic, index, m, M::TYPE_NAME)
}

/// [`decode`] into any type that decodes the ROS type `type_name` (a bounded input type).
fn decode_named<M: serde::de::DeserializeOwned>(
    path: &Path,
    topic: &str,
    index: usize,
    m: &super::RawMessage,
    type_name: &'static str,
) -> Result<M, BagError> {
    crate::msgs::from_cdr_named(&m.data, type_name).map_err(|source| BagError::Decode {
        path: path.to_path_buf(),
        topic: topic.to_string(),
        index,
        log_time_ns: m.log_time_ns,
        source,
    })
}

fn xy(p: &crate::msgs::geometry_msgs::Point) -> Vector2<f64> {
    Vector2::new(p.x, p.y)
}

/// The node's name for the bag topic `bag_topic`, after the remaps.
fn node_name(remaps: &[(String, String)], bag_topic: &str) -> String {
    remaps
        .iter()
        .find(|(from, _)| from == bag_topic)
        .map_or(bag_topic.to_string(), |(_, to)| to.clone())
}

/// Whether the bag topic `bag_topic` is one the node reads (so its messages are kept).
fn is_input(remaps: &[(String, String)], bag_topic: &str) -> bool {
    let name = node_name(remaps, bag_topic);
    INPUT_TOPICS.iter().any(|(n, _)| *n == name)
}

/// Checks the bag's topics and decodes its inputs (before anything is written).
fn events(
    bag: Bag,
    remaps: &[(String, String)],
    summary: &mut ReplaySummary,
) -> Result<Vec<(u64, Event)>, BagError> {
    let node_name = |bag_topic: &str| node_name(remaps, bag_topic);
    for (topic, n) in &bag.skipped {
        *summary.skipped.entry(topic.clone()).or_default() += n;
    }
    let mut known: BTreeMap<String, &'static str> = BTreeMap::new();
    for t in &bag.topics {
        let name = node_name(&t.name);
        let Some(&(node_topic, expected)) = INPUT_TOPICS.iter().find(|(n, _)| *n == name) else {
            continue;
        };
        if normalize_type(&t.type_name) != *expected {
            return Err(BagError::TopicType {
                path: bag.path.clone(),
                topic: t.name.clone(),
                expected,
                found: t.type_name.clone(),
            });
        }
        if t.serialization_format != "cdr" {
            return Err(BagError::Serialization {
                path: bag.path.clone(),
                topic: t.name.clone(),
                found: t.serialization_format.clone(),
            });
        }
        known.insert(t.name.clone(), node_topic);
    }
    let mut out = Vec::with_capacity(bag.messages.len());
    let mut index: BTreeMap<&str, usize> = BTreeMap::new();
    let path = bag.path.as_path();
    // By value: each message's bytes are freed once decoded, so the raw messages and their
    // events are not all held at once.
    for m in bag.messages {
        let m = &m;
        let Some(&name) = known.get(&m.topic) else {
            *summary.skipped.entry(m.topic.clone()).or_default() += 1;
            continue;
        };
        let i = index.entry(name).or_default();
        *i += 1;
        let (t, i) = (m.topic.as_str(), *i - 1);
        let event = match name {
            SOURCE => Event::Input(Input::Source(xy(
                &decode::<PointStamped>(path, t, i, m)?.point
            ))),
            DESTINATION => Event::Input(Input::Destination(xy(&decode::<PointStamped>(
                path, t, i, m,
            )?
            .point))),
            EAVESDROPPERS => {
                let p: PoseArrayInput = decode_named(path, t, i, m, PoseArray::TYPE_NAME)?;
                Event::Input(p.to_input())
            }
            ODOMETRY => {
                let o = decode::<Odometry>(path, t, i, m)?;
                Event::Input(Input::Odometry {
                    position: xy(&o.pose.pose.position),
                    velocity: Vector2::new(o.twist.twist.linear.x, o.twist.twist.linear.y),
                })
            }
            _ => Event::Clock(decode::<Clock>(path, t, i, m)?.clock.as_secs_f64()),
        };
        *summary.read.entry(name.to_string()).or_default() += 1;
        out.push((m.log_time_ns, event));
    }
    Ok(out)
}

/// The engine, the output bag and the bag clock.
struct Driver {
    engine: Engine,
    writer: BagWriter,
    frame_id: String,
    now: f64,
    dump: Option<Vec<serde_json::Value>>,
    summary: ReplaySummary,
    verbose: bool,
    first_output_s: Option<f64>,
}

fn nanos(t: f64) -> u64 {
    (t * 1e9).round().max(0.0) as u64
}

impl Driver {
    /// Handles `input` at `now` and everything it leads to (solves inline).
    /// Handles `input` at `now` and everything it leads to.
    fn handle(&mut self, now: f64, input: Input) -> Result<(), BagError> {
        self.now = self.now.max(now);
        let outputs = self.engine.handle(self.now, input);
        self.drain(outputs)
    }

    /// Requests the start-up plan at `now` (which starts the mission when it is ready).
    fn start(&mut self, now: f64) -> Result<(), BagError> {
        self.now = now;
        let outputs = self.engine.start(now);
        self.drain(outputs)
    }

    /// Carries outputs away at the current bag time: solves run inline and report back
    /// with `solve_time_s: 0.0`, messages are written, log lines go to stderr.
    fn drain(&mut self, outputs: Vec<Output>) -> Result<(), BagError> {
        let now = self.now;
        let mut queue: VecDeque<Output> = outputs.into();
        while let Some(o) = queue.pop_front() {
            match o {
                Output::SolveRequested(req) => {
                    let t0 = Instant::now();
                    let result = engine::solve(&req);
                    self.summary.solve_wall_s += t0.elapsed().as_secs_f64();
                    queue.extend(self.engine.handle(
                        now,
                        Input::SolveFinished {
                            id: req.id,
                            result,
                            solve_time_s: 0.0,
                        },
                    ));
                }
                Output::Log(level, msg) => {
                    if self.verbose || level != Level::Info {
                        eprintln!("[{level:?}] [{now:.3}]: {msg}");
                    }
                }
                other => self.write(now, &other)?,
            }
        }
        Ok(())
    }

    fn write(&mut self, now: f64, o: &Output) -> Result<(), BagError> {
        if let Output::Plan { plan, .. } = o {
            self.summary.plans.push(PlanRecord {
                plan_id: plan.plan_id,
                first_slot: plan.first_slot,
                bag_time_s: now,
                trigger: plan.trigger.clone(),
            });
        }
        let current = self.engine.current().map_or(0, |c| c.plan_id);
        let t = nanos(now);
        self.first_output_s.get_or_insert(now);
        let by = outputs::Publisher {
            frame_id: &self.frame_id,
            hardware_id: REPLAY_HARDWARE_ID,
        };
        for m in outputs::messages(o, current, by, now) {
            let topic = m.topic();
            let json = match &m {
                OutMessage::Plan(x) => self.put(topic, t, x)?,
                OutMessage::Setpoint(x) => self.put(topic, t, x)?,
                OutMessage::Path(x) => self.put(topic, t, x)?,
                OutMessage::Markers(x) => self.put(topic, t, x)?,
                OutMessage::Diagnostics(x) => self.put(topic, t, x)?,
            };
            if let (Some(dump), Some(json)) = (&mut self.dump, json) {
                dump.push(serde_json::json!({"topic": topic, "log_time_ns": t, "message": json}));
            }
        }
        Ok(())
    }

    fn put<M: RosMessage>(
        &mut self,
        topic: &str,
        t: u64,
        msg: &M,
    ) -> Result<Option<serde_json::Value>, BagError> {
        self.writer.write(topic, t, msg)?;
        self.summary.written += 1;
        Ok(match self.dump {
            Some(_) => Some(serde_json::to_value(msg).map_err(|e| BagError::Serialize {
                what: format!("{topic} as JSON"),
                source: e.into(),
            })?),
            None => None,
        })
    }

    /// Ticks the engine at every slot boundary up to `until` (at most `cap` ticks).
    fn advance_to(&mut self, until: f64, cap: u64) -> Result<(), BagError> {
        for _ in 0..cap {
            if self.engine.is_complete() {
                return Ok(());
            }
            match self.engine.next_boundary_s(self.now) {
                Some(b) if b <= until => self.handle(b, Input::Tick)?,
                _ => return Ok(()),
            }
        }
        Ok(())
    }
}

/// Replays `opts.input` into `opts.output` (written as `OUTPUT.partial/`, then renamed).
pub fn replay(opts: &ReplayOptions) -> Result<ReplaySummary, BagError> {
    let t0 = Instant::now();
    // Outputs are checked first: a replay whose JSON could not be written is not run.
    if let Some(path) = &opts.dump_json {
        crate::output::check_writable_file(path).map_err(io(path))?;
    }
    // Only the input topics' messages are kept; the others are counted (docs/replay.md,
    // "Memory").
    let bag = open_topics(&opts.input, &|t| is_input(&opts.remaps, t))?;
    let mut summary = ReplaySummary {
        output: opts.output.clone(),
        ..ReplaySummary::default()
    };
    let bag_path = bag.path.clone();
    let events = events(bag, &opts.remaps, &mut summary)?;
    let mut writer = BagWriter::create(&opts.output, WriterOptions::default())?;
    for (name, ty, qos) in OUTPUT_TOPICS {
        writer.add_topic(name, ty, qos)?;
    }
    let scenario = opts.scenario.clone();
    let mut d = Driver {
        engine: Engine::new(scenario.clone(), EngineConfig::from_scenario(&scenario))
            .with_instant_solves(),
        writer,
        frame_id: scenario.frame_id.clone(),
        now: 0.0,
        dump: opts.dump_json.as_ref().map(|_| Vec::new()),
        summary,
        verbose: opts.verbose,
        first_output_s: None,
    };
    let has_clock = events.iter().any(|(_, e)| matches!(e, Event::Clock(_)));
    let mut waiting: Vec<Input> = Vec::new();
    let mut started = false;
    for (log_time_ns, event) in events {
        if let Some((signal, _)) = crate::interrupt::caught() {
            // The writer's guard removes the partial output as `d` drops.
            return Err(BagError::Interrupted { signal });
        }
        let (now, input) = match event {
            Event::Clock(c) => (Some(c), None),
            Event::Input(i) if has_clock => (None, Some(i)),
            Event::Input(i) => (Some(log_time_ns as f64 * 1e-9), Some(i)),
        };
        if !started {
            match now {
                Some(t) => {
                    d.start(t)?;
                    started = true;
                    for i in std::mem::take(&mut waiting) {
                        d.handle(t, i)?;
                    }
                }
                None => {
                    waiting.extend(input);
                    continue;
                }
            }
        }
        let now = now.unwrap_or(d.now);
        d.advance_to(now, u64::MAX)?;
        d.handle(now, input.unwrap_or(Input::Tick))?;
    }
    if !started {
        return Err(BagError::Other(format!(
            "{}: no input message to start from (a bag with /clock needs at least one /clock)",
            bag_path.display()
        )));
    }
    d.advance_to(f64::INFINITY, MAX_TRAILING_TICKS)?;
    let mut summary = d.summary;
    summary.inputs_rejected = d.engine.diagnostics().inputs_rejected;
    summary.flown = *d.engine.flown();
    summary.mission_complete = d.engine.is_complete();
    summary.bag_span_s = d.now - d.first_output_s.unwrap_or(d.now);
    // The JSON is written under a partial name, renamed once the bag is complete too: a
    // failure leaves neither, or both.
    let json = match (&opts.dump_json, &d.dump) {
        (Some(path), Some(dump)) => Some(write_json_partial(path, dump)?),
        _ => None,
    };
    let finished = d.writer.finish();
    if let Some((partial, path)) = json {
        if finished.is_ok() {
            std::fs::rename(&partial, &path).map_err(io(&path))?;
        } else {
            let _ = std::fs::remove_file(&partial);
        }
    }
    finished?;
    summary.wall_s = t0.elapsed().as_secs_f64();
    Ok(summary)
}

/// Writes `dump` to `PATH.partial`; returns that path and `path`.
fn write_json_partial(
    path: &Path,
    dump: &[serde_json::Value],
) -> Result<(PathBuf, PathBuf), BagError> {
    let text = serde_json::to_vec_pretty(dump).map_err(|e| BagError::Serialize {
        what: "the JSON dump".into(),
        source: e.into(),
    })?;
    let partial = super::writer::partial_path(path);
    std::fs::write(&partial, text).map_err(io(&partial))?;
    Ok((partial, path.to_path_buf()))
}
