//! The loaded drive (docs/model.md §3–5): the output torque flows from the circular spline
//! through the teeth and the flexspline shell into the bearing and the cam.
//!
//! Status and measurements: docs/loaded.md. In short: the solve converges on the
//! presets; the local energy balance M_d = M_c (2/Z_g − dθ/dψ) + dE/dψ misses by the
//! work that the hat-mean force directions of the tooth nodes miss (up to 1–2 % of M_d
//! with the papers' interference, 0.1 % without; it falls with the face hats) and by
//! the bore hats' Galerkin defect (≈ 0.4 % at the wedge), and by nothing else to 10⁻⁴
//! ("The energy budget"); the mean over the generator angle scatters further with the
//! positions. From some starts the iteration can settle on a different contact state:
//! the tooth contact is not convex.
//!
//! Unknowns, all on Courant hats and weighed by Bubnov–Galerkin: the ball forces, the
//! outer-ring/bore pressure (as in [`super::generator`]) and, for every flexspline
//! tooth and flank that can touch, the line load q(z) on `numerics.face_hats` hats along
//! the face width; free unknowns: the outer ring's translation and the windup angle
//! θ of the flexspline's output end against the circular spline.
//!
//! **Tooth nodes.** A node is a tooth k, a flank and a face hat N_m(z). Its gap is the
//! hat-weighted mean of the exact involute gap ([`crate::mesh::gap`]) in the deformed
//! pose, linearised about a reference state: g = g_ref + ∇g·(u − u_ref) + b (θ_rim −
//! θ_rim,ref), where u = (w, v, γ) of the tooth's section and ∇g, b = ∂g/∂θ are
//! taken by central differences of the exact gap. The force acts on the flexspline
//! along the same direction, (F_r, F_t, M) = f ∇g (work-conjugate, so the compliance
//! is symmetric), spread along the face as N_m(z)/∫N_m. Its own law is the
//! tooth-pair compliance per unit width c′ (`mesh.tooth_pair_stiffness_n_per_mm_um`):
//! k_m = c′ ∫N_m. After each solve the gaps are evaluated exactly in the new pose; the
//! linearisation is renewed there until the exact and linear gaps of the loaded nodes
//! agree to 1 nm, and flanks that the new pose brings into overlap join the problem.
//! Once teeth carry the torque, unloaded nodes farther off than 5 µm wait outside a
//! round's problem (they carry nothing there) and join when the check finds them
//! closer.
//! The gradient is the hat-weighted mean of pointwise gradients (the Jacobian of the
//! Galerkin gap — with the gradient at the hat's peak alone the model lost 6 % of
//! the energy balance); the gap is C¹ ([`crate::mesh::gap::CONTACT_SMOOTHING`]). The
//! first two rounds take the fresh gradients as they are (Newton-like); from the third
//! each node's fresh gradient is blended into its last direction, with a weight that
//! halves while the node's gradient keeps flipping (a contact point crossing a rounded
//! switch, where the plain iteration cycles), doubles while it creeps one way, and
//! rises towards 1 when the fresh gradient has come to rest (`Linear::blend`). A solve
//! ends when the gaps agree to 1 nm *and* no loaded
//! node's direction moved by more than `numerics.direction_tolerance` (10⁻³) in the
//! last round — only then do the forces derive from the strain energy (tests: the
//! stored energy's conjugates and the fixed-point property).
//!
//! **Threads.** A round's per-node work — the linearisations, the exact gap checks
//! after a solve, the scan for flanks that close — runs in parallel on rayon's pool;
//! the screens' records, the gap error and the flanks found are then taken in the
//! order of the nodes. The field is shared between the threads (its memos are
//! locks and once-cells, each value a function of its key), so a state is the same
//! bits whatever the number of threads.
//!
//! **Flexspline response to a tooth force.** Harmonic n of a point generalised force
//! (F_r, F_t, M) at φ₀ has the generalised loads
//! Q_c = F_r cos nφ₀ − (F_t/n) sin nφ₀ + M (n²−1)/(nR) sin nφ₀ and
//! Q_s = F_r sin nφ₀ + (F_t/n) cos nφ₀ − M (n²−1)/(nR) cos nφ₀ (n = 0: Q = F_r; the
//! tangential n = 0 part is the torsion below), and the response W_n(z) = Q U_n(z)/(πR)
//! (2πR for n = 0) with U_n the harmonic's response to the unit hat load.
//!
//! **Torque.** The cup's wall twists between the rim and the output end with the
//! compliance c_t = ∫ dz/(2π R³ G h) from the middle of the face to the diaphragm; the
//! rim turns by θ_rim = θ + c_t Σ f_i b_i. The torque balance is Σ f_i b_i = −M_c.
//!
//! **The cam** keeps the size found for the unloaded drive ([`GeneratorModel::solve`]
//! at ψ = 0): w_0 is the flexspline's deformation when the wave generator is inserted.
//! The cage turns with the generator angle ψ by [`kinematics::cage_turn`].
//!
//! **Driving torque.** When the cam turns by dψ the inner race under ball j moves out by
//! −A f′(θ_j) dψ, so the cam torque from the balls' normal forces is
//! −A Σ P_j f′(θ_j). The balls keep the cage's spacing and roll without slip, so the
//! tangential load their normal forces leave unbalanced, Y
//! ([`GeneratorModel::cage_slope`]), is taken by traction at both races, equal at
//! each; the cam's share, −Y R_i/(R_i + R_o), is the rest of M_d
//! ([`LoadedState::traction_torque`]). By virtual work, without friction, M_d must
//! equal M_c/|U| on average over the generator angle.

use std::borrow::Cow;
use std::f64::consts::{PI, TAU};

use faer::Mat;
use rayon::prelude::*;

use super::complementarity::{Law, Problem, Solution};
use super::generator::{hat_factor, GeneratorModel};
use crate::drive::DriveSpec;
use crate::error::{Error, Result};
use crate::flexspline::parity::Parity;
use crate::flexspline::response::Response;
use crate::flexspline::series::HarmonicTrig;
use crate::geometry::DriveGeometry;
use crate::kinematics;
use crate::mesh::field::DisplacementField;
use crate::mesh::gap::{Flank, FlankSamples, MeshSetup};
use compliance::CompliancePad;
use field::Cached;
pub use field::LoadedField;
use gaps::{hat_quadrature, ExactCheck};
use influence::ToothInfluence;
use linear::direction_change;
pub(crate) use linear::Linear;
pub use options::SolveOptions;
use screen::{FlankScreen, NodeScreen};
use state::WarmStart;
pub use state::{Branches, ContactStats, LoadedState, LocalBalance, SolveStats};

/// Flanks whose reference gap is below this join the problem at once (m).
const CANDIDATE_GAP: f64 = 0.02e-3;
/// Unloaded nodes whose gap exceeds this keep their gradients between rounds (m).
const FAR_GAP: f64 = 10e-6;
/// Unloaded nodes whose gap exceeds this wait outside a round's contact problem once
/// teeth carry the torque ([`SolveOptions::far_nodes_wait`]), m. Half of [`FAR_GAP`]:
/// on paper-2's wedge efficiency at the study resolution the nodes inside were 440 of
/// 593 at 10 µm and ≈ 340 at 5 µm, for 7–10 % less CPU again (paired runs; 2 µm saved
/// no more), the same states to 4·10⁻⁵ at a position.
const WAIT_GAP: f64 = 5e-6;
/// Linearisation tolerance on the gaps of loaded nodes (m).
const LINEAR_TOL: f64 = 1e-9;
/// Rounds that take every loaded node's fresh gradient before the polishing blend
/// ([`Linear::blend`]) takes over. Two: at the wedge the first round of a warm start
/// 5° on leaves a gap error of 10–40 µm, the second one of 0.6–4 µm, and from there
/// the blend settles gaps and directions together. (One fresh round
/// reached other states at the wedge: paper-2's η_H +0.4 %, one position's M_d
/// +4.5 %; three took more rounds. Before, the fresh rounds ran until the direction
/// change crept, then chord rounds with Anderson mixing settled the gaps before the
/// polishing: 133 rounds for paper-2's efficiency at the study resolution against 82
/// now, the same states to 10⁻⁴; docs/performance.md.)
const FRESH_ROUNDS: usize = 2;

/// Everything that does not depend on the load or the generator angle.
#[derive(Debug, Clone)]
pub struct LoadedModel {
    /// The validated drive.
    pub drive: DriveSpec,
    /// Gear geometry.
    pub geometry: DriveGeometry,
    /// The wave generator and the flexspline responses.
    pub generator: GeneratorModel,
    /// The cam amplitude (sized on the unloaded drive), m.
    pub cam_amplitude: f64,
    /// Face-hat nodes along the face width, m.
    pub face_nodes: Vec<f64>,
    /// ∫N_m dz of each face hat, m.
    face_weights: Vec<f64>,
    /// The face stations at which the gaps are evaluated: the face nodes, then the
    /// hats' quadrature points not among them, each once (the stations whose harmonic
    /// sums each new field computes up front, [`Cached::warm`]).
    face_stations: Vec<f64>,
    /// Load channels of the flexspline: 1 if it folds the circumferential load into
    /// the normal one (semi-momentless, ring), 2 if they are independent (revolution).
    channels: usize,
    /// Responses of each harmonic to each unit face hat on each channel: [n][c][m].
    face_responses: Vec<Vec<Vec<Response>>>,
    /// Hat-weighted means over hat m of the channel-a displacement (W, or V) of those
    /// responses to the channel-b load on hat m′: [n][a * channels + b][m * nz + m′].
    face_influence: Vec<Vec<Vec<f64>>>,
    /// κ_n B_n[c](l, m), B_n[c](l, m) the hat-weighted mean over face hat m of the
    /// channel-c displacement of harmonic n's response to bore row l's unit
    /// resultant; flat, [((m · rows + l) · (N + 1) + n) · channels + c]
    /// ([`Self::band_weights`]).
    band_weights: Vec<f64>,
    /// The node–node influence on the lattice of teeth.
    tooth_influence: ToothInfluence,
    /// Torsional compliance of the wall, rad/(N·m).
    pub torsion: f64,
    /// Tooth-pair stiffness per unit width, N/m².
    pub layer: f64,
    /// Inner and outer race radii, m.
    races: (f64, f64),
    /// [`hat_trig`] of the hats on the wave (offset 0), built once.
    wave_hat_trig: Vec<Vec<(f64, f64)>>,
    /// The flank search's sample radii and angles, built once ([`FlankSamples`]).
    flank_samples: FlankSamples,
    /// The last solve's base problem (balls and bore hats), for a solve at the same
    /// angles.
    base_memo: reuse::BaseMemo,
    /// Finished solves' compliance matrices, whose storage the next solves write over.
    matrices: reuse::MatrixPool,
    /// For a model of the even harmonics, the one of every harmonic that answers the
    /// states without the half turn, built at first need ([`Self::full`]).
    full: half_turn::FullModel,
    /// How the model solves (the switches that the checks turn).
    options: SolveOptions,
}

/// One tooth node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToothNode {
    /// Tooth index k.
    pub tooth: usize,
    /// Flank.
    pub flank: Flank,
    /// Face hat m.
    pub hat: usize,
}

/// s_k (cos kφ_h, sin kφ_h) of each bore hat h and harmonic k, with s_k the hat
/// factor ((1, 0) for k = 0), for the hats at `offset`.
fn hat_trig(g: &GeneratorModel, offset: f64) -> Vec<Vec<(f64, f64)>> {
    let hat_half = TAU / g.hats as f64;
    let trig = g.hat_sin_cos(offset);
    (0..g.hats)
        .map(|h| {
            (0..=g.harmonics())
                .map(|k| {
                    if k == 0 {
                        (1.0, 0.0)
                    } else {
                        let (sn, cs) = trig[k * g.hats + h];
                        let f = hat_factor(k, hat_half);
                        (f * cs, f * sn)
                    }
                })
                .collect()
        })
        .collect()
}

/// Harmonic loads (Q_c, Q_s) of a point generalised force f = (F_r, F_t, M) at
/// `angle`, per channel. The work of f on the cosine family (w = W cos nφ, v = V sin nφ,
/// θ = (v − ∂w/∂φ)/R) and on the sine family gives, on the normal channel,
/// Q_c = F_r cos nφ₀ + (nM/R) sin nφ₀, Q_s = F_r sin nφ₀ − (nM/R) cos nφ₀, and on the
/// circumferential one Q_c = (F_t + M/R) sin nφ₀, Q_s = −(F_t + M/R) cos nφ₀. With one
/// channel they fold into the generalised load Q_w − Q_v/n,
/// Q_c = F_r cos nφ₀ − (F_t/n) sin nφ₀ + M (n²−1)/(nR) sin nφ₀ (module docs). n = 0:
/// Q = F_r (the tangential n = 0 part is the torsion).
fn harmonic_loads(
    n: usize,
    radius: f64,
    angle: f64,
    f: [f64; 3],
    channels: usize,
) -> [(f64, f64); 2] {
    let trig = if n == 0 {
        (0.0, 1.0)
    } else {
        (n as f64 * angle).sin_cos()
    };
    harmonic_loads_with(n, radius, trig, f, channels)
}

/// [`harmonic_loads`] with (sin nφ₀, cos nφ₀) given, e.g. from [`HarmonicTrig`] along
/// the harmonics of one angle.
fn harmonic_loads_with(
    n: usize,
    radius: f64,
    (s, c): (f64, f64),
    f: [f64; 3],
    channels: usize,
) -> [(f64, f64); 2] {
    if n == 0 {
        return [(f[0], 0.0), (0.0, 0.0)];
    }
    let nf = n as f64;
    let normal = (
        f[0] * c + nf * f[2] / radius * s,
        f[0] * s - nf * f[2] / radius * c,
    );
    let t = f[1] + f[2] / radius;
    let tangential = (t * s, -t * c);
    if channels == 1 {
        [
            (normal.0 - tangential.0 / nf, normal.1 - tangential.1 / nf),
            (0.0, 0.0),
        ]
    } else {
        [normal, tangential]
    }
}

/// 1/(πR), or 1/(2πR) for n = 0.
fn kappa(n: usize, radius: f64) -> f64 {
    if n == 0 {
        1.0 / (TAU * radius)
    } else {
        1.0 / (PI * radius)
    }
}

impl LoadedModel {
    /// Builds the load-independent parts of a validated drive.
    ///
    /// A drive whose counts allow the half turn (even tooth numbers on both gears, an
    /// even number of balls and of bore hats) is modelled on its even harmonics ([`Parity::Even`]): its loads have no odd ones,
    /// and the model costs half. Where its cam breaks the symmetry (the sizing's
    /// problem is not halved) it is built again with every harmonic, and so is, at
    /// first need, the model that answers a state without the symmetry
    /// ([`Self::full`]).
    pub fn new(drive: &DriveSpec) -> Result<Self> {
        let geometry = DriveGeometry::new(drive);
        if Self::half_turn_counts(drive, &geometry) {
            if let Some(model) = Self::with_parity(drive, geometry, Parity::Even)? {
                return Ok(model);
            }
        }
        Self::with_parity(drive, geometry, Parity::All)?.ok_or_else(|| Error::HalfTurnBroken {
            stage: "unloaded drive".into(),
        })
    }

    /// [`Self::new`] resolving the harmonics of `parity`; `None` where a model of
    /// [`Parity::Even`] meets a cam sizing that it cannot halve.
    fn with_parity(
        drive: &DriveSpec,
        geometry: DriveGeometry,
        parity: Parity,
    ) -> Result<Option<Self>> {
        let generator = GeneratorModel::with_parity(drive, &geometry, parity)?;
        // The cam sizing (one thread's bore solves) beside the face responses and the
        // tooth influence (parallel over the harmonics, then one product): neither
        // reads the other, and each computes what it would alone.
        let (sizing, faces) = rayon::join(
            || generator.solve_if_halved(0.0),
            || Self::face_responses(drive, &geometry, &generator),
        );
        let Some(sizing) = sizing? else {
            return Ok(None);
        };
        let cam_amplitude = sizing.cam_amplitude;
        let faces = faces?;
        let rows = generator.rows;
        let mut band_weights =
            Vec::with_capacity(faces.nodes.len() * rows * faces.influence.len() * faces.channels);
        for m in 0..faces.nodes.len() {
            for l in 0..rows {
                for (n, band) in faces.band.iter().enumerate() {
                    for c in band.iter() {
                        band_weights.push(c[l][m] * kappa(n, geometry.mid_radius));
                    }
                }
            }
        }
        let f = &drive.flexspline;
        let e = f.young_modulus_mpa * 1e6;
        let gmod = e / (2.0 * (1.0 + f.poisson_ratio));
        let r = geometry.mid_radius;
        let (h0, h1, l, b) = (
            f.rim_thickness_mm * 1e-3,
            f.wall_thickness_mm * 1e-3,
            f.length_mm * 1e-3,
            f.face_width_mm * 1e-3,
        );
        let torsion = ((b / 2.0) / h0 + (l - b).max(0.0) / h1) / (TAU * r.powi(3) * gmod);
        let outer = generator.outer_race_radius;
        Ok(Some(LoadedModel {
            drive: drive.clone(),
            cam_amplitude,
            face_nodes: faces.nodes,
            face_weights: faces.weights,
            face_stations: faces.stations,
            channels: faces.channels,
            face_responses: faces.responses,
            face_influence: faces.influence,
            band_weights,
            tooth_influence: faces.teeth,
            torsion,
            layer: drive.mesh.tooth_pair_stiffness_n_per_mm_um * 1e9,
            races: (outer - generator.ball_diameter, outer),
            options: SolveOptions::default(),
            wave_hat_trig: hat_trig(&generator, 0.0),
            flank_samples: FlankSamples::new(
                &geometry,
                drive.numerics.flank_samples.max(2) as usize,
            ),
            base_memo: Default::default(),
            matrices: Default::default(),
            full: Default::default(),
            geometry,
            generator,
        }))
    }

    /// How the model solves.
    pub fn options(&self) -> SolveOptions {
        self.options
    }

    /// The model solving with `options` (builder style: `LoadedModel::new(&drive)?
    /// .with_options(SolveOptions { screen_nodes: false, ..Default::default() })`).
    pub fn with_options(mut self, options: SolveOptions) -> Self {
        self.set_options(options);
        self
    }

    /// Solves with `options` from now on. A model of every harmonic built for this one
    /// ([`Self::full`]) is dropped, to be built again with them at the next need.
    pub fn set_options(&mut self, options: SolveOptions) {
        if options != self.options {
            self.options = options;
            self.full = Default::default();
        }
    }

    /// The lengths that make a node's direction components comparable in
    /// [`direction_change`]: the module (lever of a tooth moment) and the mid radius
    /// (arm of the windup), m.
    fn scales(&self) -> (f64, f64) {
        (self.drive.gears.module_mm * 1e-3, self.geometry.mid_radius)
    }

    /// Angle of bore hat 0 from the major axis at generator angle ψ, rad: the
    /// flexspline's material turns against the wave by φ_FS(ψ) − ψ, and the hats turn
    /// with it, as the teeth do. The hats are relabelled so that hat 0 stays within
    /// half a spacing of the major axis (the pattern is the same; warm starts move
    /// their hat forces onto the new hats).
    pub fn hat_offset(&self, psi: f64) -> f64 {
        if self.options.material_hats {
            let spacing = TAU / self.generator.hats as f64;
            let turn = kinematics::flexspline_turn(&self.drive, psi) - psi;
            turn - spacing * (turn / spacing).round()
        } else {
            0.0
        }
    }

    /// The hat block (`nb..nb + nh`) of a warm start's vector, moved from the hats at
    /// offset `from` to those at offset `to`: interpolated linearly between the two
    /// old hats that bracket each new one, so that the bore pressure stays where it
    /// was on the wave.
    fn move_hats(&self, v: &mut [f64], from: f64, to: f64) {
        let g = &self.generator;
        let (nb, nk, rows) = (g.balls, g.hats, g.rows);
        let nh = nk * rows;
        if v.len() < nb + nh || to == from {
            return;
        }
        let x = (to - from) / (TAU / nk as f64);
        let (whole, t) = (x.floor(), x - x.floor());
        let old = v[nb..nb + nh].to_vec();
        for (h, out) in v[nb..nb + nh].iter_mut().enumerate() {
            let (k, l) = (h / rows, h % rows);
            let j = (k as isize + whole as isize).rem_euclid(nk as isize) as usize;
            *out = (1.0 - t) * old[j * rows + l] + t * old[((j + 1) % nk) * rows + l];
        }
    }

    /// κ_n B_n[c](l, m) for n = 0 … N and each channel c, in that order: the band
    /// responses of bore row `l` on face hat `m`.
    fn band_weights(&self, m: usize, l: usize) -> &[f64] {
        let len = self.face_influence.len() * self.channels;
        let rows = self.generator.rows;
        &self.band_weights[(m * rows + l) * len..][..len]
    }

    /// The node–node influence table ([`ToothInfluence`]).
    fn tooth_influence(&self) -> &ToothInfluence {
        &self.tooth_influence
    }

    /// [`hat_trig`] for the hats at `offset`: the model's own table for the hats on
    /// the wave, a new one only for hats that ride on the material.
    fn hat_trig_at(&self, offset: f64) -> Cow<'_, [Vec<(f64, f64)>]> {
        if offset == 0.0 {
            Cow::Borrowed(&self.wave_hat_trig)
        } else {
            Cow::Owned(hat_trig(&self.generator, offset))
        }
    }

    fn setup(&self, psi: f64, rim_windup: f64) -> MeshSetup<'_> {
        MeshSetup {
            geometry: &self.geometry,
            flexspline_turn: kinematics::flexspline_turn(&self.drive, psi),
            windup: rim_windup,
            psi,
            samples: self.drive.numerics.flank_samples.max(2) as usize,
            sample_table: Some(&self.flank_samples),
        }
    }

    /// The displacement field and the rim windup for given bore-hat forces, tooth
    /// nodes with their linearisation (force directions) and forces, and output
    /// windup θ. A model of the even harmonics hands loads without the half turn to
    /// the model of every harmonic ([`Self::full`]).
    pub(crate) fn field<'a>(
        &'a self,
        (hat_forces, hat_offset): (&[f64], f64),
        lin: &[Option<Linear>],
        node_forces: &[f64],
        nodes: &[ToothNode],
        theta: f64,
    ) -> Result<(LoadedField<'a>, f64)> {
        let g = &self.generator;
        // Loads that the half turn carries onto themselves have no odd harmonics
        // (their terms at φ and φ + π cancel; computed, they are rounding).
        let half = self.paired_loads(hat_forces, lin, node_forces, nodes);
        if half.is_none() && self.parity() != Parity::All {
            let full = self.full()?;
            return full.field((hat_forces, hat_offset), lin, node_forces, nodes, theta);
        }
        let bore_loads = g.load_coefficients_with(hat_forces, hat_offset, half.is_some());
        let bore = g.flexspline.field(bore_loads);
        let harmonics = g.harmonics();
        let nz = self.face_nodes.len();
        let r = self.geometry.mid_radius;
        let ch = self.channels;
        let mut teeth = vec![vec![vec![(0.0, 0.0); nz]; ch]; harmonics + 1];
        let mut torque_teeth = 0.0;
        for ((node, l), &f) in nodes.iter().zip(lin).zip(node_forces) {
            let Some(l) = l else { continue };
            if f <= 0.0 {
                continue;
            }
            torque_teeth += f * l.windup;
            let mut trig = HarmonicTrig::new(l.angle);
            for (k, rows) in teeth.iter_mut().enumerate() {
                if half.is_some() && k % 2 == 1 {
                    continue;
                }
                let q = harmonic_loads_with(k, r, trig.at(k), l.grad, ch);
                let kk = kappa(k, r);
                for (row, (qc, qs)) in rows.iter_mut().zip(q) {
                    row[node.hat].0 += f * qc * kk;
                    row[node.hat].1 += f * qs * kk;
                }
            }
        }
        let rim = theta + self.torsion * torque_teeth;
        Ok((LoadedField::new(self, bore, teeth, half), rim))
    }

    /// The two starts of a solve at ψ (rad) under `torque` (N·m): cold, and warm from
    /// the state at ψ − `step` (itself solved cold), the way a sweep over ψ arrives.
    /// Where the contact is bistable the two land on different equilibria; the one
    /// to prefer, with the output torque a dead load, has the lower total potential
    /// Π = E − M_c θ ([`LoadedState::potential`]; docs/loaded.md, "Virtual work over
    /// the period").
    pub fn branches(&self, psi: f64, torque: f64, step: f64) -> Result<Branches> {
        let cold = self.solve(psi, torque, None)?;
        let before = self.solve(psi - step, torque, None)?;
        let warm = self.solve(psi, torque, Some(&before))?;
        Ok(Branches { cold, warm, step })
    }

    /// The local energy balance at generator angle ψ (rad) under output torque
    /// `torque` (N·m): a cold solve and its neighbours at ψ ∓ h, warm-started from it,
    /// and from them M_c (2/Z_g − dθ/dψ) + dE/dψ by central differences — what the cam
    /// torque must be if the cam's work goes into the output and the stored energy
    /// (docs/loaded.md, "The energy budget").
    pub fn local_balance(&self, psi: f64, torque: f64, h: f64) -> Result<LocalBalance> {
        let zg = self.drive.gears.teeth_flexspline as f64;
        let mid = self.solve(psi, torque, None)?;
        let before = self.solve(psi - h, torque, Some(&mid))?;
        let after = self.solve(psi + h, torque, Some(&mid))?;
        let windup_rate = (after.windup - before.windup) / (2.0 * h);
        let balance =
            torque * (2.0 / zg - windup_rate) + (after.energy - before.energy) / (2.0 * h);
        Ok(LocalBalance {
            mid,
            before,
            after,
            balance,
        })
    }

    /// Diagnostic (docs/loaded.md): the power that the hat-mean force direction misses,
    /// Σ_nodes f · [mean_k(∇g_k · u̇_k) − (mean_k ∇g_k) · (mean_k u̇_k)] over the face
    /// quadrature points k of each loaded node of `mid`, with u̇_k = du_k/dψ of the
    /// node's tooth section from the neighbouring states `a` (ψ − h) and `b` (ψ + h).
    /// The applied force does the work f ∇ḡ·dū; the hat-mean gap changes by
    /// mean(∇g·du): their difference is energy the balance does not see, N·m.
    #[doc(hidden)]
    pub fn jacobian_defect(
        &self,
        mid: &LoadedState,
        a: &LoadedState,
        b: &LoadedState,
        h: f64,
    ) -> Result<f64> {
        let (fm, rm) = self.state_field(mid)?;
        let fm = Cached::new(fm);
        let (fa, ra) = self.state_field(a)?;
        let (fb, rb) = self.state_field(b)?;
        let (sm, sa, sb) = (
            self.setup(mid.psi, rm),
            self.setup(a.psi, ra),
            self.setup(b.psi, rb),
        );
        let mut total = 0.0;
        for (&node, &f) in mid.nodes.iter().zip(&mid.node_forces) {
            if f <= 0.0 {
                continue;
            }
            let (mut gbar, mut ubar, mut gu, mut wsum) = ([0.0; 3], [0.0; 3], 0.0, 0.0);
            for (z, k) in hat_quadrature(&self.face_nodes, node.hat) {
                let [_, dw, dv, dg, _] = self.point_linearisation(&sm, &fm, node, z);
                let da = fa.at(sa.tooth_angles(node.tooth).1, z);
                let db = fb.at(sb.tooth_angles(node.tooth).1, z);
                let du = [
                    (db.w - da.w) / (2.0 * h),
                    (db.v - da.v) / (2.0 * h),
                    (db.rotation - da.rotation) / (2.0 * h),
                ];
                let grad = [dw, dv, dg];
                for i in 0..3 {
                    gbar[i] += k * grad[i];
                    ubar[i] += k * du[i];
                    gu += k * grad[i] * du[i];
                }
                wsum += k;
            }
            let mean_dot: f64 = (0..3).map(|i| gbar[i] * ubar[i]).sum::<f64>() / (wsum * wsum);
            total += f * (gu / wsum - mean_dot);
        }
        Ok(total)
    }

    /// Line load of a node, N/m.
    pub(crate) fn line_load(&self, node: ToothNode, force: f64) -> f64 {
        force / self.face_weights[node.hat]
    }

    /// Angle of tooth `k` from the major axis in a solved state, rad.
    pub(crate) fn tooth_angle(&self, state: &LoadedState, k: usize) -> f64 {
        self.setup(state.psi, state.rim_windup).tooth_angles(k).1
    }

    /// The flexspline's displacement field in a solved state.
    pub fn deformation<'a>(&'a self, state: &LoadedState) -> Result<LoadedField<'a>> {
        Ok(self.state_field(state)?.0)
    }

    /// The displacement field and the rim windup of a solved state.
    fn state_field<'a>(&'a self, state: &LoadedState) -> Result<(LoadedField<'a>, f64)> {
        let lin: Vec<Option<Linear>> = state.warm.linear.iter().map(|l| Some(*l)).collect();
        self.field(
            (&state.hat_forces, state.hat_offset()),
            &lin,
            &state.node_forces,
            &state.nodes,
            state.windup,
        )
    }
}

mod compliance;
mod faces;
mod field;
mod gaps;
mod half_turn;
mod influence;
mod linear;
mod options;
mod reuse;
mod screen;
mod solve;
mod state;
#[cfg(test)]
pub(crate) mod tests;
