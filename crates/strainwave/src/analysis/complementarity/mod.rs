//! The contact problem of the force analysis (docs/model.md §5) in its discrete form, and
//! its two solvers.
//!
//! After the Bubnov–Galerkin discretisation every contact — a ball, a hat of the
//! outer-ring/bore pressure, a hat of a tooth line load — is a node i with a
//! generalised force f_i ≥ 0 (newtons) and a conjugate gap (metres, the hat-weighted
//! mean gap):
//!
//!   s_i = g0_i + Σ_j C_ij f_j + (B t)_i + h_i(f_i),
//!
//! where C is the symmetric compliance matrix of the elastic bodies, t are free
//! unknowns (rigid translations, the windup angle) with the equilibrium equations
//! Bᵀ f = r, and h_i is the node's own contact law: 0 for a rigid contact, f/k for a
//! compliant layer, (f/K)^{2/3} for a Hertz point contact. The unilateral conditions
//! are f_i ≥ 0, s_i ≥ 0, f_i s_i = 0. This is the optimality system of a convex
//! problem (the complementary energy), so its solution is unique whichever way it is
//! found.
//!
//! Two solvers share one inner Newton solve of the active nodes:
//! - [`Method::ActiveSet`] (default): a primal–dual active set. After each inner
//!   solve, every node with a negative force leaves the active set and every node
//!   with a negative gap joins it, at once.
//! - [`Method::RestoringForces`]: the paper's method. Start with every node in
//!   contact; where the solution shows tension, restoring forces cancel it (the node
//!   leaves); only when no node is in tension, the most overlapped free node is
//!   brought back; repeat until no node is in tension or in overlap.

use faer::prelude::*;
use faer::Mat;
use rayon::prelude::*;

use crate::error::{Error, Result};

/// The contact law of one node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Law {
    /// No compliance of its own: s = g.
    Rigid,
    /// A compliant layer: s = g + f/k, k in N/m.
    Linear {
        /// Stiffness, N/m.
        stiffness: f64,
    },
    /// Hertz point contact: f = K δ^{3/2}, s = g + δ; K in N/m^{3/2}.
    Hertz {
        /// K of f = K δ^{3/2}.
        k: f64,
    },
}

impl Law {
    /// Force and its derivative for the node unknown y (the force itself, or the
    /// approach δ for Hertz, extended oddly below zero so a tension shows as f < 0).
    fn force(self, y: f64) -> (f64, f64) {
        match self {
            Law::Rigid | Law::Linear { .. } => (y, 1.0),
            Law::Hertz { k } => {
                let r = y.abs().sqrt();
                (k * y * r, 1.5 * k * r)
            }
        }
    }

    /// Own approach h and its derivative with respect to y.
    fn approach(self, y: f64) -> (f64, f64) {
        match self {
            Law::Rigid => (0.0, 0.0),
            Law::Linear { stiffness } => (y / stiffness, 1.0 / stiffness),
            Law::Hertz { .. } => (y, 1.0),
        }
    }

    /// The node unknown y for a force f ≥ 0.
    fn unknown_for(self, f: f64) -> f64 {
        match self {
            Law::Rigid | Law::Linear { .. } => f,
            Law::Hertz { k } => (f.max(0.0) / k).powf(2.0 / 3.0),
        }
    }
}

/// A discrete contact problem.
#[derive(Debug, Clone)]
pub struct Problem {
    /// Initial gaps g0, metres.
    pub gap0: Vec<f64>,
    /// Compliance C (N × N, symmetric), m/N.
    pub compliance: Mat<f64>,
    /// Coupling B of the free unknowns into the gaps (N × m).
    pub coupling: Mat<f64>,
    /// Right-hand side r of the equilibrium equations Bᵀ f = r (m).
    pub load: Vec<f64>,
    /// Contact law of each node.
    pub laws: Vec<Law>,
}

/// Which solver.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Primal–dual active set (default).
    #[default]
    ActiveSet,
    /// The paper's restoring-forces method.
    RestoringForces,
}

impl Method {
    /// Name for output.
    pub fn name(self) -> &'static str {
        match self {
            Method::ActiveSet => "active-set",
            Method::RestoringForces => "restoring-forces",
        }
    }
}

/// Solver settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Which method.
    pub method: Method,
    /// Relative tolerance on the gaps of active nodes and on equilibrium.
    pub tolerance: f64,
    /// Most outer (contact-state) iterations.
    pub max_iterations: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            method: Method::ActiveSet,
            tolerance: 1e-10,
            max_iterations: 500,
        }
    }
}

/// A solution of the contact problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Forces f ≥ 0, N.
    pub forces: Vec<f64>,
    /// Gaps s including each node's own approach (0 where in contact), m.
    pub gaps: Vec<f64>,
    /// Free unknowns t.
    pub free: Vec<f64>,
    /// Outer iterations used.
    pub iterations: usize,
    /// Inner Newton iterations used in all.
    pub newton_iterations: usize,
    /// Final complementarity residual, relative to the gap scale.
    pub residual: f64,
    /// The method used.
    pub method: Method,
}

/// Rows of [`Problem::gaps`] taken as one block of its parallel sum.
const GAP_ROWS: usize = 128;

/// The submatrix of `m` on `rows` and `cols`, gathered a column at a time.
fn gather(m: &Mat<f64>, rows: &[usize], cols: &[usize]) -> Mat<f64> {
    let mut out = Mat::<f64>::zeros(rows.len(), cols.len());
    for (b, &j) in cols.iter().enumerate() {
        let from = m.col_as_slice(j);
        for (o, &i) in out.col_as_slice_mut(b).iter_mut().zip(rows) {
            *o = from[i];
        }
    }
    out
}

/// The factorisation of the active linear nodes' block in [`Problem::solve_active`].
enum Factor {
    Cholesky(faer::linalg::solvers::Llt<f64>),
    Lu(faer::linalg::solvers::PartialPivLu<f64>),
}

impl Problem {
    /// Number of contact nodes.
    pub fn len(&self) -> usize {
        self.gap0.len()
    }

    /// True if there are no contact nodes.
    pub fn is_empty(&self) -> bool {
        self.gap0.is_empty()
    }

    fn check(&self) -> Result<()> {
        let n = self.len();
        let m = self.coupling.ncols();
        let ok = self.compliance.nrows() == n
            && self.compliance.ncols() == n
            && self.coupling.nrows() == n
            && self.load.len() == m
            && self.laws.len() == n;
        if !ok {
            return Err(Error::invalid(
                "contact problem",
                n,
                "inconsistent sizes of gaps, compliance, coupling, load and laws",
            ));
        }
        Ok(())
    }

    /// Forces of the active nodes from their unknowns y; zero elsewhere.
    fn active_forces(&self, active: &[bool], y: &[f64]) -> Vec<f64> {
        (0..self.len())
            .map(|i| {
                if active[i] {
                    self.laws[i].force(y[i]).0
                } else {
                    0.0
                }
            })
            .collect()
    }

    /// Gaps s for forces given through node unknowns y (active nodes) and t:
    /// s = g₀ + C f + B t (+ each active node's own approach), the columns of C and
    /// B added where the force or the free unknown is not zero (most nodes carry none).
    /// The rows are taken in blocks of [`GAP_ROWS`] in parallel, each row's sum in the
    /// same order whatever the blocks.
    fn gaps(&self, f: &[f64], t: &[f64], y: &[f64], active: &[bool]) -> Vec<f64> {
        let mut s = self.gap0.clone();
        let loaded: Vec<(usize, f64)> = f
            .iter()
            .copied()
            .enumerate()
            .filter(|&(_, fj)| fj != 0.0)
            .collect();
        s.par_chunks_mut(GAP_ROWS)
            .enumerate()
            .for_each(|(block, rows)| {
                let start = block * GAP_ROWS;
                let range = start..start + rows.len();
                for &(j, fj) in &loaded {
                    let column = &self.compliance.col_as_slice(j)[range.clone()];
                    for (si, c) in rows.iter_mut().zip(column) {
                        *si += c * fj;
                    }
                }
                for (k, &tk) in t.iter().enumerate() {
                    if tk != 0.0 {
                        let column = &self.coupling.col_as_slice(k)[range.clone()];
                        for (si, b) in rows.iter_mut().zip(column) {
                            *si += b * tk;
                        }
                    }
                }
            });
        for (i, si) in s.iter_mut().enumerate() {
            if active[i] {
                *si += self.laws[i].approach(y[i]).0;
            }
        }
        s
    }

    /// Solves the active nodes' equations by Newton's method. `y` holds the node
    /// unknowns (updated in place for active nodes), `t` the free unknowns; returns the
    /// iterations and the converged forces and gaps ([`Self::active_forces`], [`Self::gaps`]).
    ///
    /// The Newton system for the active nodes and the free unknowns is
    ///
    /// [C D + H   B] [Δy]   [−s]
    /// [Bᵀ D      0] [Δt] = [−e],
    ///
    /// D = diag(∂f/∂y), H = diag(∂h/∂y). Only the Hertz nodes (the balls) make it change
    /// from one iteration to the next: for rigid and linear nodes (L) D = 1 and H is
    /// constant. So the L block A_LL = C_LL + H_L is factorised once for the active set,
    /// X = A_LL⁻¹ C_LH and Y = A_LL⁻¹ B_L once, and each iteration eliminates Δy_L =
    /// A_LL⁻¹ r_L − X D_H Δy_H − Y Δt and solves the small system left for the Hertz
    /// nodes' Δy_H and Δt:
    ///
    /// [(C_HH − C_HL X) D_H + H_H    B_H − C_HL Y] [Δy_H]   [r_H − C_HL z]
    /// [(B_Hᵀ − B_Lᵀ X) D_H          −B_Lᵀ Y     ] [Δt  ] = [r_t − B_Lᵀ z],  z = A_LL⁻¹ r_L.
    fn solve_active(
        &self,
        active: &[bool],
        y: &mut [f64],
        t: &mut [f64],
        tol: f64,
    ) -> Result<(usize, Vec<f64>, Vec<f64>)> {
        let idx: Vec<usize> = (0..self.len()).filter(|&i| active[i]).collect();
        let m = t.len();
        let undetermined = self.undetermined_free(&idx);
        let scale = self.gap_scale();
        let hertz = |i: usize| matches!(self.laws[i], Law::Hertz { .. });
        let lin: Vec<usize> = idx.iter().copied().filter(|&i| !hertz(i)).collect();
        let hz: Vec<usize> = idx.iter().copied().filter(|&i| hertz(i)).collect();
        let (nl, nh) = (lin.len(), hz.len());
        let singular = |it: usize, residual: f64| Error::SingularContactSystem {
            method: "Newton (active nodes)".into(),
            iteration: it,
            residual,
        };
        // The constant L block and its eliminations.
        let mut a_ll = gather(&self.compliance, &lin, &lin);
        for (a, &i) in lin.iter().enumerate() {
            a_ll[(a, a)] += self.laws[i].approach(y[i]).1;
        }
        // A_LL is symmetric (a compliance plus the nodes' own approach slopes) and
        // positive definite wherever the active nodes are independent: Cholesky, at
        // half LU's cost, with LU where it fails.
        let factor = (nl > 0).then(|| match a_ll.llt(faer::Side::Lower) {
            Ok(llt) => Factor::Cholesky(llt),
            Err(_) => Factor::Lu(a_ll.partial_piv_lu()),
        });
        let solve_l = |rhs: Mat<f64>| -> Mat<f64> {
            match &factor {
                Some(Factor::Cholesky(f)) => f.solve(&rhs),
                Some(Factor::Lu(f)) => f.solve(&rhs),
                None => rhs,
            }
        };
        let free: Vec<usize> = (0..m).collect();
        let b_l = gather(&self.coupling, &lin, &free);
        let b_h = gather(&self.coupling, &hz, &free);
        let x = solve_l(gather(&self.compliance, &lin, &hz));
        let yb = solve_l(b_l.clone());
        if !(x.col_iter().chain(yb.col_iter())).all(|c| c.iter().all(|v| v.is_finite())) {
            return Err(singular(0, f64::NAN));
        }
        // The Schur blocks that do not depend on the iterate.
        let c_hl = gather(&self.compliance, &hz, &lin);
        let s_hh = gather(&self.compliance, &hz, &hz) - &c_hl * &x;
        let s_ht = &b_h - &c_hl * &yb;
        let s_th = b_h.transpose() - b_l.transpose() * &x;
        let s_tt = -(b_l.transpose() * &yb);
        let mut last = f64::NAN;
        for it in 0..100 {
            let f = self.active_forces(active, y);
            let s = self.gaps(&f, t, y, active);
            let mut norm: f64 = 0.0;
            for &i in &idx {
                norm = norm.max(s[i].abs() / scale);
            }
            let force_scale = f
                .iter()
                .fold(0.0f64, |a, b| a.max(b.abs()))
                .max(self.load_scale());
            let mut r_t = vec![0.0; m];
            for k in 0..m {
                let mut e = -self.load[k];
                for &i in &idx {
                    e += self.coupling[(i, k)] * f[i];
                }
                r_t[k] = -e;
                if !undetermined[k] {
                    norm = norm.max(e.abs() / force_scale);
                }
            }
            if norm < tol {
                return Ok((it, f, s));
            }
            last = norm;
            let z = solve_l(Mat::from_fn(nl, 1, |a, _| -s[lin[a]]));
            let slope: Vec<f64> = hz.iter().map(|&i| self.laws[i].force(y[i]).1).collect();
            let cz_h = &c_hl * &z;
            let btz = b_l.transpose() * &z;
            let mut jac = Mat::<f64>::zeros(nh + m, nh + m);
            let mut rhs = Mat::<f64>::zeros(nh + m, 1);
            for a in 0..nh {
                for b in 0..nh {
                    jac[(a, b)] = s_hh[(a, b)] * slope[b];
                }
                jac[(a, a)] += self.laws[hz[a]].approach(y[hz[a]]).1;
                for k in 0..m {
                    jac[(a, nh + k)] = s_ht[(a, k)];
                }
                rhs[(a, 0)] = -s[hz[a]] - cz_h[(a, 0)];
            }
            for k in 0..m {
                for b in 0..nh {
                    jac[(nh + k, b)] = s_th[(k, b)] * slope[b];
                }
                for l in 0..m {
                    jac[(nh + k, nh + l)] = s_tt[(k, l)];
                }
                rhs[(nh + k, 0)] = r_t[k] - btz[(k, 0)];
            }
            for (k, &u) in undetermined.iter().enumerate() {
                if u {
                    // Held at its value: its balance is a combination of the others'.
                    for c in 0..nh + m {
                        jac[(nh + k, c)] = 0.0;
                        jac[(c, nh + k)] = 0.0;
                    }
                    jac[(nh + k, nh + k)] = 1.0;
                    rhs[(nh + k, 0)] = 0.0;
                }
            }
            let d = if nh + m > 0 {
                jac.partial_piv_lu().solve(&rhs)
            } else {
                rhs
            };
            if !(0..nh + m).all(|r| d[(r, 0)].is_finite()) {
                return Err(singular(it, norm));
            }
            for (a, &i) in hz.iter().enumerate() {
                y[i] += d[(a, 0)];
            }
            for k in 0..m {
                t[k] += d[(nh + k, 0)];
            }
            // Δy_L = z − X D_H Δy_H − Y Δt.
            for (a, &i) in lin.iter().enumerate() {
                let mut dy = z[(a, 0)];
                for b in 0..nh {
                    dy -= x[(a, b)] * slope[b] * d[(b, 0)];
                }
                for k in 0..m {
                    dy -= yb[(a, k)] * d[(nh + k, 0)];
                }
                if !dy.is_finite() {
                    return Err(singular(it, norm));
                }
                y[i] += dy;
            }
        }
        Err(Error::NoConvergence {
            method: "Newton (active nodes)".into(),
            iterations: 100,
            residual: last,
            changes: 0,
        })
    }

    /// The free unknowns that the active nodes `idx` leave undetermined: those whose
    /// coupling column over the active nodes is (to 10⁻⁹) a combination of the columns
    /// before it (Gram–Schmidt). A ring whose active bore nodes all lie in one row, or
    /// on one diameter, cannot fix its tilt about that diameter; the tilt is then held at
    /// its value and its moment balance holds with the others'.
    fn undetermined_free(&self, idx: &[usize]) -> Vec<bool> {
        let m = self.coupling.ncols();
        let mut basis: Vec<Vec<f64>> = Vec::new();
        (0..m)
            .map(|k| {
                let mut v: Vec<f64> = idx.iter().map(|&i| self.coupling[(i, k)]).collect();
                let norm0 = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                for b in &basis {
                    let d: f64 = v.iter().zip(b).map(|(x, y)| x * y).sum();
                    for (x, y) in v.iter_mut().zip(b) {
                        *x -= d * y;
                    }
                }
                let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                if norm0 == 0.0 || norm <= 1e-9 * norm0 {
                    // No active node sees it (the caller's `couple_free_unknowns`
                    // prevents that for a lone unknown) or it repeats the others.
                    norm0 > 0.0
                } else {
                    basis.push(v.iter().map(|x| x / norm).collect());
                    false
                }
            })
            .collect()
    }

    /// Keeps every free unknown determined: a free unknown that no active node is
    /// coupled to (the windup when no tooth node is active, say) would make the Newton
    /// system singular, so the coupled node with the smallest gap in `gaps` is made
    /// active. If it is not loaded at the solution it leaves the set again with zero
    /// force and zero gap, which fixes the free unknown at first contact (where it is
    /// otherwise arbitrary, e.g. the windup of an unloaded drive without tooth contact).
    fn couple_free_unknowns(&self, active: &mut [bool], gaps: &[f64]) {
        for k in 0..self.coupling.ncols() {
            let coupled = |i: &usize| self.coupling[(*i, k)] != 0.0;
            if (0..self.len()).filter(coupled).any(|i| active[i]) {
                continue;
            }
            if let Some(i) = (0..self.len())
                .filter(coupled)
                .min_by(|&a, &b| gaps[a].total_cmp(&gaps[b]))
            {
                active[i] = true;
            }
        }
    }

    fn gap_scale(&self) -> f64 {
        let g = self.gap0.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        if g > 0.0 {
            g
        } else {
            1e-6
        }
    }

    fn load_scale(&self) -> f64 {
        let l = self.load.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        if l > 0.0 {
            l
        } else {
            1.0
        }
    }

    /// Strain energy of a force state: ½ fᵀ C f plus each node's own contact energy
    /// (Hertz: 2/5 f δ; layer: ½ f²/k; rigid: 0). The terms of the nodes without force
    /// are exact zeros and are left out of the sum (most nodes carry none): for a
    /// finite C the same bits as the full double sum.
    pub fn strain_energy(&self, forces: &[f64]) -> f64 {
        let n = self.len().min(forces.len());
        let loaded: Vec<usize> = (0..n).filter(|&j| forces[j] != 0.0).collect();
        let mut e = 0.0;
        for i in 0..n {
            if forces[i] != 0.0 {
                for &j in &loaded {
                    e += 0.5 * forces[i] * self.compliance[(i, j)] * forces[j];
                }
            }
            e += match self.laws[i] {
                Law::Rigid => 0.0,
                Law::Linear { stiffness } => 0.5 * forces[i] * forces[i] / stiffness,
                Law::Hertz { k } => 0.4 * forces[i] * (forces[i].max(0.0) / k).powf(2.0 / 3.0),
            };
        }
        e
    }

    /// The part of the complementary energy that the geometry sets, at frozen forces f
    /// and free unknowns t: ½ fᵀ C f + fᵀ (g0 + B t), J (the contact laws' own terms do
    /// not depend on where the nodes are). Its change with a node's position at frozen
    /// forces is the generalised force that holds the node there.
    pub fn placement_energy(&self, forces: &[f64], free: &[f64]) -> f64 {
        let n = self.len().min(forces.len());
        let m = self.coupling.ncols().min(free.len());
        (0..n)
            .map(|i| {
                let cf: f64 = (0..n).map(|j| self.compliance[(i, j)] * forces[j]).sum();
                let bt: f64 = (0..m).map(|k| self.coupling[(i, k)] * free[k]).sum();
                forces[i] * (0.5 * cf + self.gap0[i] + bt)
            })
            .sum()
    }

    /// Solves the problem.
    pub fn solve(&self, options: &Options) -> Result<Solution> {
        self.solve_from(options, None)
    }

    /// Solves the problem starting from a previous solution's contact state and forces
    /// (for load sweeps and outer iterations).
    pub fn solve_from(&self, options: &Options, start: Option<&Solution>) -> Result<Solution> {
        self.check()?;
        let n = self.len();
        let m = self.coupling.ncols();
        let mut y = vec![0.0; n];
        let mut t = vec![0.0; m];
        let mut active = match (start, options.method) {
            (Some(s), _) if s.forces.len() == n && s.free.len() == m => {
                for ((yi, law), &f) in y.iter_mut().zip(&self.laws).zip(&s.forces) {
                    *yi = law.unknown_for(f);
                }
                t.copy_from_slice(&s.free);
                s.forces.iter().map(|&f| f > 0.0).collect()
            }
            (_, Method::RestoringForces) => vec![true; n],
            (_, Method::ActiveSet) => self.gap0.iter().map(|&g| g < 0.0).collect::<Vec<bool>>(),
        };
        if !active.iter().any(|&a| a) && m > 0 {
            // Equilibrium needs some force: start from the most closed node.
            if let Some(i) = (0..n).min_by(|&a, &b| self.gap0[a].total_cmp(&self.gap0[b])) {
                active[i] = true;
            }
        }
        self.couple_free_unknowns(&mut active, &self.gap0);
        for i in 0..n {
            if active[i] && y[i] == 0.0 {
                if let Law::Hertz { .. } = self.laws[i] {
                    y[i] = (-self.gap0[i]).max(self.gap_scale() * 1e-3);
                }
            }
        }
        let scale = self.gap_scale();
        let mut newton = 0;
        let mut seen: Vec<Vec<bool>> = Vec::new();
        for it in 1..=options.max_iterations {
            let (iterations, f, s) =
                self.solve_active(&active, &mut y, &mut t, options.tolerance)?;
            newton += iterations;
            let fscale = f.iter().fold(0.0f64, |a, b| a.max(b.abs())).max(1e-300);
            let tension: Vec<usize> = (0..n)
                .filter(|&i| active[i] && f[i] < -options.tolerance * fscale)
                .collect();
            let overlap: Vec<usize> = (0..n)
                .filter(|&i| !active[i] && s[i] < -options.tolerance * scale)
                .collect();
            let residual = tension
                .iter()
                .map(|&i| -f[i] / fscale)
                .chain(overlap.iter().map(|&i| -s[i] / scale))
                .fold(0.0f64, f64::max);
            if tension.is_empty() && overlap.is_empty() {
                let forces: Vec<f64> = f.iter().map(|&x| x.max(0.0)).collect();
                let gaps = self.gaps(&forces, &t, &y, &active);
                return Ok(Solution {
                    forces,
                    gaps,
                    free: t,
                    iterations: it,
                    newton_iterations: newton,
                    residual,
                    method: options.method,
                });
            }
            let previous = active.clone();
            match options.method {
                Method::ActiveSet => {
                    for &i in &tension {
                        active[i] = false;
                    }
                    for &i in &overlap {
                        active[i] = true;
                    }
                    if seen.contains(&active) {
                        // A cycle: fall back to one change at a time, the worst first.
                        active = previous.clone();
                        let worst = tension
                            .iter()
                            .map(|&i| (i, -f[i] / fscale))
                            .chain(overlap.iter().map(|&i| (i, -s[i] / scale)))
                            .max_by(|a, b| a.1.total_cmp(&b.1));
                        if let Some((i, _)) = worst {
                            active[i] = !active[i];
                        }
                    }
                }
                Method::RestoringForces => {
                    if !tension.is_empty() {
                        for &i in &tension {
                            active[i] = false;
                        }
                    } else if let Some(&i) = overlap
                        .iter()
                        .max_by(|&&a, &&b| (-s[a]).total_cmp(&(-s[b])))
                    {
                        active[i] = true;
                    }
                }
            }
            self.couple_free_unknowns(&mut active, &s);
            seen.push(previous.clone());
            for i in 0..n {
                if !active[i] {
                    y[i] = 0.0;
                } else if y[i] <= 0.0 {
                    y[i] = match self.laws[i] {
                        Law::Hertz { .. } => (-s[i]).max(scale * 1e-6),
                        _ => 0.0,
                    };
                }
            }
            if it == options.max_iterations {
                let changes = (0..n).filter(|&i| active[i] != previous[i]).count();
                return Err(Error::NoConvergence {
                    method: options.method.name().into(),
                    iterations: it,
                    residual,
                    changes,
                });
            }
        }
        Err(Error::NoConvergence {
            method: options.method.name().into(),
            iterations: options.max_iterations,
            residual: f64::NAN,
            changes: 0,
        })
    }
}

#[cfg(test)]
mod tests;
