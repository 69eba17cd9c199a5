//! SVG figures of a plan, drawn with plotters' SVG backend into a `String`.
//!
//! [`trajectory_svg`] follows the paper's Fig. 3, [`causality_svg`] Fig. 5 and
//! [`power_sweep_svg`] Fig. 4; [`convergence_svg`] shows how the planner got there. Text is written as SVG `<text>` elements, so no system fonts
//! are needed (plotters is built without its `ttf` feature; layout uses its estimated glyph
//! sizes, which is all an SVG viewer needs).
//!
//! Non-finite values (from an invalid plan) are skipped, never plotted, so a broken plan
//! still gives a readable figure instead of an error.
//!
//! [`ConvergencePoint`], what [`convergence_svg`] draws, lives here (with the reading of a
//! `null` as NaN that the report's JSON shares) rather than in the report ([`crate::output`])
//! that carries it: the report writes these figures, so they cannot depend on it.

use std::ops::Range;

use nalgebra::Vector2;
use plotters::coord::{CoordTranslate, Shift};
use plotters::prelude::*;
use serde::{Deserialize, Deserializer, Serialize};
use thiserror::Error;

use crate::model::{Evaluation, Plan, Scenario};

/// A figure could not be drawn.
#[derive(Debug, Error)]
pub enum PlotError {
    /// plotters failed while drawing (its error type is generic over the backend, so the
    /// message is kept as text).
    #[error("plotting failed: {0}")]
    Draw(String),
}

impl<E: std::error::Error + Send + Sync> From<DrawingAreaErrorKind<E>> for PlotError {
    fn from(e: DrawingAreaErrorKind<E>) -> Self {
        PlotError::Draw(e.to_string())
    }
}

/// One point of a power sweep (Fig. 4): the source budget and the SEE of each design.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepRow {
    /// Source average power budget P̄s, dBm.
    pub source_power_avg_dbm: f64,
    /// (design name, SEE in kbit/J), e.g. ("proposed", 15.1).
    pub series: Vec<(String, f64)>,
}

/// One outer iteration of one planner run.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
pub struct ConvergencePoint {
    /// The run: start, trajectory step and grid level.
    pub run: String,
    /// Slots of the run's grid.
    pub slots: usize,
    /// Outer iteration (0: the initial point).
    pub iteration: u32,
    /// SEE of the run's best valid iterate after it, bit/J, on the run's grid.
    #[serde(deserialize_with = "f64_or_nan")]
    pub see_bits_per_joule: f64,
    /// Wall time since planning started, s.
    #[serde(deserialize_with = "f64_or_nan")]
    pub elapsed_s: f64,
}

/// serde_json writes a non-finite f64 (e.g. the infinite propulsion power of a stalled
/// slot) as `null`; read it back as NaN so the report of an invalid plan still parses.
pub(crate) fn f64_or_nan<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// Colour of slots spent receiving from S.
const RECEIVE_COLOUR: RGBColor = BLUE;
/// Colour of slots spent forwarding to D.
const FORWARD_COLOUR: RGBColor = RED;
/// Colour of the ground nodes and the start and final points.
const NODE_COLOUR: RGBColor = BLACK;
/// Line colours of the power sweep, cycled: strong hues that stay readable on white
/// (plotters' `Palette99` includes pale yellows).
const SERIES_COLOURS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];
/// Font used for every text element; generic so any SVG viewer has it.
const FONT: &str = "sans-serif";
/// Outer margin of every figure, px.
const MARGIN_PX: u32 = 15;
/// Space for the tick labels and axis description on the x (bottom) axis, px.
const X_LABEL_AREA_PX: u32 = 50;
/// Space for the tick labels and axis description on the y (left) axis, px.
const Y_LABEL_AREA_PX: u32 = 70;

/// Fig. 3: the UAV path over the ground nodes, coloured by the schedule of each slot.
///
/// The axes keep an equal aspect (1 m is the same length on both), so circles look round.
pub fn trajectory_svg(s: &Scenario, plan: &Plan, eval: &Evaluation) -> Result<String, PlotError> {
    let width = 900u32;
    let nodes: Vec<Vector2<f64>> = [
        s.source_xy_m,
        s.destination_xy_m,
        s.start_xy_m,
        s.final_xy_m,
    ]
    .into_iter()
    .chain(s.eavesdroppers_xy_m.iter().copied())
    .collect();
    let all = nodes.iter().chain(plan.position_m.iter());
    let x = padded_span(all.clone().map(|p| p.x), 0.05, 50.0);
    let y = padded_span(all.map(|p| p.y), 0.05, 50.0);
    // Size the figure to the data so the equal-aspect padding below stays small.
    let extra_h = 2 * MARGIN_PX + X_LABEL_AREA_PX + 40;
    let plot_w = f64::from(width - 2 * MARGIN_PX - Y_LABEL_AREA_PX);
    let height = ((plot_w * len(&y) / len(&x)) as u32 + extra_h).clamp(400, 1000);

    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE)?;
        let title = format!(
            "UAV trajectory, T = {} s, SEE = {:.2} kbit/J",
            s.horizon_s,
            eval.see_bits_per_joule / 1e3
        );
        let area = titled_area(&root, &title)?;
        let (w_px, h_px) = area.dim_in_pixel();
        let (x, y) = equal_aspect(
            x,
            y,
            f64::from(w_px.saturating_sub(Y_LABEL_AREA_PX).max(1)),
            f64::from(h_px.saturating_sub(X_LABEL_AREA_PX).max(1)),
        );
        let mut chart = ChartBuilder::on(&area)
            .x_label_area_size(X_LABEL_AREA_PX)
            .y_label_area_size(Y_LABEL_AREA_PX)
            .build_cartesian_2d(x, y)?;
        chart
            .configure_mesh()
            .x_desc("x (m)")
            .y_desc("y (m)")
            .light_line_style(WHITE.mix(0.0))
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .label_style((FONT, 14))
            .draw()?;

        // The path, slot by slot, merged into runs of equal schedule so each run is one
        // polyline (fewer elements, no gaps at the joints).
        let (receive, forward) = schedule_runs(plan);
        for (runs, colour, label) in [
            (receive, RECEIVE_COLOUR, "S→R (receive)"),
            (forward, FORWARD_COLOUR, "R→D (forward)"),
        ] {
            if runs.is_empty() {
                continue;
            }
            chart
                .draw_series(
                    runs.into_iter()
                        .map(|pts| PathElement::new(pts, colour.stroke_width(2))),
                )?
                .label(label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                });
        }

        // A small '+' at every sampled point q[n], n = 1..=N.
        let plus = NODE_COLOUR.mix(0.6).stroke_width(1);
        chart.draw_series(
            plan.position_m
                .iter()
                .skip(1)
                .filter_map(finite_xy)
                .map(|p| {
                    EmptyElement::at(p)
                        + PathElement::new(vec![(-3, 0), (3, 0)], plus)
                        + PathElement::new(vec![(0, -3), (0, 3)], plus)
                }),
        )?;

        // Ground nodes: S and D as circles, eavesdroppers as crosses.
        let node = NODE_COLOUR.stroke_width(2);
        let label_style = (FONT, 16).into_font().color(&NODE_COLOUR);
        let labelled = |p: (f64, f64), text: String| {
            EmptyElement::at(p) + Text::new(text, (8, -18), label_style.clone())
        };
        for (p, text) in [(s.source_xy_m, "S"), (s.destination_xy_m, "D")] {
            if let Some(p) = finite_xy(&p) {
                chart.draw_series(std::iter::once(
                    labelled(p, text.to_owned()) + Circle::new((0, 0), 6, node),
                ))?;
            }
        }
        for (k, e) in s.eavesdroppers_xy_m.iter().enumerate() {
            if let Some(p) = finite_xy(e) {
                chart.draw_series(std::iter::once(
                    labelled(p, format!("E{}", k + 1)) + Cross::new((0, 0), 6, node),
                ))?;
            }
        }
        for (p, text) in [(s.start_xy_m, "start"), (s.final_xy_m, "final")] {
            if let Some(p) = finite_xy(&p) {
                chart.draw_series(std::iter::once(
                    labelled(p, text.to_owned())
                        + TriangleMarker::new((0, 0), 7, NODE_COLOUR.filled()),
                ))?;
            }
        }

        draw_legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        root.present()?;
    }
    Ok(svg)
}

/// Fig. 5: cumulative secure bits received by the relay (from the plan's initial buffer on)
/// and cumulative bits forwarded to D, in Mbit, against the slot index n = 0..=N.
///
/// Information causality (P1) holds when the forwarded line never rises above the received
/// one.
pub fn causality_svg(s: &Scenario, plan: &Plan, eval: &Evaluation) -> Result<String, PlotError> {
    let received = cumulative(
        plan.initial_buffer_bits,
        eval.slots.iter().map(|f| f.received_bits),
    );
    let forwarded = cumulative(0.0, eval.slots.iter().map(|f| f.forwarded_bits));
    // An integer axis so short plans get whole slot numbers as ticks.
    let n_max = u32::try_from(eval.slots.len().max(1)).unwrap_or(u32::MAX);
    let top = received
        .iter()
        .chain(&forwarded)
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let top = if top > 0.0 { top * 1.05 } else { 1.0 };

    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (800, 500)).into_drawing_area();
        root.fill(&WHITE)?;
        let title = format!("Information causality, T = {} s", s.horizon_s);
        let area = titled_area(&root, &title)?;
        let mut chart = ChartBuilder::on(&area)
            .x_label_area_size(X_LABEL_AREA_PX)
            .y_label_area_size(Y_LABEL_AREA_PX)
            .build_cartesian_2d(0..n_max, 0.0..top)?;
        chart
            .configure_mesh()
            .x_desc("slot index n")
            .y_desc("cumulative bits (Mbit)")
            .y_label_formatter(&tick)
            .label_style((FONT, 14))
            .draw()?;
        for (values, colour, label) in [
            (
                received,
                RECEIVE_COLOUR,
                "received securely by R (cumulative)",
            ),
            (forwarded, FORWARD_COLOUR, "forwarded to D (cumulative)"),
        ] {
            let points = values
                .into_iter()
                .enumerate()
                .filter(|(_, bits)| bits.is_finite())
                .filter_map(|(n, bits)| Some((u32::try_from(n).ok()?, bits)));
            chart
                .draw_series(LineSeries::new(points, colour.stroke_width(2)))?
                .label(label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                });
        }
        // Both curves rise with n, so the upper left stays clear.
        draw_legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
        root.present()?;
    }
    Ok(svg)
}

/// Fig. 4: SEE (kbit/J) against the source budget P̄s (dBm), one line with markers per
/// series. Series are drawn in the order they first appear in `rows`; a series missing from
/// a row (or non-finite there) simply has no point at that budget.
pub fn power_sweep_svg(rows: &[SweepRow], title: &str) -> Result<String, PlotError> {
    let mut names: Vec<&str> = Vec::new();
    for (name, _) in rows.iter().flat_map(|r| &r.series) {
        if !names.contains(&name.as_str()) {
            names.push(name);
        }
    }
    let x = padded_span(rows.iter().map(|r| r.source_power_avg_dbm), 0.03, 1.0);
    let top = rows
        .iter()
        .flat_map(|r| r.series.iter().map(|(_, see)| *see))
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let top = if top > 0.0 { top * 1.1 } else { 1.0 };

    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (800, 500)).into_drawing_area();
        root.fill(&WHITE)?;
        let area = titled_area(&root, title)?;
        let mut chart = ChartBuilder::on(&area)
            .x_label_area_size(X_LABEL_AREA_PX)
            .y_label_area_size(Y_LABEL_AREA_PX)
            .build_cartesian_2d(x, 0.0..top)?;
        chart
            .configure_mesh()
            .x_desc("P̄s (dBm)")
            .y_desc("SEE (kbit/J)")
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .label_style((FONT, 14))
            .draw()?;
        for (i, name) in names.iter().enumerate() {
            let colour = SERIES_COLOURS[i % SERIES_COLOURS.len()];
            let points: Vec<(f64, f64)> = rows
                .iter()
                .filter_map(|r| {
                    let (_, see) = r.series.iter().find(|(n, _)| n == name)?;
                    Some((r.source_power_avg_dbm, *see))
                })
                .filter(|(p, see)| p.is_finite() && see.is_finite())
                .collect();
            chart
                .draw_series(LineSeries::new(
                    points.iter().copied(),
                    colour.stroke_width(2),
                ))?
                .label(*name)
                .legend(move |(x, y)| {
                    EmptyElement::at((x + 10, y))
                        + PathElement::new(vec![(-10, 0), (10, 0)], colour.stroke_width(2))
                        + Circle::new((0, 0), 4, colour.filled())
                });
            chart.draw_series(
                points
                    .into_iter()
                    .map(|p| Circle::new(p, 4, colour.filled())),
            )?;
        }
        // SEE grows with the source budget in the paper's Fig. 4: keep the legend upper left.
        draw_legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
        root.present()?;
    }
    Ok(svg)
}

/// Convergence of the planner: SEE against outer iteration (left) and against elapsed time
/// (right), one line per run (each start on the coarse grid, then the fine grid). The SEE of a
/// coarse run is the model's on its own grid.
pub fn convergence_svg(points: &[ConvergencePoint], title: &str) -> Result<String, PlotError> {
    let mut runs: Vec<&str> = Vec::new();
    for p in points {
        if !runs.contains(&p.run.as_str()) {
            runs.push(&p.run);
        }
    }
    // The initial points of cold runs can be far below zero; start the axis at zero.
    let finite = || points.iter().filter(|p| p.see_bits_per_joule.is_finite());
    let top = finite()
        .map(|p| p.see_bits_per_joule / 1e3)
        .fold(0.0, f64::max);
    let top = if top > 0.0 { top * 1.08 } else { 1.0 };
    let last_it = points.iter().map(|p| p.iteration).max().unwrap_or(1).max(1) as f64;
    let last_t = finite().map(|p| p.elapsed_s).fold(0.0, f64::max).max(1e-3);

    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1200, 500)).into_drawing_area();
        root.fill(&WHITE)?;
        let area = titled_area(&root, title)?;
        let panels = area.split_evenly((1, 2));
        for (k, panel) in panels.iter().enumerate() {
            let x_max = if k == 0 { last_it } else { last_t * 1.02 };
            let mut chart = ChartBuilder::on(panel)
                .margin(5)
                .x_label_area_size(X_LABEL_AREA_PX)
                .y_label_area_size(Y_LABEL_AREA_PX)
                .build_cartesian_2d(0.0..x_max, 0.0..top)?;
            chart
                .configure_mesh()
                .x_desc(if k == 0 {
                    "outer iteration"
                } else {
                    "elapsed (s)"
                })
                .y_desc("SEE (kbit/J)")
                .x_label_formatter(&tick)
                .y_label_formatter(&tick)
                .label_style((FONT, 14))
                .draw()?;
            for (i, run) in runs.iter().enumerate() {
                let colour = SERIES_COLOURS[i % SERIES_COLOURS.len()];
                let line: Vec<(f64, f64)> = finite()
                    .filter(|p| p.run == *run)
                    .map(|p| {
                        let x = if k == 0 {
                            f64::from(p.iteration)
                        } else {
                            p.elapsed_s
                        };
                        (x, (p.see_bits_per_joule / 1e3).max(0.0))
                    })
                    .collect();
                let series = chart.draw_series(LineSeries::new(line, colour.stroke_width(2)))?;
                if k == 0 {
                    series.label(*run).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                    });
                }
            }
            if k == 0 {
                draw_legend(&mut chart, SeriesLabelPosition::LowerRight)?;
            }
        }
        root.present()?;
    }
    Ok(svg)
}

/// Puts a title on top of `root` (after the outer margin) and returns the area below it.
fn titled_area<'a>(
    root: &DrawingArea<SVGBackend<'a>, Shift>,
    title: &str,
) -> Result<DrawingArea<SVGBackend<'a>, Shift>, PlotError> {
    let area = root.margin(MARGIN_PX, MARGIN_PX, MARGIN_PX, MARGIN_PX);
    Ok(area.titled(title, (FONT, 22))?)
}

/// Draws the series legend in a framed box at `position`.
fn draw_legend<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: SeriesLabelPosition,
) -> Result<(), PlotError>
where
    DB: DrawingBackend + 'a,
    CT: CoordTranslate,
{
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT, 14))
        .draw()?;
    Ok(())
}

/// Points of one polyline, in plot coordinates (m).
type Polyline = Vec<(f64, f64)>;

/// The path split into runs of slots with the same schedule: (receiving runs, forwarding
/// runs). Slot n (segment q[n-1] -> q[n]) counts as receiving when lambda[n] >= 0.5.
/// A non-finite point ends the current run so no segment is drawn to or from it.
fn schedule_runs(plan: &Plan) -> (Vec<Polyline>, Vec<Polyline>) {
    let (mut receive, mut forward) = (Vec::new(), Vec::new());
    let mut run: Polyline = Vec::new();
    let mut run_receives = true;
    let slots = plan
        .receive_fraction
        .len()
        .min(plan.position_m.len().saturating_sub(1));
    let mut flush = |run: &mut Polyline, receives: bool| {
        if run.len() >= 2 {
            let done = std::mem::take(run);
            if receives {
                receive.push(done)
            } else {
                forward.push(done)
            }
        } else {
            run.clear();
        }
    };
    for n in 1..=slots {
        let receives = plan.receive_fraction[n - 1] >= 0.5;
        let (Some(from), Some(to)) = (
            finite_xy(&plan.position_m[n - 1]),
            finite_xy(&plan.position_m[n]),
        ) else {
            flush(&mut run, run_receives);
            continue;
        };
        if run.is_empty() || receives != run_receives {
            flush(&mut run, run_receives);
            run.push(from);
            run_receives = receives;
        }
        run.push(to);
    }
    flush(&mut run, run_receives);
    (receive, forward)
}

/// `start` followed by its running sums with `steps`, in Mbit (N + 1 values).
fn cumulative(start: f64, steps: impl Iterator<Item = f64>) -> Vec<f64> {
    std::iter::once(start)
        .chain(steps.scan(start, |acc, b| {
            *acc += b;
            Some(*acc)
        }))
        .map(|bits| bits / 1e6)
        .collect()
}

/// A point as plot coordinates, or `None` when it is not finite.
fn finite_xy(p: &Vector2<f64>) -> Option<(f64, f64)> {
    (p.x.is_finite() && p.y.is_finite()).then_some((p.x, p.y))
}

/// Range covering the finite `values`, widened by `rel` of its length on each side and at
/// least `min_pad` (so a single value or a flat line still gets a visible range).
fn padded_span(values: impl Iterator<Item = f64>, rel: f64, min_pad: f64) -> Range<f64> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if lo > hi {
        return 0.0..1.0;
    }
    let pad = ((hi - lo) * rel).max(min_pad);
    lo - pad..hi + pad
}

/// Tick label without float noise or trailing zeros: 300, 2.5, 0.125.
fn tick(v: &f64) -> String {
    let text = format!("{v:.3}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".to_owned()
    } else {
        text.to_owned()
    }
}

/// Length of a range.
fn len(r: &Range<f64>) -> f64 {
    r.end - r.start
}

/// Widens the range of the axis with fewer metres per pixel, about its centre, so that both
/// axes have the same scale on a `w_px` x `h_px` plotting area.
fn equal_aspect(x: Range<f64>, y: Range<f64>, w_px: f64, h_px: f64) -> (Range<f64>, Range<f64>) {
    let scale = (len(&x) / w_px).max(len(&y) / h_px);
    let widen = |r: Range<f64>, px: f64| {
        let (mid, half) = ((r.start + r.end) / 2.0, scale * px / 2.0);
        mid - half..mid + half
    };
    (widen(x, w_px), widen(y, h_px))
}
