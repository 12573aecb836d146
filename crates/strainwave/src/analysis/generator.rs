//! The assembled drive with no torque (docs/model.md §4–5): the cam, the flexible bearing
//! and the flexspline, with the ball forces and the outer-ring/bore pressure as the
//! contact unknowns.
//!
//! Bodies and laws:
//! - the inner ring conforms to the rigid cam: its race moves out by w_c(φ) = A f(φ),
//!   f the normalised cam shape ([`CamProfile`]);
//! - each ball is two Hertz contacts in series after the radial clearance c,
//!   P = K δ^{3/2} ([`BallContacts`]); balls sit at θ_j = θ_cage + 2πj/n;
//! - the outer ring is a thin curved beam (radius of its mid-surface, E I = E B t³/12,
//!   E A = E B t) loaded by the balls and the bore pressure. It moves radially and
//!   tangentially in its plane and its section twists (turns by β about the
//!   circumferential axis, [`ring_twist_stiffness`]), so the radial displacement of
//!   its outer surface at ζ = z − z_b across the width is w(φ) + ζ β(φ). It is a free
//!   body: its rigid translation t and, with more than one row of bore hats, its rigid
//!   tilt α (the n = 1 twist) are unknowns, and its force and moment balance equations;
//! - the bore pressure p(φ, z) is resolved around the circumference on
//!   `numerics.bore_hats` periodic hats N_k(φ) and across the bearing width on
//!   `numerics.bore_width_hats` rows ([`crate::flexspline::response::bore_rows`]: hats
//!   whose nodes include both edges, or one uniform row); each (hat, row) is a node with
//!   its resultant f_kl (N) and the weighted mean gap between bore and outer ring
//!   (Bubnov–Galerkin), rigid, unilateral: the bore can pass the ring at neither edge,
//!   and either edge may lift off. Nodes are numbered h = k L + l (L rows);
//! - the flexspline responds through [`FlexsplineResponse`].
//!
//! All influence functions are Fourier series in φ: a unit radial force at θ′ on a
//! ring gives w(φ) = Σ c_n cos n(φ − θ′) with c_0 = R/(2π E A) and
//! c_n = R³/(π E I (n² − 1)²) for n ≥ 2; a unit twisting moment gives
//! β(φ) = Σ c^β_n cos n(φ − θ′), c^β_n = 1/(π R k_β(n)) (2π R for n = 0); a unit hat of
//! half-width h has the coefficients c_n σ_n, σ_n = (sin(nh/2)/(nh/2))², and its
//! Galerkin mean another σ_n. A bore node at lever ζ_l puts the moment f ζ_l on the
//! ring, so two nodes see each other through c_n + c^bore_n(l, l′) + ζ_l ζ_l′ c^β_n.
//!
//! The cam is sized so that the flexspline's largest radial displacement in the ball
//! plane z_b is w_0: the cam amplitude A is iterated, A ← A w_0 / max_φ w(φ, z_b),
//! until it holds to 1e-9 (the map is nearly linear; 3–6 solves).

use std::borrow::Cow;
use std::f64::consts::{PI, TAU};

use rayon::prelude::*;

use faer::Mat;

use super::complementarity::{Law, Method, Options, Problem, Solution};
use super::half_turn::HalfTurn;
use super::kernel;
use crate::bearing::outer_ring::{rectangle_torsion_constant, ring_twist_stiffness};
use crate::cam::CamProfile;
use crate::contact::hertz::{BallContacts, Elastic};
use crate::drive::{DriveSpec, Solver};
use crate::error::{Error, Result};
use crate::flexspline::parity::Parity;
use crate::flexspline::response::FlexsplineResponse;
use crate::flexspline::series::FlexsplineField;
use crate::geometry::DriveGeometry;

/// Everything about the wave generator that does not depend on the load or the cage
/// angle: the elastic responses, the ball law and the cam shape.
#[derive(Debug, Clone)]
pub struct GeneratorModel {
    /// Flexspline responses.
    pub flexspline: FlexsplineResponse,
    /// Normalised cam shape.
    pub cam: CamProfile,
    /// K of the ball law P = K δ^{3/2} (both contacts in series), N/m^{3/2}.
    pub ball_stiffness: f64,
    /// Number of balls.
    pub balls: usize,
    /// Radial clearance, m.
    pub clearance: f64,
    /// Outer raceway radius (ball contact), m.
    pub outer_race_radius: f64,
    /// Ball diameter, m.
    pub ball_diameter: f64,
    /// Outer ring compliance coefficients c_n (n = 0..=N; c_1 = 0: rigid translation
    /// is an unknown; the odd ones 0 in a model of [`Parity::Even`]).
    pub ring_compliance: Vec<f64>,
    /// Outer ring twist compliance coefficients c^β_n (c^β_1 = 0: the rigid tilt is an
    /// unknown; the odd ones 0 in a model of [`Parity::Even`]).
    pub twist_compliance: Vec<f64>,
    /// Flexspline bore compliance between the rows, `[n][l][l′]` (the odd harmonics
    /// zero in a model of [`Parity::Even`]).
    pub bore_compliance: Vec<Vec<Vec<f64>>>,
    /// Number of bore hats around the circumference.
    pub hats: usize,
    /// Rows of bore hats across the width.
    pub rows: usize,
    /// w_0, m.
    pub w0: f64,
    /// Solver settings.
    pub options: Options,
    /// Whether contact problems that a half turn maps onto themselves are solved on
    /// half their nodes ([`crate::analysis::half_turn`]); off only to check that the
    /// halving changes nothing.
    pub half_turn: bool,
    /// The compliance of [`Self::problem_with_hats`] with its hat–hat block filled and
    /// the ball rows and columns zero: the hats' spacing is fixed, so that block does
    /// not depend on the cage or the hat offset. Built at first use from the
    /// compliances above, which must not change after it.
    hat_block: std::sync::OnceLock<Mat<f64>>,
    /// [`Self::hat_sin_cos`] of the hats on the wave (offset 0), built at first use
    /// from `hats` and the harmonics, which must not change after it.
    hat_trig: std::sync::OnceLock<Vec<(f64, f64)>>,
}

/// One solved state of the wave generator.
#[derive(Debug, Clone)]
pub struct GeneratorState {
    /// Cam amplitude A (the cam's largest radial deviation), m.
    pub cam_amplitude: f64,
    /// Cage angle: angle of ball 0 from the major axis, rad.
    pub cage_angle: f64,
    /// Ball angles from the major axis, rad.
    pub ball_angles: Vec<f64>,
    /// Ball loads, N.
    pub ball_loads: Vec<f64>,
    /// Ball approach δ (Hertz, both contacts), m.
    pub ball_approach: Vec<f64>,
    /// Angles of the bore nodes (node h = k L + l at hat k), rad.
    pub hat_angles: Vec<f64>,
    /// Bore node resultants f_kl, N.
    pub hat_forces: Vec<f64>,
    /// Rigid translation of the outer ring (x, y), m.
    pub ring_translation: [f64; 2],
    /// The contact solution.
    pub solution: Solution,
    /// Cam sizing iterations.
    pub sizing_iterations: usize,
}

/// Hat factor σ_n = (sin(nh/2)/(nh/2))²: the Fourier coefficient of a unit hat of
/// half-width h relative to a point force.
pub(crate) fn hat_factor(n: usize, half_width: f64) -> f64 {
    let x = n as f64 * half_width / 2.0;
    if x.abs() < 1e-12 {
        1.0
    } else {
        (x.sin() / x).powi(2)
    }
}

impl GeneratorModel {
    /// Builds the load-independent parts for a validated drive, every harmonic
    /// resolved.
    pub fn new(drive: &DriveSpec, geometry: &DriveGeometry) -> Result<Self> {
        Self::with_parity(drive, geometry, Parity::All)
    }

    /// [`Self::new`] resolving the flexspline's and the outer ring's harmonics of
    /// `parity` only (the others zero): [`Parity::Even`] is exact for a drive with the
    /// half turn ([`crate::analysis::half_turn`]), whose problems it solves on half
    /// their nodes; [`Self::solve`] refuses a problem without that symmetry.
    pub fn with_parity(
        drive: &DriveSpec,
        geometry: &DriveGeometry,
        parity: Parity,
    ) -> Result<Self> {
        let harmonics = drive.numerics.harmonics.max(2) as usize;
        let b = &drive.bearing;
        let mm = 1e-3;
        let outer_d = geometry.bearing_outer_diameter(drive);
        let t_o = b.outer_ring_thickness_mm * mm;
        let dw = b.ball_diameter_mm * mm;
        let outer_race = outer_d / 2.0 - t_o;
        let inner_race = outer_race - dw;
        let steel = Elastic::new(b.young_modulus_mpa * 1e6, b.poisson_ratio)?;
        let balls = BallContacts::new(
            dw,
            b.groove_ratio_inner,
            b.groove_ratio_outer,
            inner_race,
            outer_race,
            &steel,
            &steel,
        )
        .map_err(|e| rename(e, "bearing"))?;
        let e = b.young_modulus_mpa * 1e6;
        let width = b.width_mm * mm;
        let ei = e * width * t_o.powi(3) / 12.0;
        let ea = e * width * t_o;
        let r_ring = outer_d / 2.0 - t_o / 2.0;
        let mut ring = vec![0.0; harmonics + 1];
        ring[0] = r_ring / (TAU * ea);
        for (n, c) in ring.iter_mut().enumerate().skip(2) {
            *c = r_ring.powi(3) / (PI * ei * ((n * n) as f64 - 1.0).powi(2));
        }
        // The ring's twist: E I about the radial axis and the section's torsion.
        let ei_r = e * t_o * width.powi(3) / 12.0;
        let gj = e / (2.0 * (1.0 + b.poisson_ratio)) * rectangle_torsion_constant(width, t_o);
        let mut twist: Vec<f64> = (0..=harmonics)
            .map(|n| match n {
                1 => 0.0,
                0 => 1.0 / (TAU * r_ring * ring_twist_stiffness(0, r_ring, ei_r, gj)),
                _ => 1.0 / (PI * r_ring * ring_twist_stiffness(n, r_ring, ei_r, gj)),
            })
            .collect();
        // The shell's bore responses and the cam's profile side by side; the bore
        // compliance harmonic by harmonic in parallel.
        let (shell, cam) = rayon::join(
            || -> Result<_> {
                let flexspline =
                    FlexsplineResponse::with_parity(drive, geometry, harmonics, parity)?;
                let bore: Vec<Vec<Vec<f64>>> = (0..=harmonics)
                    .into_par_iter()
                    .map(|n| flexspline.bore_compliance(n))
                    .collect();
                Ok((flexspline, bore))
            },
            || CamProfile::new(&drive.cam, geometry.mid_radius, drive.w0_m(), harmonics),
        );
        let ((flexspline, bore), cam) = (shell?, cam?);
        for (n, (c, t)) in ring.iter_mut().zip(&mut twist).enumerate() {
            if !parity.keeps(n) {
                (*c, *t) = (0.0, 0.0);
            }
        }
        let rows = flexspline.rows.len();
        let options = Options {
            method: match drive.numerics.solver {
                Solver::ActiveSet => Method::ActiveSet,
                Solver::RestoringForces => Method::RestoringForces,
            },
            tolerance: drive.numerics.tolerance,
            ..Options::default()
        };
        Ok(GeneratorModel {
            flexspline,
            cam,
            ball_stiffness: balls.stiffness(),
            balls: b.ball_count.max(1) as usize,
            clearance: b.radial_clearance_mm * mm,
            outer_race_radius: outer_race,
            ball_diameter: dw,
            ring_compliance: ring,
            twist_compliance: twist,
            bore_compliance: bore,
            hats: drive.numerics.bore_hats.max(8) as usize,
            rows,
            w0: drive.w0_m(),
            options,
            half_turn: true,
            hat_block: std::sync::OnceLock::new(),
            hat_trig: std::sync::OnceLock::new(),
        })
    }

    /// Highest harmonic.
    pub fn harmonics(&self) -> usize {
        self.ring_compliance.len() - 1
    }

    fn hat_half_width(&self) -> f64 {
        TAU / self.hats as f64
    }

    /// Bore nodes: hats around the circumference times rows across the width.
    pub fn hat_nodes(&self) -> usize {
        self.hats * self.rows
    }

    /// The half turn's partners of the balls and bore nodes of [`Self::problem`]
    /// (ball j ↔ j + N/2, bore node k L + l ↔ ((k + H/2) mod H) L + l), where both
    /// counts are even; see [`crate::analysis::half_turn`]. Whether a problem has the
    /// symmetry (a cam of period π) is checked on its numbers.
    pub fn half_turn_partners(&self) -> Option<Vec<usize>> {
        let (nb, nk, rows) = (self.balls, self.hats, self.rows);
        if !self.half_turn || nb % 2 != 0 || nk % 2 != 0 {
            return None;
        }
        let balls = (0..nb).map(|j| (j + nb / 2) % nb);
        let hats = (0..nk * rows).map(|h| nb + ((h / rows + nk / 2) % nk) * rows + h % rows);
        Some(balls.chain(hats).collect())
    }

    /// The lever ζ_l of each bore row about the ball plane, m.
    pub fn row_arms(&self) -> Vec<f64> {
        self.flexspline.rows.iter().map(|r| r.arm).collect()
    }

    /// Free unknowns of the ring: the translation (x, y) and, with more than one row,
    /// the tilt (about x, about y).
    pub fn ring_unknowns(&self) -> usize {
        if self.rows > 1 {
            4
        } else {
            2
        }
    }

    /// The angle of each bore node (node h = k L + l at hat k's angle), with hat 0 at
    /// `offset`.
    pub fn node_angles_from(&self, offset: f64) -> Vec<f64> {
        self.hat_angles_from(offset)
            .into_iter()
            .flat_map(|a| std::iter::repeat_n(a, self.rows))
            .collect()
    }

    /// The resultant of each hat around the circumference, summed over the rows.
    pub fn hat_resultants(&self, node_forces: &[f64]) -> Vec<f64> {
        node_forces
            .chunks(self.rows)
            .map(|c| c.iter().sum())
            .collect()
    }

    /// The slope along the races of the balls' complementary energy at frozen forces,
    /// Y = Σ_j ∂Π*/∂θ_j with Π* = ½ fᵀ C f + fᵀ (g0 + B t) over the balls and hats of
    /// [`Self::problem_with_hats`] ([`Problem::placement_energy`]), N·m: the moment
    /// about the axis that the balls must receive from something other than their
    /// normal forces to keep the cage's spacing as every ball moves on by the same angle
    /// (docs/loaded.md, "The energy budget"). The ball–ball terms depend on
    /// angle differences only and drop out; what is left is the cam, Σ_j P_j (−A f′(θ_j)),
    /// the ball–hat terms and the ring's translation t.
    pub fn cage_slope(
        &self,
        cam_amplitude: f64,
        cage: f64,
        hat_offset: f64,
        (ball_loads, hat_forces): (&[f64], &[f64]),
        translation: [f64; 2],
    ) -> f64 {
        let cross = self.weighted(&self.ring_compliance, 1);
        let hats = self.hat_angles_from(hat_offset);
        let hat_forces = &self.hat_resultants(hat_forces);
        self.ball_angles(cage)
            .iter()
            .zip(ball_loads)
            .map(|(&th, &p)| {
                let cam = -cam_amplitude * self.cam.derivative(th);
                let deltas: Vec<f64> = hats.iter().map(|&ph| th - ph).collect();
                let ring: f64 = kernel::cosine_slopes(&cross, &deltas)
                    .iter()
                    .zip(hat_forces)
                    .map(|(&k, &f)| -f * k)
                    .sum();
                let shift = -th.sin() * translation[0] + th.cos() * translation[1];
                p * (cam + ring + shift)
            })
            .sum()
    }

    /// c_n σ_n^p.
    fn weighted(&self, c: &[f64], power: i32) -> Vec<f64> {
        let h = self.hat_half_width();
        c.iter()
            .enumerate()
            .map(|(n, &cn)| cn * hat_factor(n, h).powi(power))
            .collect()
    }

    /// Ball angles for a cage angle.
    pub fn ball_angles(&self, cage: f64) -> Vec<f64> {
        (0..self.balls)
            .map(|j| cage + TAU * j as f64 / self.balls as f64)
            .collect()
    }

    /// Hat angles (hat 0 on the major axis).
    pub fn hat_angles(&self) -> Vec<f64> {
        self.hat_angles_from(0.0)
    }

    /// Hat angles with hat 0 at `offset` from the major axis, rad.
    pub fn hat_angles_from(&self, offset: f64) -> Vec<f64> {
        (0..self.hats)
            .map(|k| offset + TAU * k as f64 / self.hats as f64)
            .collect()
    }

    /// The contact problem for a cam amplitude and cage angle. Nodes: balls first,
    /// then the bore nodes; free unknowns: the outer ring's translation (x, y) and,
    /// with more than one row, its tilt ([`Self::ring_unknowns`]).
    pub fn problem(&self, cam_amplitude: f64, cage: f64) -> Problem {
        self.problem_with_hats(cam_amplitude, cage, 0.0)
    }

    /// [`Self::problem`] with the hats at [`Self::hat_angles_from`]`(offset)`.
    pub fn problem_with_hats(&self, cam_amplitude: f64, cage: f64, offset: f64) -> Problem {
        let th = self.ball_angles(cage);
        let ph = self.hat_angles_from(offset);
        let rows = self.rows;
        let arms = self.row_arms();
        let (nb, nk) = (th.len(), ph.len());
        let n = nb + nk * rows;
        let angle = |i: usize| if i < nb { th[i] } else { ph[(i - nb) / rows] };
        // The n = 1 of the flexspline is real; the outer ring's n = 1 is the free
        // translation and tilt. Kernels depend on the angle difference only.
        let (w_ring, w_cross) = (
            self.weighted(&self.ring_compliance, 0),
            self.weighted(&self.ring_compliance, 1),
        );
        let mut compliance = self.hat_block().clone();
        // The ball–hat kernel depends on the ball and the hat's angle, not its row, and
        // is even in the angle difference (cos is): one sum per ball and hat fills the
        // rows of both off-diagonal blocks.
        for (i, &t) in th.iter().enumerate() {
            let balls: Vec<f64> = th.iter().map(|&b| t - b).collect();
            for (j, k) in kernel::cosines(&w_ring, &balls).into_iter().enumerate() {
                compliance[(i, j)] = k;
            }
            let hats: Vec<f64> = ph.iter().map(|&p| t - p).collect();
            for (k, cross) in kernel::cosines(&w_cross, &hats).into_iter().enumerate() {
                let c = -cross;
                for l in 0..rows {
                    let h = nb + k * rows + l;
                    compliance[(i, h)] = c;
                    compliance[(h, i)] = c;
                }
            }
        }
        let s1 = hat_factor(1, self.hat_half_width());
        let coupling = Mat::from_fn(n, self.ring_unknowns(), |i, k| {
            let a = angle(i);
            let e = if k % 2 == 0 { a.cos() } else { a.sin() };
            match (i < nb, k < 2) {
                (true, true) => e,
                (true, false) => 0.0,
                (false, true) => -s1 * e,
                (false, false) => -s1 * arms[(i - nb) % rows] * e,
            }
        });
        let mut problem_gaps = vec![0.0; n];
        self.set_cam(&mut problem_gaps, cam_amplitude, &th);
        let gap0 = problem_gaps;
        let mut laws = vec![Law::Rigid; n];
        for l in laws.iter_mut().take(nb) {
            *l = Law::Hertz {
                k: self.ball_stiffness,
            };
        }
        Problem {
            gap0,
            compliance,
            coupling,
            load: vec![0.0; self.ring_unknowns()],
            laws,
        }
    }

    /// [`Self::hat_block`]'s matrix: per pair of rows the hat–hat kernel tabulated over
    /// the hats' spacings, the ball rows and columns zero.
    fn hat_block(&self) -> &Mat<f64> {
        self.hat_block.get_or_init(|| {
            let (nb, nk, rows) = (self.balls, self.hats, self.rows);
            let arms = self.row_arms();
            let hat_hat: Vec<Vec<f64>> = (0..rows * rows)
                .map(|ll| {
                    let (l, lp) = (ll / rows, ll % rows);
                    let both: Vec<f64> = (0..=self.harmonics())
                        .map(|m| {
                            self.ring_compliance[m]
                                + self.bore_compliance[m][l][lp]
                                + arms[l] * arms[lp] * self.twist_compliance[m]
                        })
                        .collect();
                    let w = self.weighted(&both, 2);
                    let spacings: Vec<f64> = (0..nk).map(|d| TAU * d as f64 / nk as f64).collect();
                    kernel::cosines(&w, &spacings)
                })
                .collect();
            let n = nb + nk * rows;
            Mat::from_fn(n, n, |i, j| {
                if i < nb || j < nb {
                    return 0.0;
                }
                let (hi, hj) = (i - nb, j - nb);
                hat_hat[(hi % rows) * rows + hj % rows][(hi / rows + nk - hj / rows) % nk]
            })
        })
    }

    /// Initial gaps of the balls for a cam amplitude: g0_j = c − A f(θ_j).
    fn set_cam(&self, gap0: &mut [f64], cam_amplitude: f64, ball_angles: &[f64]) {
        for (g, &a) in gap0.iter_mut().zip(ball_angles) {
            *g = -cam_amplitude * self.cam.value(a) + self.clearance;
        }
    }

    /// Flexspline load coefficients (C_n, S_n) of each bore row, `[n][l]`, per unit πR
    /// (2πR for n = 0) from the bore node forces.
    pub fn load_coefficients(&self, hat_forces: &[f64]) -> Vec<Vec<(f64, f64)>> {
        self.load_coefficients_at(hat_forces, 0.0)
    }

    /// [`Self::load_coefficients`] with the hats at [`Self::hat_angles_from`]`(offset)`.
    pub fn load_coefficients_at(&self, hat_forces: &[f64], offset: f64) -> Vec<Vec<(f64, f64)>> {
        self.load_coefficients_with(hat_forces, offset, false)
    }

    /// [`Self::load_coefficients_at`], with the odd harmonics zero if `even_only` (bore
    /// forces that a half turn carries onto themselves have none;
    /// [`crate::analysis::half_turn`]).
    pub fn load_coefficients_with(
        &self,
        hat_forces: &[f64],
        offset: f64,
        even_only: bool,
    ) -> Vec<Vec<(f64, f64)>> {
        let h = self.hat_half_width();
        let r = self.flexspline.radius;
        let rows = self.rows;
        let nk = self.hats;
        let trig = self.hat_sin_cos(offset);
        (0..=self.harmonics())
            .map(|n| {
                let s = hat_factor(n, h);
                let div = if n == 0 { TAU } else { PI } * r;
                let mut out = vec![(0.0, 0.0); rows];
                if even_only && n % 2 == 1 {
                    return out;
                }
                for (k, forces) in hat_forces.chunks(rows).take(nk).enumerate() {
                    let (sn, cn) = trig[n * nk + k];
                    for (o, f) in out.iter_mut().zip(forces) {
                        o.0 += f * s * cn / div;
                        o.1 += f * s * sn / div;
                    }
                }
                out
            })
            .collect()
    }

    /// (sin nφ_k, cos nφ_k) of hat k at [`Self::hat_angles_from`]`(offset)` for
    /// n = 0 … N, flat [n · hats + k]; for the hats on the wave (offset 0, the default)
    /// the model's table, built once.
    pub fn hat_sin_cos(&self, offset: f64) -> Cow<'_, [(f64, f64)]> {
        let build = || -> Vec<(f64, f64)> {
            let ph = self.hat_angles_from(offset);
            (0..=self.harmonics())
                .flat_map(|n| ph.iter().map(move |&a| (n as f64 * a).sin_cos()))
                .collect()
        };
        if offset == 0.0 {
            Cow::Borrowed(self.hat_trig.get_or_init(build))
        } else {
            Cow::Owned(build())
        }
    }

    /// The flexspline's displacement field for a solved state.
    pub fn field(&self, state: &GeneratorState) -> FlexsplineField<'_> {
        self.flexspline
            .field(self.load_coefficients(&state.hat_forces))
    }

    /// Largest radial displacement of the flexspline in the ball plane, over φ.
    fn plane_max(&self, hat_forces: &[f64]) -> f64 {
        let fs = &self.flexspline;
        let zb = fs.ball_plane;
        // Per harmonic, the ball-plane displacement's cosine and sine coefficients.
        let coeffs: Vec<(f64, f64)> = self
            .load_coefficients(hat_forces)
            .iter()
            .enumerate()
            .map(|(n, row)| {
                row.iter()
                    .enumerate()
                    .fold((0.0, 0.0), |acc, (l, &(c, s))| {
                        let u = fs.row_response(n, l).at(zb, fs.length).0;
                        (acc.0 + c * u, acc.1 + s * u)
                    })
            })
            .collect();
        let w = |phi: f64| -> f64 {
            coeffs
                .iter()
                .enumerate()
                .map(|(n, &(c, s))| {
                    if n == 0 {
                        c
                    } else {
                        let (sn, cn) = (n as f64 * phi).sin_cos();
                        c * cn + s * sn
                    }
                })
                .sum()
        };
        // The samples φ_i = 2πi/M: nφ_i is the table's angle (n i mod M), so one
        // table of M sines and cosines serves every harmonic.
        let samples = 720;
        let table: Vec<(f64, f64)> = (0..samples)
            .map(|k| (TAU * k as f64 / samples as f64).sin_cos())
            .collect();
        let (mut best, mut at) = (f64::NEG_INFINITY, 0.0);
        for i in 0..samples {
            let v: f64 = coeffs
                .iter()
                .enumerate()
                .map(|(n, &(c, s))| {
                    if n == 0 {
                        c
                    } else {
                        let (sn, cn) = table[n * i % samples];
                        c * cn + s * sn
                    }
                })
                .sum();
            if v > best {
                best = v;
                at = TAU * i as f64 / samples as f64;
            }
        }
        // Refine by golden section around the best sample.
        let step = TAU / samples as f64;
        let (mut a, mut b) = (at - step, at + step);
        let g = (5f64.sqrt() - 1.0) / 2.0;
        for _ in 0..40 {
            let (c, d) = (b - g * (b - a), a + g * (b - a));
            if w(c) > w(d) {
                b = d;
            } else {
                a = c;
            }
        }
        best.max(w(0.5 * (a + b)))
    }

    /// Solves the assembled drive at a cage angle, sizing the cam to w_0. A solver
    /// failure is an [`Error::SolveFailed`] at generator angle 0 and this cage angle.
    /// A model of [`Parity::Even`] refuses a problem that it cannot halve
    /// ([`Error::HalfTurnBroken`]).
    pub fn solve(&self, cage: f64) -> Result<GeneratorState> {
        self.solve_if_halved(cage)?
            .ok_or_else(|| Error::HalfTurnBroken {
                stage: "unloaded drive".into(),
            })
    }

    /// [`Self::solve`], `None` where a model of [`Parity::Even`] meets a problem that
    /// it cannot halve (which only a model of every harmonic answers).
    pub(crate) fn solve_if_halved(&self, cage: f64) -> Result<Option<GeneratorState>> {
        self.size_cam(cage)
            .map_err(|e| e.at_state("unloaded drive", 0.0, cage, 0.0))
    }

    /// A contact problem of this model solved from `start` (on its half where
    /// `partners` are given and it has the half turn), with whether it was halved;
    /// `None` for a model of [`Parity::Even`] where it cannot be halved: without its
    /// odd harmonics the full problem is not the drive's.
    pub(crate) fn solve_problem(
        &self,
        problem: &Problem,
        partners: Option<&[usize]>,
        start: Option<&Solution>,
    ) -> Result<Option<(Solution, bool)>> {
        let half = partners.and_then(|p| HalfTurn::of(problem, p));
        self.solve_reduced(problem, half.as_ref(), start)
    }

    /// `problem` solved from `start` by its half turn's reduction `half` where there is
    /// one, else in full, with whether it was halved; `None` without a reduction for a
    /// model of [`Parity::Even`] (its full problem is not the drive's).
    fn solve_reduced(
        &self,
        problem: &Problem,
        half: Option<&HalfTurn>,
        start: Option<&Solution>,
    ) -> Result<Option<(Solution, bool)>> {
        match half {
            Some(h) => Ok(Some((h.solve_from(&self.options, start)?, true))),
            None if self.flexspline.parity() == Parity::All => {
                Ok(Some((problem.solve_from(&self.options, start)?, false)))
            }
            None => Ok(None),
        }
    }

    fn size_cam(&self, cage: f64) -> Result<Option<GeneratorState>> {
        let nb = self.balls;
        let mut amplitude = self.w0;
        let mut previous: Option<Solution> = None;
        let th = self.ball_angles(cage);
        // The compliance does not depend on the cam amplitude: build it once.
        let mut problem = self.problem(amplitude, cage);
        let partners = self.half_turn_partners();
        // The half turn's reduction is built once: only the gaps change with the
        // amplitude (`HalfTurn::set_gaps`, what `HalfTurn::of` would give).
        let mut half: Option<HalfTurn> = None;
        for it in 1..=40 {
            self.set_cam(&mut problem.gap0, amplitude, &th);
            if !half.as_mut().is_some_and(|h| h.set_gaps(&problem.gap0)) {
                half = partners.as_deref().and_then(|p| HalfTurn::of(&problem, p));
            }
            let Some((solution, _)) =
                self.solve_reduced(&problem, half.as_ref(), previous.as_ref())?
            else {
                return Ok(None);
            };
            let hats = &solution.forces[nb..];
            let max = self.plane_max(hats);
            if !(max.is_finite() && max > 0.0) {
                return Err(Error::NoEngagement {
                    key: "cam.deformation_ratio".into(),
                    detail: "the cam does not deform the flexspline (no ball carries load)".into(),
                });
            }
            let ratio = self.w0 / max;
            if (ratio - 1.0).abs() < 1e-9 || it == 40 {
                if (ratio - 1.0).abs() >= 1e-6 {
                    return Err(Error::NoConvergence {
                        method: "cam sizing".into(),
                        iterations: it,
                        residual: (ratio - 1.0).abs(),
                        changes: 0,
                    });
                }
                let loads = solution.forces[..nb].to_vec();
                let approach = loads
                    .iter()
                    .map(|p| (p / self.ball_stiffness).powf(2.0 / 3.0))
                    .collect();
                return Ok(Some(GeneratorState {
                    cam_amplitude: amplitude,
                    cage_angle: cage,
                    ball_angles: th.clone(),
                    ball_loads: loads,
                    ball_approach: approach,
                    hat_angles: self.node_angles_from(0.0),
                    hat_forces: hats.to_vec(),
                    ring_translation: [solution.free[0], solution.free[1]],
                    sizing_iterations: it,
                    solution,
                }));
            }
            amplitude *= ratio;
            previous = Some(solution);
        }
        Err(Error::NoConvergence {
            method: "cam sizing".into(),
            iterations: 40,
            residual: f64::NAN,
            changes: 0,
        })
    }

    /// Bore pressure at the hats as a line load around the circumference (the rows
    /// summed), N/m, one value per hat of [`Self::hat_angles`].
    pub fn bore_pressure(&self, state: &GeneratorState) -> Vec<f64> {
        self.bore_line_load(&state.hat_forces)
    }

    /// [`Self::bore_pressure`] of bore node forces.
    pub fn bore_line_load(&self, node_forces: &[f64]) -> Vec<f64> {
        let arc = self.flexspline.radius * self.hat_half_width();
        self.hat_resultants(node_forces)
            .iter()
            .map(|f| f / arc)
            .collect()
    }
}

fn rename(e: Error, prefix: &str) -> Error {
    match e {
        Error::Invalid { key, value, reason } => Error::Invalid {
            key: format!("{prefix}.{key}"),
            value,
            reason,
        },
        other => other,
    }
}
