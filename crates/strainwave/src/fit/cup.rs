//! The cup calibration (docs/calibration.md): the flexspline's length L and ball-plane
//! position z_b, which the paper does not give, fitted by least squares to the
//! interferences it does give.
//!
//! **Data.** The paper states the interference on the major axis of drive 1
//! (w₀/m = 0.9) as 0.213 mm at X_b = 3.95 and 0.191 mm at X_b = 3.99, and says that
//! the three ratio drives of figure 6 (w₀/m = 1.1, X_b = 4.51, 4.365, 4.15) have
//! "about the same" interference; that is read as the 0.191 mm of the tested drive
//! (the interference figures 5, 7 and 8 hold). The interference depends on the cup
//! through its coning: the front face is pushed in deeper than the ball plane by about
//! w₀ (L − 0)/(L − z_b), so L and z_b act on it together, and the fit is told apart
//! only by how the five drives differ.
//!
//! **Cost.** r_j = i_j(L, z_b) − i*_j (mm), C = ½ Σ r_j², over
//! 0.3 d ≤ L ≤ 1.2 d (d the flexspline's bore diameter) and, with the ball plane
//! within the face and the bearing's outer ring within the cup, B/2 ≤ z_b ≤ b (B the
//! bearing width, b the face width). The bounds enter by the sine transform of [`super::problem`]; the
//! minimiser is the same MINPACK Levenberg–Marquardt, with forward differences (step
//! 10⁻⁴ mm).
//!
//! **Output.** The fitted values, which bounds are active, each drive's residual, and
//! the standard errors from (JᵀJ)⁻¹ with s² = 2C/(5 − 2) over the keys not at a bound
//! (with both free, their correlation: near ±1 says the data fix a combination of L
//! and z_b, the coning, rather than either).

use std::cell::RefCell;

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::storage::Owned;
use nalgebra::{DMatrix, DVector, Dyn};

use super::keys::FreeKey;
use super::problem::{to_u, to_u_jacobian, to_x};
use crate::analysis::unloaded::interference;
use crate::error::{Error, Result};
use crate::geometry::DriveGeometry;
use crate::presets;

/// One interference the paper gives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Target {
    /// Built-in drive.
    pub preset: &'static str,
    /// Its circular-spline shift X_b.
    pub shift_circular: f64,
    /// The interference, mm.
    pub interference_mm: f64,
    /// Where the paper gives it.
    pub source: &'static str,
}

/// The paper's interferences (see the module documentation).
pub const TARGETS: [Target; 5] = [
    Target {
        preset: "paper-1",
        shift_circular: 3.95,
        interference_mm: 0.213,
        source: "drive 1, the text under figure 2",
    },
    Target {
        preset: "paper-1",
        shift_circular: 3.99,
        interference_mm: 0.191,
        source: "drive 1 as matched to experiment, the text under figure 2",
    },
    Target {
        preset: "ratio-69",
        shift_circular: 4.51,
        interference_mm: 0.191,
        source: "figure 6, \"about the same\" interference",
    },
    Target {
        preset: "ratio-99",
        shift_circular: 4.365,
        interference_mm: 0.191,
        source: "figure 6, \"about the same\" interference",
    },
    Target {
        preset: "ratio-129",
        shift_circular: 4.15,
        interference_mm: 0.191,
        source: "figure 6, \"about the same\" interference",
    },
];

/// The fitted keys.
pub const KEYS: [&str; 2] = ["flexspline.length_mm", "flexspline.bearing_position_mm"];

/// One drive's interference at the fit.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Residual {
    /// Built-in drive and shift, e.g. `paper-1 X_b=3.95`.
    pub drive: String,
    /// The paper's interference, mm.
    pub target_mm: f64,
    /// The model's, mm.
    pub model_mm: f64,
    /// model − target, mm.
    pub residual_mm: f64,
}

/// The result of the cup fit.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CupFit {
    /// Which of (L, z_b) were fitted (the others held at the start).
    pub free: [bool; 2],
    /// L, mm.
    pub length_mm: f64,
    /// z_b, mm.
    pub bearing_position_mm: f64,
    /// The bounds used: (L, z_b), each (lo, hi), mm.
    pub bounds_mm: [(f64, f64); 2],
    /// Each target's residual.
    pub residuals: Vec<Residual>,
    /// ½ Σ r², mm².
    pub cost_mm2: f64,
    /// Whether a fitted L, z_b ended at a bound (within 10⁻⁶ of the range).
    pub at_bound: [bool; 2],
    /// Standard errors of L and z_b, mm: of the fitted keys not at a bound, the
    /// others held.
    pub standard_errors_mm: [Option<f64>; 2],
    /// Correlation of L and z_b, if both are free and JᵀJ is regular.
    pub correlation: Option<f64>,
    /// Interference evaluations of all five drives.
    pub evaluations: usize,
}

/// The five interferences (mm) at (L, z_b), with `extra` overrides on every drive.
pub fn interferences(length_mm: f64, position_mm: f64, extra: &[String]) -> Result<Vec<f64>> {
    TARGETS
        .iter()
        .map(|t| {
            let mut sets = vec![
                format!("gears.shift_circular={:?}", t.shift_circular),
                format!("{}={length_mm:?}", KEYS[0]),
                format!("{}={position_mm:?}", KEYS[1]),
            ];
            sets.extend_from_slice(extra);
            let d = presets::find(t.preset)?.load(&sets)?.drive;
            Ok(interference(&d)?.value * 1e3)
        })
        .collect()
}

/// The bounds of (L, z_b) for the paper-1 cup with `extra` overrides, mm.
pub fn bounds(extra: &[String]) -> Result<[(f64, f64); 2]> {
    let d = presets::find("paper-1")?.load(extra)?.drive;
    let bore = 2e3 * DriveGeometry::new(&d).bore_radius;
    let half = d.bearing.width_mm / 2.0;
    Ok([(0.3 * bore, 1.2 * bore), (half, d.flexspline.face_width_mm)])
}

struct Problem<'a> {
    /// The fitted keys (indices into [`KEYS`]) with their bounds.
    keys: Vec<(usize, FreeKey)>,
    /// (L, z_b) of the keys held, and the start.
    base: [f64; 2],
    extra: &'a [String],
    u: DVector<f64>,
    /// Evaluations of the five drives, and the first failure.
    state: RefCell<(usize, Option<Error>)>,
}

/// Difference step of the Jacobian, mm.
const STEP_MM: f64 = 1e-4;

impl Problem<'_> {
    fn bounds(&self) -> Vec<FreeKey> {
        self.keys.iter().map(|(_, k)| k.clone()).collect()
    }

    /// (L, z_b) at u.
    fn x(&self) -> [f64; 2] {
        let mut x = self.base;
        for ((k, _), v) in self
            .keys
            .iter()
            .zip(to_x(&self.bounds(), self.u.as_slice()))
        {
            x[*k] = v;
        }
        x
    }

    /// r at x, or `None` (the error kept) if a drive there fails.
    fn residuals_at(&self, x: [f64; 2]) -> Option<Vec<f64>> {
        let mut st = self.state.borrow_mut();
        st.0 += 1;
        match interferences(x[0], x[1], self.extra) {
            Ok(i) => Some(
                i.iter()
                    .zip(&TARGETS)
                    .map(|(m, t)| m - t.interference_mm)
                    .collect(),
            ),
            Err(e) => {
                st.1.get_or_insert(e);
                None
            }
        }
    }

    /// ∂r/∂x of the fitted keys at x by forward differences (towards the inside at
    /// an upper bound).
    fn jacobian_x(&self, x: [f64; 2], r0: &[f64]) -> Option<DMatrix<f64>> {
        let mut j = DMatrix::zeros(r0.len(), self.keys.len());
        for (c, (k, key)) in self.keys.iter().enumerate() {
            let h = if x[*k] + STEP_MM > key.hi {
                -STEP_MM
            } else {
                STEP_MM
            };
            let mut xh = x;
            xh[*k] += h;
            let r = self.residuals_at(xh)?;
            for i in 0..r0.len() {
                j[(i, c)] = (r[i] - r0[i]) / h;
            }
        }
        Some(j)
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_> {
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
        self.residuals_at(self.x()).map(DVector::from_vec)
    }

    /// ∂r/∂u = ∂r/∂x · dx/du, dx/du = (hi − lo) cos u / 2.
    fn jacobian(&self) -> Option<DMatrix<f64>> {
        let x = self.x();
        let r0 = self.residuals_at(x)?;
        let mut j = self.jacobian_x(x, &r0)?;
        to_u_jacobian(&mut j, &self.bounds(), self.u.as_slice());
        Some(j)
    }
}

/// Fits the keys of (L, z_b) marked `free` from `start_mm`, the others held there, with
/// `extra` overrides on every drive (e.g. the structure: `flexspline.model=...`).
pub fn fit_cup(start_mm: [f64; 2], free: [bool; 2], extra: &[String]) -> Result<CupFit> {
    let bounds_mm = bounds(extra)?;
    for (k, s) in start_mm.iter().enumerate() {
        let (lo, hi) = bounds_mm[k];
        if !(lo..=hi).contains(s) {
            return Err(Error::FreeKey {
                key: KEYS[k].to_string(),
                reason: format!("the start {s} mm is outside [{lo}, {hi}] mm"),
            });
        }
    }
    let keys: Vec<(usize, FreeKey)> = (0..2)
        .filter(|&k| free[k])
        .map(|k| {
            let key = FreeKey {
                key: KEYS[k].to_string(),
                lo: bounds_mm[k].0,
                hi: bounds_mm[k].1,
            };
            (k, key)
        })
        .collect();
    let bounds_free: Vec<FreeKey> = keys.iter().map(|(_, k)| k.clone()).collect();
    let start_free: Vec<f64> = keys.iter().map(|(k, _)| start_mm[*k]).collect();
    let problem = Problem {
        u: DVector::from_vec(to_u(&bounds_free, &start_free)),
        keys,
        base: start_mm,
        extra,
        state: RefCell::new((0, None)),
    };
    let (problem, _report) = LevenbergMarquardt::new()
        .with_ftol(1e-12)
        .with_xtol(1e-10)
        .with_patience(40)
        .minimize(problem);
    let x = problem.x();
    let Some(r) = problem.residuals_at(x) else {
        let error = problem.state.into_inner().1;
        return Err(error.unwrap_or_else(|| Error::FreeKey {
            key: KEYS.join(", "),
            reason: "the cup fit failed".into(),
        }));
    };
    let cost_mm2 = 0.5 * r.iter().map(|x| x * x).sum::<f64>();
    // Standard errors from the Jacobian in x at the solution, over the fitted keys
    // not at a bound.
    let at_bound = [0, 1].map(|k| {
        let (lo, hi) = bounds_mm[k];
        free[k] && (x[k] - lo).min(hi - x[k]) <= 1e-6 * (hi - lo)
    });
    let inner: Vec<(usize, FreeKey)> = problem
        .keys
        .iter()
        .filter(|(k, _)| !at_bound[*k])
        .cloned()
        .collect();
    let spread = Problem {
        keys: inner,
        ..problem
    };
    let s2 = 2.0 * cost_mm2 / (TARGETS.len() - spread.keys.len()).max(1) as f64;
    let mut standard_errors_mm = [None; 2];
    let mut correlation = None;
    if let Some(inv) = spread
        .jacobian_x(x, &r)
        .and_then(|j| (j.transpose() * &j).try_inverse())
    {
        for (c, (k, _)) in spread.keys.iter().enumerate() {
            standard_errors_mm[*k] = Some((s2 * inv[(c, c)]).sqrt());
        }
        if spread.keys.len() == 2 {
            correlation = Some(inv[(0, 1)] / (inv[(0, 0)] * inv[(1, 1)]).sqrt());
        }
    }
    let model = interferences(x[0], x[1], extra)?;
    let evaluations = spread.state.into_inner().0 + 1;
    let residuals = TARGETS
        .iter()
        .zip(&model)
        .map(|(t, &m)| Residual {
            drive: format!("{} X_b={}", t.preset, t.shift_circular),
            target_mm: t.interference_mm,
            model_mm: m,
            residual_mm: m - t.interference_mm,
        })
        .collect();
    Ok(CupFit {
        free,
        length_mm: x[0],
        bearing_position_mm: x[1],
        bounds_mm,
        residuals,
        cost_mm2,
        at_bound,
        standard_errors_mm,
        correlation,
        evaluations,
    })
}
