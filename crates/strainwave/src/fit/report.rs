//! The result of a fit, and the fitted drive as a complete drive file.

use std::collections::BTreeMap;

use nalgebra::DMatrix;

use super::keys::FreeKey;
use super::points::{Points, Quantity};
use crate::drive::{schema, DriveSpec};

/// A bound within this fraction of the range from the fitted value is *active*.
pub const ACTIVE_BOUND: f64 = 1e-6;

/// One fitted key.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FittedKey {
    /// Dotted key.
    pub key: String,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
    /// Where the search started (the drive's value, or the middle of the range).
    pub start: f64,
    /// The fitted value.
    pub value: f64,
    /// `lower` or `upper` if the value is within [`ACTIVE_BOUND`] of the range from
    /// that bound.
    pub active_bound: Option<&'static str>,
    /// Linearised standard error (see [`super::problem`]), when defined.
    pub standard_error: Option<f64>,
}

impl FittedKey {
    /// The entry of `key` fitted to `value` from `start`.
    pub fn new(key: &FreeKey, start: f64, value: f64, standard_error: Option<f64>) -> Self {
        let tol = ACTIVE_BOUND * (key.hi - key.lo);
        let active_bound = if value - key.lo <= tol {
            Some("lower")
        } else if key.hi - value <= tol {
            Some("upper")
        } else {
            None
        };
        FittedKey {
            key: key.key.clone(),
            lo: key.lo,
            hi: key.hi,
            start,
            value,
            active_bound,
            standard_error,
        }
    }
}

/// One measured value against the fitted model.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PointResult {
    /// Line of the points file.
    pub line: usize,
    /// Output torque, N·m.
    pub output_torque_nm: f64,
    /// What was measured.
    pub quantity: Quantity,
    /// The measured value y.
    pub measured: f64,
    /// The fitted model's value m.
    pub model: f64,
    /// m − y (unweighted; the cost weighs its square by `weight`).
    pub residual: f64,
    /// The weight w.
    pub weight: f64,
    /// ∂m/∂x_k at the fitted values, one per free key in the order given.
    pub sensitivities: Vec<f64>,
}

/// The result of [`super::fit`].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FitReport {
    /// Dotted key → fitted value.
    pub fitted: BTreeMap<String, f64>,
    /// The fitted keys in the order given, with bounds, start and standard error.
    pub keys: Vec<FittedKey>,
    /// Every measured value, in file order.
    pub points: Vec<PointResult>,
    /// C = ½ Σ w (m − y)² at the fitted values.
    pub cost: f64,
    /// Model evaluations done (each: every distinct torque).
    pub evaluations: usize,
    /// Iterations (Jacobians) of the minimiser.
    pub iterations: usize,
    /// Trial points that were invalid drives or did not solve.
    pub failed_evaluations: usize,
    /// Force analyses solved (one per torque of every evaluation that solved them).
    pub force_solves: usize,
    /// Whether the evaluations reused one force analysis: no free key enters it.
    pub forces_reused: bool,
    /// Whether the minimiser met a convergence test.
    pub converged: bool,
    /// Why it stopped.
    pub termination: String,
    /// The drive with the fitted values.
    #[serde(skip)]
    pub drive: DriveSpec,
}

/// σ_k = √(s² [(JᵀJ)⁻¹]_kk), s² = 2C/(N − K), J_ik = √w_i S_ik; `None` with no more
/// values (of positive weight) than keys or a singular JᵀJ.
pub fn standard_errors(points: &Points, sens: &DMatrix<f64>, cost: f64) -> Option<Vec<f64>> {
    let n = points
        .measurements
        .iter()
        .filter(|m| m.weight > 0.0)
        .count();
    let k = sens.ncols();
    if n <= k {
        return None;
    }
    let mut j = sens.clone();
    for (i, m) in points.measurements.iter().enumerate() {
        let w = m.weight.sqrt();
        for c in 0..k {
            j[(i, c)] *= w;
        }
    }
    let inv = (j.transpose() * &j).try_inverse()?;
    let s2 = 2.0 * cost / (n - k) as f64;
    let out: Vec<f64> = (0..k).map(|c| (s2 * inv[(c, c)]).max(0.0).sqrt()).collect();
    out.iter().all(|v| v.is_finite()).then_some(out)
}

impl FitReport {
    /// The fitted drive as a complete, commented drive file (as `strainwave preset`
    /// prints one): a fitted key's comment gives its range and start, every other
    /// key's comment is `origin(key)`.
    pub fn drive_file(&self, header: &str, origin: &dyn Fn(&str) -> String) -> String {
        let origin = |key: &str| -> String {
            match self.keys.iter().find(|k| k.key == key) {
                Some(k) => format!("fitted within [{}, {}] from {}", k.lo, k.hi, k.start),
                None => origin(key),
            }
        };
        schema::commented_toml(header, &self.drive.to_table(), &origin)
    }
}
