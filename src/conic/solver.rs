//! Assembly into Clarabel's CSC form and a persistent solver that updates data in place.

use std::fmt;

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use thiserror::Error;

use super::model::{ConeKind, Model};

/// Solver settings (a plain struct with documented defaults, as Clarabel's own).
#[derive(Debug, Clone, PartialEq)]
pub struct SolverSettings {
    /// Interior-point iteration cap. Default 200.
    pub max_iter: u32,
    /// Absolute duality-gap tolerance. Default 1e-8.
    pub tol_gap_abs: f64,
    /// Relative duality-gap tolerance. Default 1e-8.
    pub tol_gap_rel: f64,
    /// Feasibility tolerance. Default 1e-8.
    pub tol_feas: f64,
    /// Wall-time cap per solve, s. Default unlimited.
    pub time_limit_s: f64,
    /// Print Clarabel's iteration log. Default false.
    pub verbose: bool,
    /// Relative and absolute stopping tolerances of Clarabel's iterative refinement of each
    /// KKT solve. Defaults 1e-13 and 1e-12 (Clarabel's). Refinement is a large share of the
    /// solve time, and the planner judges every step by the model afterwards.
    pub refinement_reltol: f64,
    pub refinement_abstol: f64,
    /// Whether Clarabel refines each KKT solve at all. Default true.
    pub refinement: bool,
}

impl Default for SolverSettings {
    fn default() -> Self {
        SolverSettings {
            max_iter: 200,
            tol_gap_abs: 1e-8,
            tol_gap_rel: 1e-8,
            tol_feas: 1e-8,
            time_limit_s: f64::INFINITY,
            verbose: false,
            refinement_reltol: 1e-13,
            refinement_abstol: 1e-12,
            refinement: true,
        }
    }
}

impl SolverSettings {
    fn clarabel(&self) -> DefaultSettings<f64> {
        DefaultSettings {
            max_iter: self.max_iter,
            tol_gap_abs: self.tol_gap_abs,
            tol_gap_rel: self.tol_gap_rel,
            tol_feas: self.tol_feas,
            time_limit: self.time_limit_s,
            verbose: self.verbose,
            iterative_refinement_reltol: self.refinement_reltol,
            iterative_refinement_abstol: self.refinement_abstol,
            iterative_refinement_enable: self.refinement,
            // In-place data updates need both off (Clarabel's data_updating).
            presolve_enable: false,
            input_sparse_dropzeros: false,
            max_threads: 1,
            ..DefaultSettings::default()
        }
    }
}

/// How a solve ended, when it produced a point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolveStatus {
    /// Optimal to the requested tolerances.
    Solved,
    /// Optimal to Clarabel's reduced tolerances.
    AlmostSolved,
    /// Stopped early (iteration or time cap, or lack of progress) at a finite point; the
    /// caller must check the point itself.
    Inexact,
}

/// Why a solve gave no usable point.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ConicError {
    /// Clarabel rejected the problem data.
    #[error("solver setup failed: {0}")]
    Setup(String),
    /// Certified (or almost certified) infeasible.
    #[error("problem is primal infeasible ({0})")]
    Infeasible(String),
    /// Certified (or almost) unbounded.
    #[error("problem is unbounded ({0})")]
    Unbounded(String),
    /// Numerical failure or no finite point.
    #[error("solver failed: {0}")]
    Failed(String),
}

/// A primal point and how it was obtained.
#[derive(Debug, Clone)]
pub struct Solution {
    /// Values of the variables, indexed by [`super::Var::index`].
    pub x: Vec<f64>,
    /// How the solve ended.
    pub status: SolveStatus,
    /// Objective value of the model (maximised models report the maximum), incl. constant.
    pub objective: f64,
    /// Interior-point iterations.
    pub iterations: u32,
    /// Clarabel's solve time, s.
    pub solve_time_s: f64,
    /// Whether the solve reused a resident solver (same sparsity pattern).
    pub reused: bool,
}

impl Solution {
    /// Value of a variable.
    pub fn value(&self, v: super::Var) -> f64 {
        self.x[v.index()]
    }

    /// Value of an affine expression.
    pub fn eval(&self, e: &super::Affine) -> f64 {
        e.value(&self.x)
    }
}

/// The assembled data: minimise q'x s.t. A x + s = b, s in K.
#[derive(Debug, Clone, PartialEq)]
struct Assembled {
    m: usize,
    n: usize,
    colptr: Vec<usize>,
    rowval: Vec<usize>,
    nzval: Vec<f64>,
    b: Vec<f64>,
    q: Vec<f64>,
    q_const: f64,
    cones: Vec<ConeSig>,
}

/// A cone in Clarabel's order, comparable for pattern reuse.
#[derive(Debug, Clone, Copy, PartialEq)]
enum ConeSig {
    Zero(usize),
    Nonneg(usize),
    Soc(usize),
    Exp,
    Pow(f64),
}

impl ConeSig {
    fn clarabel(self) -> SupportedConeT<f64> {
        match self {
            ConeSig::Zero(n) => SupportedConeT::ZeroConeT(n),
            ConeSig::Nonneg(n) => SupportedConeT::NonnegativeConeT(n),
            ConeSig::Soc(n) => SupportedConeT::SecondOrderConeT(n),
            ConeSig::Exp => SupportedConeT::ExponentialConeT(),
            ConeSig::Pow(a) => SupportedConeT::PowerConeT(a),
        }
    }
}

fn kind_rank(k: ConeKind) -> u8 {
    match k {
        ConeKind::Zero => 0,
        ConeKind::Nonnegative => 1,
        ConeKind::SecondOrder => 2,
        ConeKind::Exponential => 3,
        ConeKind::Power(_) => 4,
    }
}

fn assemble(model: &Model) -> Assembled {
    // Rows grouped by cone kind (stable), so all equalities form one zero cone and all
    // inequalities one nonnegative cone: fewer, larger cones for Clarabel.
    let mut order: Vec<usize> = (0..model.blocks.len()).collect();
    order.sort_by_key(|&i| kind_rank(model.blocks[i].kind));
    let n = model.n_vars;
    let mut cones: Vec<ConeSig> = Vec::new();
    let mut triplets: Vec<(usize, usize, f64)> = Vec::new();
    let mut b = Vec::with_capacity(model.n_rows());
    for &bi in &order {
        let block = &model.blocks[bi];
        let rows = block.exprs.len();
        match (block.kind, cones.last_mut()) {
            (ConeKind::Zero, Some(ConeSig::Zero(k))) => *k += rows,
            (ConeKind::Nonnegative, Some(ConeSig::Nonneg(k))) => *k += rows,
            (ConeKind::Zero, _) => cones.push(ConeSig::Zero(rows)),
            (ConeKind::Nonnegative, _) => cones.push(ConeSig::Nonneg(rows)),
            (ConeKind::SecondOrder, _) => cones.push(ConeSig::Soc(rows)),
            (ConeKind::Exponential, _) => cones.push(ConeSig::Exp),
            (ConeKind::Power(a), _) => cones.push(ConeSig::Pow(a)),
        }
        for e in &block.exprs {
            let row = b.len();
            // s = b - A x must equal the expression c + a'x: b = c, A = -a.
            for (col, coef) in e.compacted() {
                triplets.push((col, row, -coef));
            }
            b.push(e.constant);
        }
    }
    let m = b.len();
    triplets.sort_by_key(|x| (x.0, x.1));
    let mut colptr = vec![0usize; n + 1];
    let mut rowval = Vec::with_capacity(triplets.len());
    let mut nzval: Vec<f64> = Vec::with_capacity(triplets.len());
    let mut last: Option<(usize, usize)> = None;
    for (col, row, v) in triplets {
        if last == Some((col, row)) {
            // Same variable in two expressions of one row cannot happen (compacted), but a
            // repeated (col, row) would be summed.
            if let Some(z) = nzval.last_mut() {
                *z += v;
            }
            continue;
        }
        last = Some((col, row));
        colptr[col + 1] += 1;
        rowval.push(row);
        nzval.push(v);
    }
    for j in 0..n {
        colptr[j + 1] += colptr[j];
    }
    let mut q = vec![0.0; n];
    for (col, coef) in model.cost.compacted() {
        q[col] += coef;
    }
    Assembled {
        m,
        n,
        colptr,
        rowval,
        nzval,
        b,
        q,
        q_const: model.cost.constant,
        cones,
    }
}

impl Assembled {
    fn same_pattern(&self, other: &Assembled) -> bool {
        self.m == other.m
            && self.n == other.n
            && self.colptr == other.colptr
            && self.rowval == other.rowval
            && self.cones == other.cones
    }

    fn a_matrix(&self) -> CscMatrix<f64> {
        CscMatrix::new(
            self.m,
            self.n,
            self.colptr.clone(),
            self.rowval.clone(),
            self.nzval.clone(),
        )
    }
}

/// What the last solve cost, as Clarabel reports it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SolveStats {
    /// Interior-point iterations.
    pub ipm_iterations: u32,
    /// Wall time of Clarabel's solve, s (excludes model building, assembly and setup).
    pub solve_s: f64,
}

/// A reusable solver: the first solve of a sparsity pattern sets Clarabel up; later solves of
/// a model with the same pattern only overwrite A, b and q (`update_*`), skipping the
/// symbolic factorisation.
pub struct Solver {
    settings: SolverSettings,
    resident: Option<(DefaultSolver<f64>, Assembled)>,
    last: Option<SolveStats>,
}

impl fmt::Debug for Solver {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Solver")
            .field("settings", &self.settings)
            .field("resident", &self.resident.is_some())
            .finish()
    }
}

impl Solver {
    /// A solver with the given settings and nothing resident.
    pub fn new(settings: SolverSettings) -> Self {
        Solver {
            settings,
            resident: None,
            last: None,
        }
    }

    /// The settings in force.
    pub fn settings(&self) -> &SolverSettings {
        &self.settings
    }

    /// Changes the settings. A resident Clarabel instance keeps its symbolic factorisation
    /// (tolerances may change between solves); it is dropped only if Clarabel refuses.
    pub fn set_settings(&mut self, settings: SolverSettings) {
        if settings != self.settings {
            if let Some((solver, _)) = &mut self.resident {
                if solver.update_settings(settings.clarabel()).is_err() {
                    self.resident = None;
                }
            }
            self.settings = settings;
        }
    }

    /// The cost of the last solve that reached Clarabel's interior-point loop, if any; taken
    /// (reset to `None`) by the call.
    pub fn take_stats(&mut self) -> Option<SolveStats> {
        self.last.take()
    }

    /// Solve `model`; `maximize` models report their maximum.
    pub fn solve(&mut self, model: &Model) -> Result<Solution, ConicError> {
        self.last = None;
        let data = assemble(model);
        let reused = match &mut self.resident {
            Some((solver, old)) if old.same_pattern(&data) => {
                let res = solver
                    .update_A(&data.nzval)
                    .and_then(|_| solver.update_b(&data.b))
                    .and_then(|_| solver.update_q(&data.q));
                match res {
                    Ok(()) => {
                        *old = data.clone();
                        true
                    }
                    Err(_) => false,
                }
            }
            _ => false,
        };
        if !reused {
            self.resident = None;
            let p = CscMatrix::zeros((data.n, data.n));
            let cones: Vec<SupportedConeT<f64>> = data.cones.iter().map(|c| c.clarabel()).collect();
            let solver = DefaultSolver::new(
                &p,
                &data.q,
                &data.a_matrix(),
                &data.b,
                &cones,
                self.settings.clarabel(),
            )
            .map_err(|e| ConicError::Setup(e.to_string()))?;
            self.resident = Some((solver, data));
        }
        let Some((solver, data)) = self.resident.as_mut() else {
            return Err(ConicError::Failed("no resident solver".into()));
        };
        // Timed for reports only (`SolveStats`); no result depends on it.
        let t0 = std::time::Instant::now();
        solver.solve();
        let solve_s = t0.elapsed().as_secs_f64();
        let sol = &solver.solution;
        self.last = Some(SolveStats {
            ipm_iterations: sol.iterations,
            solve_s,
        });
        let status = match sol.status {
            SolverStatus::Solved => SolveStatus::Solved,
            SolverStatus::AlmostSolved => SolveStatus::AlmostSolved,
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                return Err(ConicError::Infeasible(format!("{:?}", sol.status)))
            }
            SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => {
                return Err(ConicError::Unbounded(format!("{:?}", sol.status)))
            }
            SolverStatus::MaxIterations
            | SolverStatus::MaxTime
            | SolverStatus::InsufficientProgress => SolveStatus::Inexact,
            other => return Err(ConicError::Failed(format!("{other:?}"))),
        };
        if sol.x.iter().any(|v| !v.is_finite()) {
            return Err(ConicError::Failed(format!(
                "{:?} with a non-finite point",
                sol.status
            )));
        }
        let min_obj = data.q.iter().zip(&sol.x).map(|(q, x)| q * x).sum::<f64>() + data.q_const;
        Ok(Solution {
            x: sol.x.clone(),
            status,
            objective: if model.maximize { -min_obj } else { min_obj },
            iterations: sol.iterations,
            solve_time_s: sol.solve_time,
            reused,
        })
    }
}
