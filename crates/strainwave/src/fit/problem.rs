//! The bounded least-squares problem and its solution.
//!
//! **Model.** For free-key values x (K keys) the drive is the given one with the keys
//! set ([`super::keys::drive_at`]); one *model evaluation* builds its
//! [`LoadedModel`] once and computes the period-mean efficiency at every distinct
//! torque of the points, in ascending order, each torque warm-started from the
//! previous one (the loading path, as in [`crate::study`]; the first starts cold, so a
//! model value depends on x alone). When no free key enters the force analysis
//! (measured by the `reuse` module), the first evaluation's force analysis serves all
//! the others, which are the loss formulas alone.
//!
//! **Cost.** Each measured value i (torque T_i, quantity q_i, weight w_i) has the
//! residual r_i = √w_i (m_i(x) − y_i), m_i the model's η_H, η_mesh or η_H·η_mesh at
//! T_i; the cost is C(x) = ½ Σ_i r_i², minimised over lo_k ≤ x_k ≤ hi_k.
//!
//! **Bounds.** The minimiser works on unbounded u with the smooth transform
//! x_k = lo_k + (hi_k − lo_k)(1 + sin(u_k − π))/2, so every trial point lies within
//! the bounds; the start is u_k = π + asin(2(x_k − lo_k)/(hi_k − lo_k) − 1). u is
//! centred on π, not 0: the minimiser's first trust region is a multiple of the scaled
//! ‖u‖, so a start in the middle of its range at u ≈ 0 (rounded to 10⁻¹⁶) would take
//! steps of 10⁻¹⁴ and stop at once on the cost test. At a bound
//! dx/du = 0: a fit that ends there reports the bound as active.
//!
//! **Minimiser.** MINPACK's Levenberg–Marquardt (`lmder`, trust region with scaled
//! diagonal) from the `levenberg-marquardt` crate (rust-cv; nalgebra vectors). It
//! was chosen over `argmin`, which has no Levenberg–Marquardt and needs a math
//! backend as well; neither has bound constraints, hence the transform. Its stopping
//! tests are `ftol` = 1e-10 (relative reduction of C), `xtol` = 1e-8 (relative
//! step in u) and `gtol` = 1e-12 (cosine of r with the columns of J); the model is
//! smooth to about 1e-7 in η only (noise-free fits stall at C ≈ 1e-14), so tighter
//! tests only spend evaluations. [`Options::max_evaluations`] bounds the search.
//!
//! **Jacobian.** Forward differences in x: J_ik = (r_i(x + h_k e_k) − r_i(x))/h_k
//! with h_k = δ·max(|x_k|, 10⁻³(hi_k − lo_k)), δ = 10⁻⁴ by default (large, for
//! the model's roughness near 1e-7), taken towards the inside when x_k + h_k would
//! pass hi_k: one model evaluation per key per iteration. The minimiser gets
//! ∂r/∂u = J·diag(dx_k/du_k).
//!
//! **Sensitivities.** S_ik = ∂m_i/∂x_k at the solution, from the same differences
//! (unweighted). With more values than keys and a non-singular JᵀJ, the standard
//! errors are σ_k = √(s² [(JᵀJ)⁻¹]_kk) with s² = 2C/(N − K) (N the number of values
//! with w > 0): the usual linearised estimate, meaningful for noise that is
//! independent with variance ∝ 1/w.
//!
//! A trial point whose drive is invalid (two coupled keys) or does not solve counts
//! as a failed step: its residuals are 10³√w_i, far above those of any valid point,
//! and the minimiser shrinks its step. The start and the difference points must
//! solve: their failure ends the fit with the error.

use std::cell::RefCell;

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt, TerminationReason};
use nalgebra::storage::Owned;
use nalgebra::{DMatrix, DVector, Dyn};

use super::keys::{drive_at, FreeKey};
use super::points::Points;
use super::reuse::{self, Forces};
use crate::analysis::loaded::LoadedModel;
use crate::drive::DriveSpec;
use crate::error::{Error, Result};

/// Options of a fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Largest number of model evaluations for the search (the difference quotients
    /// count; the final sensitivities may take K more).
    pub max_evaluations: usize,
    /// δ, the relative step of the difference quotients.
    pub relative_step: f64,
    /// Solve the force analysis once when no free key enters it (the `reuse` module);
    /// `false` solves it at every evaluation (the same values, for checks).
    pub reuse_forces: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            max_evaluations: 200,
            relative_step: 1e-4,
            reuse_forces: true,
        }
    }
}

/// Progress after a model evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Model evaluations done.
    pub evaluations: usize,
    /// Jacobians done (iterations).
    pub iterations: usize,
    /// Smallest cost seen.
    pub best_cost: f64,
    /// Force analyses solved (one per torque of an evaluation that solves them).
    pub force_solves: usize,
    /// Whether the evaluations reuse one force analysis (no free key enters it).
    pub forces_reused: bool,
}

/// The model at one x: (η_H, η_mesh) at each distinct torque, ascending.
type Values = Vec<(f64, f64)>;

/// Evaluates the model at the distinct `torques` (ascending) for the drive `d`.
pub fn model_values(d: &DriveSpec, torques: &[f64]) -> Result<Values> {
    Ok(Forces::solve(&LoadedModel::new(d)?, torques)?.values(d))
}

/// What the search keeps between the minimiser's calls.
struct State<'a, P> {
    evaluations: usize,
    iterations: usize,
    failed: usize,
    best: (f64, Vec<f64>),
    /// Every evaluated x and its values (`None`: invalid or unsolved there).
    cache: Vec<(Vec<f64>, Option<Values>)>,
    /// The first error of a point that had to solve.
    error: Option<Error>,
    /// The evaluation limit was reached.
    exhausted: bool,
    /// Force analyses solved.
    force_solves: usize,
    /// Whether reuse has been decided (at the first evaluation that solves).
    reuse_decided: bool,
    /// The force analysis every evaluation reuses, when no free key enters it.
    forces: Option<Forces>,
    progress: &'a mut P,
}

/// The least-squares problem on u.
pub(super) struct Problem<'a, P> {
    drive: &'a DriveSpec,
    keys: &'a [FreeKey],
    points: &'a Points,
    torques: Vec<f64>,
    options: Options,
    u: DVector<f64>,
    state: RefCell<State<'a, P>>,
}

/// x from u.
pub(super) fn to_x(keys: &[FreeKey], u: &[f64]) -> Vec<f64> {
    keys.iter()
        .zip(u)
        .map(|(k, u)| (k.lo + (k.hi - k.lo) * (1.0 + (u - U_CENTRE).sin()) / 2.0).clamp(k.lo, k.hi))
        .collect()
}

/// A Jacobian in x (one column per key) made one in u: column k times
/// dx_k/du_k = (hi_k − lo_k) cos(u_k − π) / 2.
pub(super) fn to_u_jacobian(j: &mut DMatrix<f64>, keys: &[FreeKey], u: &[f64]) {
    for (k, (key, u)) in keys.iter().zip(u).enumerate() {
        let dxdu = (key.hi - key.lo) * (u - U_CENTRE).cos() / 2.0;
        for i in 0..j.nrows() {
            j[(i, k)] *= dxdu;
        }
    }
}

/// The u of the middle of every range (see the module documentation).
const U_CENTRE: f64 = std::f64::consts::PI;

/// Largest |u − π| of a start: the transform has no slope at a bound (dx/du = 0), so a
/// start on a bound (a preset's calibrated friction at 0.02 with the range 0.02–0.1)
/// would never leave it; it is moved inside by (1 − cos 0.05)/2 ≈ 0.06 % of the range,
/// where the slope is 5 % of its largest.
const U_START_MAX: f64 = std::f64::consts::FRAC_PI_2 - 0.05;

/// u of a start x (x within the bounds), at most [`U_START_MAX`] from the middle π.
pub(super) fn to_u(keys: &[FreeKey], x: &[f64]) -> Vec<f64> {
    keys.iter()
        .zip(x)
        .map(|(k, x)| {
            (2.0 * (x - k.lo) / (k.hi - k.lo) - 1.0)
                .clamp(-1.0, 1.0)
                .asin()
                .clamp(-U_START_MAX, U_START_MAX)
                + U_CENTRE
        })
        .collect()
}

impl<'a, P: FnMut(Progress)> Problem<'a, P> {
    pub(super) fn new(
        drive: &'a DriveSpec,
        keys: &'a [FreeKey],
        points: &'a Points,
        x0: &[f64],
        options: Options,
        progress: &'a mut P,
    ) -> Self {
        Problem {
            drive,
            keys,
            points,
            torques: points.torques(),
            options,
            u: DVector::from_vec(to_u(keys, x0)),
            state: RefCell::new(State {
                evaluations: 0,
                iterations: 0,
                failed: 0,
                best: (f64::INFINITY, x0.to_vec()),
                cache: Vec::new(),
                error: None,
                exhausted: false,
                force_solves: 0,
                reuse_decided: false,
                forces: None,
                progress,
            }),
        }
    }

    /// The model's value of each measurement from the values at the torques.
    pub(super) fn model_of(&self, v: &Values) -> Vec<f64> {
        self.points
            .measurements
            .iter()
            .map(|m| {
                let j = self
                    .torques
                    .iter()
                    .position(|t| *t == m.torque)
                    .unwrap_or(0);
                m.quantity.of(v[j].0, v[j].1)
            })
            .collect()
    }

    /// ½ Σ w (m − y)².
    pub(super) fn cost_of(&self, model: &[f64]) -> f64 {
        0.5 * self
            .points
            .measurements
            .iter()
            .zip(model)
            .map(|(m, y)| m.weight * (y - m.value).powi(2))
            .sum::<f64>()
    }

    /// The model at x, evaluated once per x; `None` if the drive there is invalid or
    /// does not solve (the error is kept if `must` is set), or the limit is reached.
    pub(super) fn values(&self, x: &[f64], must: bool) -> Option<Values> {
        let mut st = self.state.borrow_mut();
        if let Some((_, v)) = st.cache.iter().find(|(cx, _)| cx == x) {
            return v.clone();
        }
        if st.evaluations >= self.options.max_evaluations && !must {
            st.exhausted = true;
            return None;
        }
        st.evaluations += 1;
        let got = self.evaluate(&mut st, x);
        let v = match got {
            Ok(v) => Some(v),
            Err(e) => {
                st.failed += 1;
                if must && st.error.is_none() {
                    let at: Vec<String> = self
                        .keys
                        .iter()
                        .zip(x)
                        .map(|(k, v)| format!("{} = {v}", k.key))
                        .collect();
                    st.error = Some(Error::FreeKey {
                        key: self
                            .keys
                            .iter()
                            .map(|k| k.key.as_str())
                            .collect::<Vec<_>>()
                            .join(", "),
                        reason: format!("the model fails at {}: {e}", at.join(", ")),
                    });
                }
                None
            }
        };
        drop(st);
        if let Some(v) = &v {
            let cost = self.cost_of(&self.model_of(v));
            let mut st = self.state.borrow_mut();
            if cost < st.best.0 {
                st.best = (cost, x.to_vec());
            }
        }
        let mut st = self.state.borrow_mut();
        st.cache.push((x.to_vec(), v.clone()));
        let p = Progress {
            evaluations: st.evaluations,
            iterations: st.iterations,
            best_cost: st.best.0,
            force_solves: st.force_solves,
            forces_reused: st.forces.is_some(),
        };
        (st.progress)(p);
        v
    }

    /// The model's values at x: the loss formulas on the reused force analysis, or a
    /// new force analysis (the first one that solves decides the reuse).
    fn evaluate(&self, st: &mut State<'a, P>, x: &[f64]) -> Result<Values> {
        let d = drive_at(self.drive, self.keys, x)?;
        if let Some(forces) = &st.forces {
            return Ok(forces.values(&d));
        }
        let forces = Forces::solve(&LoadedModel::new(&d)?, &self.torques)?;
        st.force_solves += self.torques.len();
        let values = forces.values(&d);
        if !st.reuse_decided && self.options.reuse_forces {
            st.reuse_decided = true;
            if !reuse::any_key_enters_forces(self.drive, self.keys, x, &forces) {
                st.forces = Some(forces);
            }
        }
        Ok(values)
    }

    /// The weighted residuals at x.
    fn residuals_at(&self, values: Option<&Values>) -> DVector<f64> {
        let ms = &self.points.measurements;
        match values {
            Some(v) => {
                let model = self.model_of(v);
                DVector::from_iterator(
                    ms.len(),
                    ms.iter()
                        .zip(&model)
                        .map(|(m, y)| m.weight.sqrt() * (y - m.value)),
                )
            }
            None => DVector::from_iterator(ms.len(), ms.iter().map(|m| 1e3 * m.weight.sqrt())),
        }
    }

    /// ∂m_i/∂x_k at x by forward differences (see the module documentation), or
    /// `None` if a point fails.
    pub(super) fn sensitivities(&self, x: &[f64]) -> Option<DMatrix<f64>> {
        let base = self.model_of(&self.values(x, true)?);
        let mut s = DMatrix::zeros(base.len(), self.keys.len());
        for (k, key) in self.keys.iter().enumerate() {
            let width = key.hi - key.lo;
            let mut h = self.options.relative_step * x[k].abs().max(1e-3 * width);
            if x[k] + h > key.hi {
                h = -h;
            }
            let mut xh = x.to_vec();
            xh[k] += h;
            let h = xh[k] - x[k];
            let m = self.model_of(&self.values(&xh, true)?);
            for i in 0..base.len() {
                // + 0.0: no −0 from a step taken inwards.
                s[(i, k)] = (m[i] - base[i]) / h + 0.0;
            }
        }
        Some(s)
    }

    pub(super) fn error(&self) -> Option<Error> {
        self.state.borrow().error.clone()
    }

    pub(super) fn counts(&self) -> (usize, usize, usize, bool) {
        let st = self.state.borrow();
        (st.evaluations, st.iterations, st.failed, st.exhausted)
    }

    /// (force analyses solved, whether the evaluations reuse one).
    pub(super) fn force_counts(&self) -> (usize, bool) {
        let st = self.state.borrow();
        (st.force_solves, st.forces.is_some())
    }

    pub(super) fn best(&self) -> (f64, Vec<f64>) {
        self.state.borrow().best.clone()
    }

    /// The current x.
    pub(super) fn x(&self) -> Vec<f64> {
        to_x(self.keys, self.u.as_slice())
    }
}

impl<P: FnMut(Progress)> LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_, P> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, u: &DVector<f64>) {
        self.u.copy_from(u);
    }

    fn params(&self) -> DVector<f64> {
        self.u.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        let x = self.x();
        let first = self.state.borrow().cache.is_empty();
        let v = self.values(&x, first);
        if v.is_none() && (first || self.state.borrow().exhausted) {
            return None;
        }
        Some(self.residuals_at(v.as_ref()))
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        {
            let mut st = self.state.borrow_mut();
            if st.evaluations + self.keys.len() > self.options.max_evaluations {
                st.exhausted = true;
                return None;
            }
            st.iterations += 1;
        }
        let x = self.x();
        let s = self.sensitivities(&x)?;
        let mut j = s;
        for (i, m) in self.points.measurements.iter().enumerate() {
            let w = m.weight.sqrt();
            for k in 0..self.keys.len() {
                j[(i, k)] *= w;
            }
        }
        to_u_jacobian(&mut j, self.keys, self.u.as_slice());
        Some(j)
    }
}

/// The minimiser with the stopping tests of the module documentation.
pub(super) fn minimiser() -> LevenbergMarquardt<f64> {
    LevenbergMarquardt::new()
        .with_ftol(1e-10)
        .with_xtol(1e-8)
        .with_gtol(1e-12)
        // The evaluation limit is ours (it counts the differences too).
        .with_patience(100_000)
}

/// A readable name of the minimiser's stop.
pub(super) fn termination(t: &TerminationReason, exhausted: bool) -> (String, bool) {
    if exhausted {
        return ("stopped at the evaluation limit".into(), false);
    }
    let s = match t {
        TerminationReason::ResidualsZero => "the residuals are zero",
        TerminationReason::Orthogonal => "converged: the gradient vanishes (gtol)",
        TerminationReason::Converged { ftol: true, .. } => {
            "converged: the cost stopped decreasing (ftol)"
        }
        TerminationReason::Converged { .. } => "converged: the step became negligible (xtol)",
        TerminationReason::NoImprovementPossible(what) => {
            return (
                format!("no further improvement possible ({what} at machine precision)"),
                true,
            )
        }
        TerminationReason::LostPatience => "stopped at the minimiser's step limit",
        TerminationReason::Numerical(what) => {
            return (format!("stopped: {what} is not finite"), false)
        }
        TerminationReason::User(what) => return (format!("stopped: the {what} failed"), false),
        other => return (format!("stopped: {other:?}"), false),
    };
    (s.to_string(), t.was_successful())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_start_on_a_bound_is_moved_inside_where_the_transform_has_slope() {
        let keys = [FreeKey::parse("mesh.friction_coefficient=0.02:0.1").unwrap()];
        for (x, inside) in [(0.02, 1.0), (0.1, -1.0)] {
            let u = to_u(&keys, &[x]);
            assert!(((u[0] - U_CENTRE).abs() - U_START_MAX).abs() < 1e-15);
            let moved = to_x(&keys, &u)[0];
            // Inside, by about 0.06 % of the range, with slope there.
            assert!(
                inside * (moved - x) > 0.0 && (moved - x).abs() < 1e-4,
                "{moved}"
            );
            assert!((u[0] - U_CENTRE).cos() > 0.04);
        }
        // An interior start is kept.
        let u = to_u(&keys, &[0.07]);
        assert!((to_x(&keys, &u)[0] - 0.07).abs() < 1e-15);
    }
}
