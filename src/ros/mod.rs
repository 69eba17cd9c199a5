//! The ROS 2 door: the `relay_planner` node on ros2-client / RustDDS.
//!
//! Topics ([`names`]; relative names resolve in the node's namespace, then remaps apply):
//! - in (best effort, so reliable and best-effort publishers both match):
//!   `relay/source`, `relay/destination` (`geometry_msgs/msg/PointStamped`),
//!   `relay/eavesdroppers` (`geometry_msgs/msg/PoseArray`), `relay/uav/odometry`
//!   (`nav_msgs/msg/Odometry`), `/clock` (`rosgraph_msgs/msg/Clock`, with `use_sim_time`);
//! - out (reliable): `relay/plan` (`relay_planner/msg/RelayPlan`, transient local, depth 1),
//!   `relay/setpoint` (`relay_planner/msg/SlotSetpoint`), `relay/path` (`nav_msgs/msg/Path`,
//!   transient local), `relay/markers` (`visualization_msgs/msg/MarkerArray`, transient
//!   local), `/diagnostics` (`diagnostic_msgs/msg/DiagnosticArray`, every second and at
//!   once on a plan or a rejected input), `/rosout`;
//! - service `~/replan` (`std_srvs/srv/Trigger`), i.e. `/relay_planner/replan`.
//!
//! SIGINT and SIGTERM stop the node at once, a running solve included.
//!
//! With `-p managed:=true` it is a lifecycle node (`lifecycle`): it starts unconfigured
//! and plans and sends setpoints only while active.
//!
//! Every scenario parameter is declared on the node; a set is validated against the whole
//! scenario before it is accepted, and a planning parameter triggers a replan.
//!
//! This file starts the node and runs its event loop. Beside it: [`names`] (topic names),
//! `qos` (the topics' QoS), `publish` (engine outputs to the publishers, through
//! [`outputs`], which the bag replay shares), [`parameters`] (the `rcl_interfaces`
//! services), [`mod@reference`] (the parameter table of docs/node.md), `replan_service`,
//! `startup` (the start-up parameters, type hashes and signals), `lifecycle` (managed
//! mode), `setup` (why a part of the node could not be made), `sim_clock` (`/clock` with
//! `use_sim_time`), `solver_thread` (the solve's stop flag and priority), `state_file`,
//! `log` (console and `/rosout`), `markers`, [`discovery`] (the ROS discovery variables),
//! [`type_description`] and `undecodable` (input samples that do not decode, at WARN at most
//! once a second per topic).

pub mod discovery;
mod lifecycle;
mod log;
mod markers;
pub mod names;
pub mod outputs;
pub mod parameters;
mod publish;
mod qos;
pub mod reference;
mod replan_service;
mod setup;
mod sim_clock;
mod solver_thread;
mod startup;
mod state_file;
pub mod type_description;
mod undecodable;

use std::net::Ipv4Addr;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use futures::StreamExt;
use nalgebra::Vector2;
use ros2_client::qos::Durability;
use ros2_client::{
    Context, ContextOptions, Message, MessageTypeName, Name, Node, NodeName, NodeOptions,
    QosProfile, ServiceMapping, ServiceTypeName,
};
use rustdds::DomainParticipantBuilder;
use thiserror::Error;
use tokio::sync::mpsc;

use crate::engine::{self, Engine, EngineConfig, Input, Level, Output, SolveRequest};
use crate::model::Scenario;
use crate::msgs::bounded::PoseArrayInput;
use crate::msgs::geometry_msgs::PointStamped;
use crate::msgs::nav_msgs::Odometry;
use crate::msgs::rosgraph_msgs::Clock;
use crate::msgs::std_srvs::{TriggerRequest, TriggerResponse};
use crate::msgs::{RelayPlan, SlotSetpoint};
use crate::params;
use crate::ros_args::{self, Parsed};
use log::Logger;
use publish::{publish, Outputs};
use qos::{reliable, INPUT_QOS};
use replan_service::replan_response;
use setup::setup;
pub use setup::SetupError;
use sim_clock::clock_in_range;
pub use sim_clock::ClockError;
use solver_thread::{lower_this_thread_priority, StopFlag};
use startup::{announce_type_hashes, next_if_some, shutdown_signal, startup_from_args, Startup};
pub use state_file::StateFileError;

/// Why the node could not run.
#[derive(Debug, Error)]
pub enum NodeError {
    #[error(transparent)]
    Args(#[from] ros_args::RosArgsError),
    #[error(transparent)]
    Discovery(#[from] discovery::DiscoveryError),
    #[error(transparent)]
    Params(#[from] params::ParamsError),
    #[error(transparent)]
    Setup(#[from] SetupError),
    #[error("async runtime: {0}")]
    Runtime(#[from] std::io::Error),
    #[error("state file {}", path.display())]
    StateFile {
        path: std::path::PathBuf,
        #[source]
        source: StateFileError,
    },
}

impl Message for RelayPlan {}
impl Message for SlotSetpoint {}
impl Message for TriggerRequest {}
impl Message for TriggerResponse {}

/// Diagnostics go out at least this often, as diagnostic_updater's default.
const DIAGNOSTICS_PERIOD: Duration = Duration::from_secs(1);

/// Runs the node until SIGINT or SIGTERM (blocking).
pub fn run(ros: Parsed) -> Result<(), NodeError> {
    // The planner's threads yield to the node's: setpoints, diagnostics and services keep
    // their times while a solve keeps both cores busy. (A pool built already is kept.)
    let _ = rayon::ThreadPoolBuilder::new()
        .start_handler(|_| lower_this_thread_priority())
        .build_global();
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()?;
    let result = rt.block_on(run_async(ros));
    // A solve still running is abandoned, not waited for: the node leaves at once.
    rt.shutdown_background();
    result
}

/// A resolved, remapped topic name as ros2-client wants it.
fn topic_name(ros: &Parsed, name: &str) -> Result<Name, NodeError> {
    let remapped = ros.resolve_topic(name)?;
    Ok(Name::parse(&remapped).map_err(setup(format!("topic name {remapped}")))?)
}

async fn run_async(ros: Parsed) -> Result<(), NodeError> {
    let node_name = ros.effective_node_name().to_string();
    let namespace = ros.effective_namespace().to_string();
    let Startup {
        scenario,
        use_sim_time,
        state_file,
        managed,
    } = startup_from_args(&ros, &node_name)?;
    // The saved mission is read before the node joins the graph: a refused file stops it
    // before anything is announced.
    let state_error = |path: &std::path::Path| {
        let path = path.to_path_buf();
        move |source| NodeError::StateFile { path, source }
    };
    let state_path = match state_file.as_str() {
        "" => None,
        value => Some(state_file::resolve(value).map_err(state_error(value.as_ref()))?),
    };
    // Held until the node ends.
    let _state_lock = match &state_path {
        Some(path) => Some(state_file::lock(path).map_err(state_error(path))?),
        None => None,
    };
    let saved = match &state_path {
        Some(path) => state_file::load(path).map_err(state_error(path))?,
        None => None,
    };
    let domain_id = ros_args::domain_id_from_env(std::env::var("ROS_DOMAIN_ID").ok().as_deref())?;
    let env = |name: &str| std::env::var(name).ok();
    let discovery = discovery::from_env(
        env("ROS_AUTOMATIC_DISCOVERY_RANGE").as_deref(),
        env("ROS_LOCALHOST_ONLY").as_deref(),
        env("ROS_STATIC_PEERS").as_deref(),
    )?;
    announce_type_hashes();
    let context = match discovery.range {
        // Only the loopback interface is used and advertised.
        discovery::Range::Localhost => {
            let participant = DomainParticipantBuilder::new(domain_id)
                .with_only_networks([Ipv4Addr::LOCALHOST])
                .build()
                .map_err(setup(format!("DDS domain {domain_id} (localhost only)")))?;
            Context::from_domain_participant(participant)
        }
        _ => Context::with_options(ContextOptions::new().domain_id(domain_id)),
    }
    .map_err(setup(format!("DDS domain {domain_id}")))?;

    // Parameters: served by our own services (`parameters`), on the live scenario that the
    // node also reads its frame from.
    let shared = Arc::new(Mutex::new(scenario.clone()));
    let (param_tx, mut param_rx) = mpsc::unbounded_channel::<(String, Scenario)>();
    let options = NodeOptions::new()
        .enable_rosout(ros.rosout_logs())
        .start_parameter_services(false);
    let mut node = context
        .new_node(
            NodeName::new(&namespace, &node_name).map_err(setup("node name"))?,
            options,
        )
        .map_err(setup("node"))?;
    let service_qos = reliable(Durability::Volatile, 10);
    // Also the diagnostics' hardware_id, so a fleet's statuses tell their planners apart.
    let full_name = ros.fully_qualified_name();
    let parameter_services = parameters::Services::create(&mut node, &full_name, &service_qos)?;
    let (change_tx, mut change_rx) = mpsc::unbounded_channel::<lifecycle::ChangeRequest>();
    let mut lifecycle = None;
    let mut lifecycle_task = None;
    if managed {
        let bond_topic = topic_name(&ros, "bond")?;
        let (lc, services) = lifecycle::Lifecycle::create(
            &mut node,
            &full_name,
            &node_name,
            &bond_topic,
            &service_qos,
        )?;
        lifecycle_task = Some(tokio::spawn(
            services.serve(lc.current(), change_tx.clone()),
        ));
        lifecycle = Some(lc);
    }
    let mission_active = Arc::new(std::sync::atomic::AtomicBool::new(!managed));
    let store = parameters::Store {
        scenario: Arc::clone(&shared),
        use_sim_time,
        state_file: state_file.clone(),
        mission_active: Arc::clone(&mission_active),
        managed: lifecycle.as_ref().map(|l| l.unconfigured_flag()),
    };
    let parameter_task = tokio::spawn(parameter_services.serve(store, param_tx));
    let type_description = type_description::Service::create(&mut node, &full_name, &service_qos)?;
    let type_description_task = tokio::spawn(type_description.serve());

    let topic = |node: &mut Node, name: &str, pkg: &str, ty: &str, qos: &QosProfile| {
        let n = topic_name(&ros, name)?;
        node.create_topic(&n, MessageTypeName::new(pkg, ty), qos)
            .map_err(|e| NodeError::from(setup(format!("topic {name}"))(e)))
    };
    let latched = reliable(Durability::TransientLocal, 1);
    let volatile = reliable(Durability::Volatile, 10);
    let t_plan = topic(
        &mut node,
        names::PLAN,
        "relay_planner",
        "RelayPlan",
        &latched,
    )?;
    let t_setpoint = topic(
        &mut node,
        names::SETPOINT,
        "relay_planner",
        "SlotSetpoint",
        &volatile,
    )?;
    let t_path = topic(&mut node, names::PATH, "nav_msgs", "Path", &latched)?;
    let t_markers = topic(
        &mut node,
        names::MARKERS,
        "visualization_msgs",
        "MarkerArray",
        &latched,
    )?;
    let t_diag = topic(
        &mut node,
        names::DIAGNOSTICS,
        "diagnostic_msgs",
        "DiagnosticArray",
        &volatile,
    )?;
    let out = Outputs {
        plan: node
            .create_publisher(&t_plan, None)
            .map_err(setup("publisher relay/plan"))?,
        setpoint: node
            .create_publisher(&t_setpoint, None)
            .map_err(setup("publisher relay/setpoint"))?,
        path: node
            .create_publisher(&t_path, None)
            .map_err(setup("publisher relay/path"))?,
        markers: node
            .create_publisher(&t_markers, None)
            .map_err(setup("publisher relay/markers"))?,
        diagnostics: node
            .create_publisher(&t_diag, None)
            .map_err(setup("publisher /diagnostics"))?,
    };
    let t_src = topic(
        &mut node,
        names::SOURCE,
        "geometry_msgs",
        "PointStamped",
        &INPUT_QOS,
    )?;
    let t_dst = topic(
        &mut node,
        names::DESTINATION,
        "geometry_msgs",
        "PointStamped",
        &INPUT_QOS,
    )?;
    let t_eve = topic(
        &mut node,
        names::EAVESDROPPERS,
        "geometry_msgs",
        "PoseArray",
        &INPUT_QOS,
    )?;
    let t_odo = topic(
        &mut node,
        names::ODOMETRY,
        "nav_msgs",
        "Odometry",
        &INPUT_QOS,
    )?;
    // The node keeps simulated time itself (ros2-client's clock is not used), and reads
    // /clock only with use_sim_time.
    let sub_clock = if use_sim_time {
        let t_clock = topic(
            &mut node,
            names::CLOCK,
            "rosgraph_msgs",
            "Clock",
            &INPUT_QOS,
        )?;
        let sub = node
            .create_subscription::<Clock>(&t_clock, None)
            .map_err(setup("subscription /clock"))?;
        Some(sub)
    } else {
        None
    };
    let sub_src = node
        .create_subscription::<PointStamped>(&t_src, None)
        .map_err(setup("subscription relay/source"))?;
    let sub_dst = node
        .create_subscription::<PointStamped>(&t_dst, None)
        .map_err(setup("subscription relay/destination"))?;
    let sub_eve = node
        .create_subscription::<PoseArrayInput>(&t_eve, None)
        .map_err(setup("subscription relay/eavesdroppers"))?;
    let sub_odo = node
        .create_subscription::<Odometry>(&t_odo, None)
        .map_err(setup("subscription relay/uav/odometry"))?;
    let replan_name = topic_name(&ros, names::REPLAN_SERVICE)?;
    let server = node
        .create_server::<TriggerRequest, TriggerResponse>(
            ServiceMapping::Enhanced,
            &replan_name,
            &ServiceTypeName::new("std_srvs", "Trigger"),
            service_qos.clone(),
            service_qos,
        )
        .map_err(setup("service replan"))?;
    let spinner = node.spinner().map_err(setup("spinner"))?;
    let spinner_task = tokio::spawn(spinner.spin());

    let logger = Logger {
        name: log::logger_name(&namespace, &node_name),
        console: ros.stdout_logs(),
        rosout: ros.rosout_logs(),
    };
    let log = |node: &Node, level: Level, msg: &str| logger.log(node, level, msg);

    if !discovery.static_peers.is_empty() {
        let peers = discovery.static_peers.join(";");
        let msg = format!(
            "ROS_STATIC_PEERS={peers} is not used: RustDDS takes no static peers; peers \
             are found by multicast discovery (ROS_AUTOMATIC_DISCOVERY_RANGE={})",
            discovery.range.as_env()
        );
        log(&node, Level::Warn, &msg);
    }
    let mut shutdown = Box::pin(shutdown_signal());
    if use_sim_time {
        log(
            &node,
            Level::Info,
            "use_sim_time: waiting for the first /clock message",
        );
    }
    let mut clock_stream = sub_clock.as_ref().map(|s| Box::pin(s.async_stream()));
    let mut sim_now: Option<f64> = None;
    let wall_now = || node.time_now_not_simulated().to_nanos() as f64 * 1e-9;
    // With simulated time the mission starts at the first /clock.
    while use_sim_time && sim_now.is_none() {
        tokio::select! {
            Some(Ok((c, _))) = next_if_some(&mut clock_stream) => {
                match clock_in_range(c.clock.as_secs_f64(), scenario.horizon_s) {
                    Ok(t) => sim_now = Some(t),
                    Err(e) => log(&node, Level::Warn, &e.to_string()),
                }
            }
            _ = &mut shutdown => return Ok(()),
        }
    }
    let now_s = |sim_now: Option<f64>| {
        if use_sim_time {
            sim_now.unwrap_or(0.0)
        } else {
            wall_now()
        }
    };
    let frame = || {
        shared
            .lock()
            .map(|s| s.frame_id.clone())
            .unwrap_or_else(|_| "map".into())
    };
    // Solves are tagged with the engine's generation: a managed node drops its engine on
    // deactivate, and a late result must not reach the next one.
    type Solved = (
        u64,
        u64,
        Result<Box<crate::planner::PlanOutcome>, engine::SolveError>,
        f64,
    );
    let (solve_tx, mut solve_rx) = mpsc::unbounded_channel::<Solved>();
    let mut generation = 0u64;
    // The stop flag of the solve in flight (one at a time), raised by `CancelSolve`.
    let mut solve_stop: Option<(u64, Arc<StopFlag>)> = None;
    let spawn_solve = |req: Box<SolveRequest>, generation: u64| {
        let tx = solve_tx.clone();
        let stop = Arc::new(StopFlag::default());
        let flag = stop.clone();
        tokio::task::spawn_blocking(move || {
            lower_this_thread_priority();
            let t0 = Instant::now();
            let result = engine::solve_observed(&req, flag.as_ref());
            let _ = tx.send((generation, req.id, result, t0.elapsed().as_secs_f64()));
        });
        stop
    };
    let mut saved = saved;
    let (mut engine, mut pending) = match (managed, saved.take()) {
        // A saved mission is resumed by the first activation.
        (true, state) => {
            saved = state;
            log(
                &node,
                Level::Info,
                "managed: unconfigured; configure, then activate to plan and send setpoints",
            );
            (None, Vec::new())
        }
        (false, Some(state)) => {
            let (engine, out) = Engine::resume(&scenario, state, &full_name, now_s(sim_now))
                .map_err(|e| NodeError::StateFile {
                    path: state_path.clone().unwrap_or_default(),
                    source: e.into(),
                })?;
            // The parameter services serve the resumed mission's values.
            if let Ok(mut live) = shared.lock() {
                *live = engine.scenario().clone();
            }
            (Some(engine), out)
        }
        (false, None) => {
            let mut engine = Engine::new(scenario.clone(), EngineConfig::from_scenario(&scenario));
            let out = engine.start(now_s(sim_now));
            log(
                &node,
                Level::Info,
                &format!(
                    "planning the start-up mission: T = {} s, {} slots",
                    scenario.horizon_s,
                    scenario.slots()
                ),
            );
            (Some(engine), out)
        }
    };
    let mut saver = state_path.map(|p| state_file::Saver::new(p, full_name.clone()));
    let mut undecodable = undecodable::Undecodable::default();
    let mut src_stream = Box::pin(sub_src.async_stream());
    let mut dst_stream = Box::pin(sub_dst.async_stream());
    let mut eve_stream = Box::pin(sub_eve.async_stream());
    let mut odo_stream = Box::pin(sub_odo.async_stream());
    let mut req_stream = Box::pin(server.receive_request_stream());
    let mut replan_reply = None;
    let mut tick = tokio::time::interval(Duration::from_millis(10));
    tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    let mut diagnostics_tick = tokio::time::interval(DIAGNOSTICS_PERIOD);
    diagnostics_tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    let mut bond_tick = tokio::time::interval(lifecycle::HEARTBEAT_PERIOD);
    bond_tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    let live = || {
        shared
            .lock()
            .map(|s| s.clone())
            .unwrap_or_else(|e| e.into_inner().clone())
    };
    let mut stopping = false;
    loop {
        for o in pending.drain(..) {
            if let Some(lc) = lifecycle.as_mut() {
                lc.saw_output(&o);
            }
            match o {
                Output::SolveRequested(req) => {
                    let id = req.id;
                    solve_stop = Some((id, spawn_solve(req, generation)));
                }
                Output::CancelSolve(id) => {
                    if let Some((_, flag)) = solve_stop.as_ref().filter(|(i, _)| *i == id) {
                        flag.0.store(true, std::sync::atomic::Ordering::Relaxed);
                    }
                }
                Output::Log(level, msg) => log(&node, level, &msg),
                Output::MissionComplete => {}
                other => {
                    if let Some(engine) = &engine {
                        publish(&out, engine, other, &frame(), &full_name, now_s(sim_now));
                    }
                }
            }
        }
        if stopping {
            break;
        }
        let input = tokio::select! {
            _ = &mut shutdown => {
                // A managed node runs shutdown (its events, the bond's last beat) first.
                match lifecycle.as_mut() {
                    Some(lc) => {
                        pending = lc.shut_down(&mut engine, &live(), &full_name, now_s(sim_now));
                        stopping = true;
                        continue;
                    }
                    None => break,
                }
            }
            Some((request, reply)) = change_rx.recv() => {
                let Some(lc) = lifecycle.as_mut() else { continue };
                let had_engine = engine.is_some();
                let (success, outputs) =
                    lc.change(&request, &mut engine, &live(), &mut saved, &full_name, now_s(sim_now));
                if had_engine && engine.is_none() {
                    // The engine is gone: its solve is stopped and its result dropped.
                    if let Some((_, flag)) = solve_stop.take() {
                        flag.0.store(true, std::sync::atomic::Ordering::Relaxed);
                    }
                    generation += 1;
                    drop(out.diagnostics.publish(lc.diagnostics(&full_name)));
                }
                mission_active.store(engine.as_ref().is_some_and(|e| !e.is_complete()), std::sync::atomic::Ordering::SeqCst);
                pending = outputs;
                // The service task may be gone (the node is stopping).
                let _ = reply.send(success);
                continue;
            }
            _ = bond_tick.tick(), if lifecycle.is_some() => {
                if let Some(lc) = &lifecycle {
                    lc.heartbeat();
                }
                continue;
            }
            _ = tick.tick() => Input::Tick,
            _ = diagnostics_tick.tick() => {
                match (&engine, &lifecycle) {
                    (Some(engine), _) => {
                        let d = Output::Diagnostics(engine.diagnostics());
                        publish(&out, engine, d, &frame(), &full_name, now_s(sim_now));
                    }
                    (None, Some(lc)) => drop(out.diagnostics.publish(lc.diagnostics(&full_name))),
                    (None, None) => {}
                }
                continue;
            }
            Some(c) = next_if_some(&mut clock_stream) => match c {
                Ok((c, _)) => match clock_in_range(c.clock.as_secs_f64(), scenario.horizon_s) {
                    Ok(t) => { sim_now = Some(t); Input::Tick }
                    Err(e) => { log(&node, Level::Warn, &e.to_string()); continue }
                },
                Err(e) => { if let Some(l) = undecodable.line(names::CLOCK, &e, Instant::now()) { log(&node, Level::Warn, &l) } continue }
            },
            Some((gen, id, result, secs)) = solve_rx.recv() => {
                if gen != generation {
                    continue;
                }
                Input::SolveFinished { id, result, solve_time_s: secs }
            }
            Some((name, s)) = param_rx.recv() => Input::ParameterSet { name, scenario: Box::new(s) },
            Some(m) = src_stream.next() => match m {
                Ok((p, _)) => Input::Source(Vector2::new(p.point.x, p.point.y)),
                Err(e) => { if let Some(l) = undecodable.line(names::SOURCE, &e, Instant::now()) { log(&node, Level::Warn, &l) } continue }
            },
            Some(m) = dst_stream.next() => match m {
                Ok((p, _)) => Input::Destination(Vector2::new(p.point.x, p.point.y)),
                Err(e) => { if let Some(l) = undecodable.line(names::DESTINATION, &e, Instant::now()) { log(&node, Level::Warn, &l) } continue }
            },
            Some(m) = eve_stream.next() => match m {
                Ok((p, _)) => p.to_input(),
                Err(e) => { if let Some(l) = undecodable.line(names::EAVESDROPPERS, &e, Instant::now()) { log(&node, Level::Warn, &l) } continue }
            },
            Some(m) = odo_stream.next() => match m {
                Ok((o, _)) => Input::Odometry {
                    position: Vector2::new(o.pose.pose.position.x, o.pose.pose.position.y),
                    velocity: Vector2::new(o.twist.twist.linear.x, o.twist.twist.linear.y),
                },
                Err(e) => { if let Some(l) = undecodable.line(names::ODOMETRY, &e, Instant::now()) { log(&node, Level::Warn, &l) } continue }
            },
            Some(r) = req_stream.next() => match r {
                Ok((id, _)) => {
                    // Answered once the engine has said what it does with the request.
                    replan_reply = Some(id);
                    Input::ReplanRequested
                }
                Err(e) => { log(&node, Level::Warn, &format!("replan service: {e:?}")); continue }
            },
        };
        let input = match lifecycle.as_mut() {
            Some(lc) => lc.input(engine.is_some(), input),
            None => Some(input),
        };
        let Some(engine) = engine.as_mut().zip(input).map(|(e, i)| {
            pending = e.handle(now_s(sim_now), i);
            &*e
        }) else {
            if let Some(id) = replan_reply.take() {
                let response = TriggerResponse {
                    success: false,
                    message: "the node is not active: activate it to plan".into(),
                };
                drop(server.async_send_response(id, response).await);
            }
            continue;
        };
        if let Some(e) = saver.as_mut().and_then(|s| s.save(engine)) {
            log(&node, Level::Warn, &e);
        }
        mission_active.store(!engine.is_complete(), std::sync::atomic::Ordering::SeqCst);
        if let Some(id) = replan_reply.take() {
            let response = replan_response(engine, &pending);
            if let Err(e) = server.async_send_response(id, response).await {
                log(
                    &node,
                    Level::Warn,
                    &format!("replan service response: {e:?}"),
                );
            }
        }
    }
    log(&node, Level::Info, "shutting down");
    node.stop_spinner();
    // The tasks hold the DDS participant too: end them so that it is dropped here, which
    // tells the graph the node has left, instead of letting peers wait for its lease to end.
    parameter_task.abort();
    type_description_task.abort();
    spinner_task.abort();
    if let Some(task) = lifecycle_task {
        task.abort();
        drop(task.await);
    }
    drop(parameter_task.await);
    drop(type_description_task.await);
    drop(spinner_task.await);
    Ok(())
}
