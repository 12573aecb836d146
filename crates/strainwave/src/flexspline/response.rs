//! The flexspline's response to the bore pressure of the wave generator, harmonic by
//! harmonic, and the displacement field it produces (docs/model.md §4).
//!
//! The bearing presses on the bore over its width B, centred at z_b. A unit radial
//! force at angle θ′ spread uniformly over that band is the pressure
//! q(φ, z) = δ(φ − θ′)/(R B) on the band, whose harmonics are
//! q_0 = 1/(2π R B) and q_n = cos n(φ − θ′)/(π R B). Each harmonic is solved once for
//! a unit-intensity band load, U_n(z); the radial displacement is then
//! w(φ, z) = Σ_n U_n(z) [C_n cos nφ + S_n sin nφ] for load coefficients C_n, S_n.
//!
//! - n ≥ 2 up to `numerics.shell_harmonics`: the semi-momentless shell
//!   ([`ShellHarmonic`]); above it the theory is out of range (the neglected axial
//!   bending of the wall matters once n⁴h²/(12(1−ν²)R²) ≈ 1, n ≈ 14 for drive 1) and the
//!   short axial decay length makes the load felt locally: U_n = 1/k_n on the band,
//!   with k_n = D(n² − 1)²/R⁴ (the ring per unit width).
//! - n = 0: the axisymmetric shell (hoop membrane and axial bending).
//! - n = 1: bending of the tube, clamped at the diaphragm (the output support).
//! - The `ring` model: every harmonic is the plane ring of the face width: W is uniform
//!   along the axis and set by the resultant of the load, W = ∫q dz/(b k_n).
//! - The `revolution` model: every harmonic n = 0..=N is the general shell of
//!   revolution ([`super::revolution`]) on the meridian rim – wall – diaphragm, with
//!   U, V, W solved independently (no semi-momentless kinematics and no "felt
//!   locally" rule); n = 1 of a pipe is held by the teeth, as above.
//!
//! # Channels
//!
//! A load on harmonic n acts on the normal displacement (p_w cos nφ) or on the
//! circumferential one (p_v sin nφ). In the semi-momentless and ring models the two
//! are one generalised load, q_n = p_w − p_v/n, and a response carries W alone (V and
//! U follow from it); in the `revolution` model each channel has its own response
//! ([`FlexsplineResponse::folds_tangential`]).
//!
//! Teeth rule: the teeth run along the axis but are interrupted around it, so they
//! add to the rim's axial membrane stiffness, A_rim = E (h_0 + h_t s_m/p_m) with h_t
//! the tooth height and s_m/p_m the tooth's share of the pitch at mid-height, and not to
//! its circumferential bending or hoop stiffness (D and the n = 0 hoop term use h_0).

use rayon::prelude::*;
use std::sync::Arc;

use super::axisymmetric::{AxisymmetricShell, TubeBending};
use super::harmonic::{ShellEnds, ShellGeometry, ShellHarmonic, ShellSegment};
use super::hermite::{AxialLoad, BeamDeflection};
use super::parity::Parity;
use super::revolution::element::Section;
use super::revolution::{
    Amplitudes, Channel, Dof, Meridian, RevolutionDeflection, RevolutionHarmonic, Segment,
};
use super::series::FlexsplineField;
use crate::drive::{Diaphragm, DriveSpec, FlexsplineKind, FlexsplineModel, TeethRule};
use crate::error::Result;
use crate::geometry::DriveGeometry;

/// The solver of one harmonic along the axis.
#[derive(Debug, Clone)]
enum System {
    /// n ≥ 2: the semi-momentless shell.
    Shell(Box<ShellHarmonic>),
    /// n = 0: the axisymmetric shell.
    Axisymmetric(Box<AxisymmetricShell>),
    /// n = 1: the tube bending.
    Tube(Box<TubeBending>),
    /// Felt locally: W(z) = c q(z).
    Local(f64),
    /// The plane ring of the face width: W = c ∫q dz / b at every z.
    Ring(f64),
    /// The general shell of revolution.
    Revolution(Box<RevolutionHarmonic>),
}

/// The response of one harmonic to one axial load shape.
#[derive(Debug, Clone)]
pub enum Response {
    /// A beam solution along z.
    Beam(BeamDeflection),
    /// Local: W(z) = c q(z) for the load's intensity q(z).
    Local(f64, AxialLoad),
    /// Uniform: W = c everywhere.
    Uniform(f64),
    /// The shell of revolution: W, V and U each solved.
    Revolution(Box<RevolutionDeflection>),
}

impl Response {
    /// W(z) and W′(z).
    pub fn at(&self, z: f64, length: f64) -> (f64, f64) {
        match self {
            Response::Beam(d) => match d.derivatives(z.clamp(0.0, length)) {
                Ok(v) => (v[0], v[1]),
                Err(_) => (0.0, 0.0),
            },
            Response::Local(c, load) => (c * intensity(load, z), 0.0),
            Response::Uniform(c) => (*c, 0.0),
            Response::Revolution(d) => {
                let a = d.at(z.clamp(0.0, length));
                (a.w, a.dw)
            }
        }
    }

    /// The amplitudes W, V, U of harmonic n at z (cosine family: w = W cos nφ,
    /// v = V sin nφ, u = U cos nφ). Without a V and U of their own (the semi-momentless
    /// and ring responses) they follow from W: V = −W/n, U = −R W′/n² for n ≥ 1, and
    /// V = U = 0 for n = 0 (module docs of [`super`]).
    pub fn amplitudes(&self, n: usize, z: f64, length: f64, radius: f64) -> Amplitudes {
        if let Response::Revolution(d) = self {
            return d.at(z.clamp(0.0, length));
        }
        let (w, dw) = self.at(z, length);
        if n == 0 {
            return Amplitudes {
                w,
                dw,
                ..Amplitudes::default()
            };
        }
        let nf = n as f64;
        Amplitudes {
            w,
            dw,
            v: -w / nf,
            u: -radius * dw / (nf * nf),
        }
    }
}

/// Intensity of a uniform or hat load at z.
fn intensity(load: &AxialLoad, z: f64) -> f64 {
    match load {
        AxialLoad::Uniform {
            from,
            to,
            intensity,
        } if z >= *from && z <= *to => *intensity,
        AxialLoad::Uniform { .. } => 0.0,
        AxialLoad::Hat {
            left,
            peak,
            right,
            intensity,
        } => {
            if z < *left || z > *right {
                0.0
            } else if z <= *peak {
                if peak > left {
                    intensity * (z - left) / (peak - left)
                } else {
                    *intensity
                }
            } else if right > peak {
                intensity * (right - z) / (right - peak)
            } else {
                *intensity
            }
        }
        _ => 0.0,
    }
}

/// The load times `k`.
fn scaled(load: &AxialLoad, k: f64) -> AxialLoad {
    match load.clone() {
        AxialLoad::Point { z, force } => AxialLoad::Point {
            z,
            force: k * force,
        },
        AxialLoad::Uniform {
            from,
            to,
            intensity,
        } => AxialLoad::Uniform {
            from,
            to,
            intensity: k * intensity,
        },
        AxialLoad::Hat {
            left,
            peak,
            right,
            intensity,
        } => AxialLoad::Hat {
            left,
            peak,
            right,
            intensity: k * intensity,
        },
        AxialLoad::PiecewiseLinear(p) => {
            AxialLoad::PiecewiseLinear(p.into_iter().map(|(z, q)| (z, k * q)).collect())
        }
    }
}

/// Resultant ∫ q dz of a load (a point load's force).
fn resultant(load: &AxialLoad) -> f64 {
    match load {
        AxialLoad::Uniform {
            from,
            to,
            intensity,
        } => intensity * (to - from),
        AxialLoad::Hat {
            left,
            right,
            intensity,
            ..
        } => 0.5 * intensity * (right - left),
        AxialLoad::Point { force, .. } => *force,
        AxialLoad::PiecewiseLinear(points) => points
            .windows(2)
            .map(|w| 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0))
            .sum(),
    }
}

/// One row of the bore pressure across the bearing width: the axial shape
/// N_l(z)/∫N_l (unit resultant) and its Galerkin quadrature (points z and weights
/// N_l(z) dz/∫N_l, summing to 1).
#[derive(Debug, Clone)]
pub struct BoreRow {
    /// The load shape, unit resultant along z (1/m).
    pub load: AxialLoad,
    /// Quadrature of the row's weighted mean.
    pub quadrature: Vec<(f64, f64)>,
    /// Lever of the row about the ball plane, the weighted mean of z − z_b, m.
    pub arm: f64,
}

/// The rows of bore hats across the bearing width: `numerics.bore_width_hats`, but at
/// most two on a plane ring. A ring does not vary along the axis, so the bore gap
/// across the width is the outer ring's twist, linear in z, and two edge rows carry
/// every pressure it can tell apart; with more, the rows' compliance is singular
/// (paper-1 on the ring with five rows: the Newton step diverged).
pub fn row_count(drive: &DriveSpec) -> usize {
    let rows = drive.numerics.bore_width_hats.max(1) as usize;
    if drive.flexspline.model == FlexsplineModel::Ring {
        rows.min(2)
    } else {
        rows
    }
}

/// The rows of the bore pressure across the bearing width `band` (`numerics.
/// bore_width_hats` = L): L = 1 is a pressure uniform across the width; L ≥ 2 Courant
/// hats on L equally spaced nodes from edge to edge (so that both edges are nodes).
pub fn bore_rows(band: (f64, f64), rows: usize, ball_plane: f64) -> Vec<BoreRow> {
    let (a, b) = band;
    let gauss = |lo: f64, hi: f64, shape: &dyn Fn(f64) -> f64, out: &mut Vec<(f64, f64)>| {
        for (x, w) in GAUSS5_UNIT {
            let z = lo + x * (hi - lo);
            out.push((z, w * (hi - lo) * shape(z)));
        }
    };
    let finish = |load: AxialLoad, mut q: Vec<(f64, f64)>| {
        let total: f64 = q.iter().map(|p| p.1).sum();
        for p in &mut q {
            p.1 /= total;
        }
        let arm = q.iter().map(|&(z, w)| w * (z - ball_plane)).sum();
        BoreRow {
            load,
            quadrature: q,
            arm,
        }
    };
    if rows <= 1 {
        let mut q = Vec::new();
        for p in 0..4 {
            let (lo, hi) = (
                a + (b - a) * p as f64 / 4.0,
                a + (b - a) * (p + 1) as f64 / 4.0,
            );
            gauss(lo, hi, &|_| 1.0, &mut q);
        }
        let load = AxialLoad::Uniform {
            from: a,
            to: b,
            intensity: 1.0 / (b - a),
        };
        return vec![finish(load, q)];
    }
    let dz = (b - a) / (rows - 1) as f64;
    let node = |l: usize| a + dz * l as f64;
    (0..rows)
        .map(|l| {
            let (left, peak, right) = (
                node(l.saturating_sub(1)),
                node(l),
                node((l + 1).min(rows - 1)),
            );
            let mut q = Vec::new();
            if peak > left {
                gauss(left, peak, &|z| (z - left) / (peak - left), &mut q);
            }
            if right > peak {
                gauss(peak, right, &|z| (right - z) / (right - peak), &mut q);
            }
            let area = 0.5 * (right - left);
            let load = AxialLoad::Hat {
                left,
                peak,
                right,
                intensity: 1.0 / area,
            };
            finish(load, q)
        })
        .collect()
}

/// Gauss–Legendre points and weights on [0, 1].
const GAUSS5_UNIT: [(f64, f64); 5] = super::revolution::element::GAUSS5;

/// The flexspline's harmonic solvers and the responses U_n,l(z) to each bore row's
/// unit resultant, n = 0..=N.
#[derive(Debug, Clone)]
pub struct FlexsplineResponse {
    systems: Vec<System>,
    /// The harmonics resolved; the others answer every load with zero.
    parity: Parity,
    /// [n][l]: the response of harmonic n to bore row l.
    responses: Vec<Vec<Response>>,
    /// The bore rows across the bearing width.
    pub rows: Vec<BoreRow>,
    /// Mid-surface radius R, m.
    pub radius: f64,
    /// Band: (start, end) in z, m.
    pub band: (f64, f64),
    /// Ball row plane z_b, m.
    pub ball_plane: f64,
    /// Length of the flexspline, m.
    pub length: f64,
    /// Face width b, m.
    pub face_width: f64,
}

/// The teeth's addition to the rim's axial membrane stiffness, E h_t s_m/p_m (N/m), or
/// 0 for a bare rim (`flexspline.teeth_rule = "none"`).
fn teeth_stiffness(drive: &DriveSpec, geometry: &DriveGeometry) -> f64 {
    if drive.flexspline.teeth_rule == TeethRule::None {
        return 0.0;
    }
    let fs = &geometry.flexspline;
    let ht = fs.tip_radius - fs.root_radius;
    let mid = 0.5 * (fs.tip_radius + fs.form_radius.max(fs.root_radius));
    let share = (fs.tooth_thickness(mid) / (mid * fs.angular_pitch())).clamp(0.0, 1.0);
    drive.flexspline.young_modulus_mpa * 1e6 * ht * share
}

/// Stiffnesses of the rim and the wall: (A_rim, D_rim, A_wall, D_wall).
fn stiffnesses(drive: &DriveSpec, geometry: &DriveGeometry) -> (f64, f64, f64, f64) {
    let f = &drive.flexspline;
    let e = f.young_modulus_mpa * 1e6;
    let nu = f.poisson_ratio;
    let h0 = f.rim_thickness_mm * 1e-3;
    let h1 = f.wall_thickness_mm * 1e-3;
    let bending = |h: f64| e * h.powi(3) / (12.0 * (1.0 - nu * nu));
    (
        e * h0 + teeth_stiffness(drive, geometry),
        bending(h0),
        e * h1,
        bending(h1),
    )
}

/// The meridian of the `revolution` model: the rim from the open end (cut at the ball
/// plane, so that a node sits there), the wall to the diaphragm and, for a `plate`
/// diaphragm, the annular plate down to the hub; `numerics.axial_elements` elements
/// on each of the rim, the wall and the plate.
fn meridian(drive: &DriveSpec, geometry: &DriveGeometry) -> Result<Meridian> {
    let f = &drive.flexspline;
    let (e, nu) = (f.young_modulus_mpa * 1e6, f.poisson_ratio);
    let r = geometry.mid_radius;
    let (b, length, zb) = (
        f.face_width_mm * 1e-3,
        f.length_mm * 1e-3,
        f.bearing_position_mm * 1e-3,
    );
    let per = drive.numerics.axial_elements.max(1) as usize;
    let rim = Section::isotropic(
        e,
        nu,
        f.rim_thickness_mm * 1e-3,
        teeth_stiffness(drive, geometry),
    );
    let wall = Section::isotropic(e, nu, f.wall_thickness_mm * 1e-3, 0.0);
    let share = |len: f64, of: f64| ((per as f64 * len / of).round() as usize).max(1);
    let mut segments = Vec::new();
    let mut cuts = vec![zb.min(b), b];
    if zb > b {
        cuts = vec![b, zb];
    }
    let mut at = 0.0;
    for &c in &cuts {
        if c > at + 1e-9 {
            let (section, of) = if c <= b + 1e-12 {
                (rim, b)
            } else {
                (wall, length - b)
            };
            segments.push(Segment {
                to: (r, c),
                section,
                elements: share(c - at, of),
            });
            at = c;
        }
    }
    if length > at + 1e-9 {
        segments.push(Segment {
            to: (r, length),
            section: wall,
            elements: share(length - at, (length - b).max(length - at)),
        });
    }
    if f.kind == FlexsplineKind::Cup && f.diaphragm == Diaphragm::Plate {
        segments.push(Segment {
            to: (f.hub_diameter_mm * 0.5e-3, length),
            section: Section::isotropic(e, nu, f.diaphragm_thickness_mm * 1e-3, 0.0),
            elements: per,
        });
    }
    Meridian::new((r, 0.0), &segments)
}

/// The supports of harmonic n on the `revolution` meridian: a round-section cup end
/// holds u_r and v (all of u_r, u_z, v, χ for n ≤ 1, as the other models clamp n = 0, 1
/// there); a plate is clamped at the hub; a pipe is free (n = 0 keeps u_z = 0 at the
/// open end, which only removes the axial rigid motion).
fn revolution_holds(drive: &DriveSpec, m: &Meridian, n: usize) -> Vec<(usize, Dof)> {
    let f = &drive.flexspline;
    let last = m.nodes().len() - 1;
    let all = [Dof::Radial, Dof::Axial, Dof::Circumferential, Dof::Rotation];
    match (f.kind, f.diaphragm) {
        (FlexsplineKind::Pipe, _) => {
            if n == 0 {
                vec![(0, Dof::Axial)]
            } else {
                vec![]
            }
        }
        (FlexsplineKind::Cup, Diaphragm::Plate) => all.iter().map(|&d| (last, d)).collect(),
        (FlexsplineKind::Cup, Diaphragm::RoundSection) => {
            if n <= 1 {
                all.iter().map(|&d| (last, d)).collect()
            } else {
                vec![(last, Dof::Radial), (last, Dof::Circumferential)]
            }
        }
    }
}

impl FlexsplineResponse {
    /// Builds the responses of a drive (`harmonics` = N), every harmonic resolved.
    pub fn new(drive: &DriveSpec, geometry: &DriveGeometry, harmonics: usize) -> Result<Self> {
        Self::with_parity(drive, geometry, harmonics, Parity::All)
    }

    /// [`Self::new`] resolving the harmonics of `parity`; the others are felt nowhere
    /// (a zero response, as n = 1 of a pipe).
    pub fn with_parity(
        drive: &DriveSpec,
        geometry: &DriveGeometry,
        harmonics: usize,
        parity: Parity,
    ) -> Result<Self> {
        let f = &drive.flexspline;
        let r = geometry.mid_radius;
        let b = f.face_width_mm * 1e-3;
        let length = f.length_mm * 1e-3;
        let zb = f.bearing_position_mm * 1e-3;
        let half = drive.bearing.width_mm * 0.5e-3;
        let band = (zb - half, zb + half);
        let (a_rim, d_rim, a_wall, d_wall) = stiffnesses(drive, geometry);
        let e = f.young_modulus_mpa * 1e6;
        let h0 = f.rim_thickness_mm * 1e-3;
        let elements = drive.numerics.axial_elements.max(1) as usize;
        let k_ring = |n: usize| d_rim * ((n * n) as f64 - 1.0).powi(2) / r.powi(4);
        let mut systems = Vec::with_capacity(harmonics + 1);
        match f.model {
            FlexsplineModel::Ring => {
                systems.push(System::Ring(r * r / (e * h0)));
                systems.push(System::Ring(0.0));
                for n in 2..=harmonics {
                    systems.push(System::Ring(1.0 / k_ring(n)));
                }
            }
            FlexsplineModel::Revolution => {
                let m = Arc::new(meridian(drive, geometry)?);
                // Each harmonic's shell is its own system: built in parallel (rayon),
                // in order.
                systems = (0..=harmonics)
                    .into_par_iter()
                    .map(|n| {
                        if !parity.keeps(n) {
                            return Ok(System::Local(0.0));
                        }
                        if n == 1 && f.kind == FlexsplineKind::Pipe {
                            // A pipe has no support against n = 1: it is held by the teeth.
                            return Ok(System::Local(0.0));
                        }
                        let holds = revolution_holds(drive, &m, n);
                        Ok(System::Revolution(Box::new(RevolutionHarmonic::new(
                            n,
                            Arc::clone(&m),
                            &holds,
                        )?)))
                    })
                    .collect::<Result<_>>()?;
            }
            FlexsplineModel::SemiMomentless => {
                let mut segments = vec![ShellSegment {
                    length: b,
                    membrane_stiffness: a_rim,
                    bending_stiffness: d_rim,
                    elements,
                }];
                if length > b * (1.0 + 1e-9) {
                    segments.push(ShellSegment {
                        length: length - b,
                        membrane_stiffness: a_wall,
                        bending_stiffness: d_wall,
                        elements,
                    });
                }
                let ends = match f.kind {
                    FlexsplineKind::Cup => ShellEnds::Cup,
                    FlexsplineKind::Pipe => ShellEnds::Pipe,
                };
                let geometry_n = ShellGeometry {
                    radius: r,
                    segments: segments.clone(),
                    ends,
                };
                // n = 0: hoop membrane of the bare rim (teeth do not carry hoop stress).
                let mut hoop = segments.clone();
                hoop[0].membrane_stiffness = e * h0;
                systems.push(System::Axisymmetric(Box::new(
                    AxisymmetricShell::for_geometry(&ShellGeometry {
                        radius: r,
                        segments: hoop,
                        ends,
                    })?,
                )));
                systems.push(match ends {
                    ShellEnds::Cup => {
                        System::Tube(Box::new(TubeBending::for_geometry(&geometry_n)?))
                    }
                    // A pipe has no support against n = 1: it is held by the teeth.
                    ShellEnds::Pipe => System::Local(0.0),
                });
                let shell_max = (drive.numerics.shell_harmonics.max(2) as usize).min(harmonics);
                for n in 2..=harmonics {
                    if n <= shell_max && parity.keeps(n) {
                        systems.push(System::Shell(Box::new(ShellHarmonic::new(n, &geometry_n)?)));
                    } else {
                        systems.push(System::Local(1.0 / k_ring(n)));
                    }
                }
            }
        }
        if parity != Parity::All {
            for (n, system) in systems.iter_mut().enumerate() {
                if !parity.keeps(n) {
                    *system = System::Local(0.0);
                }
            }
        }
        let mut out = FlexsplineResponse {
            systems,
            parity,
            responses: Vec::new(),
            rows: bore_rows(band, row_count(drive), zb),
            radius: r,
            band,
            ball_plane: zb,
            length,
            face_width: b,
        };
        let loads: Vec<(&AxialLoad, Channel)> = out
            .rows
            .iter()
            .map(|row| (&row.load, Channel::Normal))
            .collect();
        let responses = out.solve_channels_all(&loads)?;
        out.responses = responses;
        Ok(out)
    }

    /// The response of harmonic n to an axial load shape (uniform, hat or point) of the
    /// normal load per unit area q(z) (the generalised load of a model that folds the
    /// channels).
    pub fn solve(&self, n: usize, load: &AxialLoad) -> Result<Response> {
        self.solve_channel(n, load, Channel::Normal)
    }

    /// The response of harmonic n to an axial load on `channel`. A model that folds the
    /// tangential channel into the normal one ([`Self::folds_tangential`]) answers a
    /// circumferential load p_v with the response to q = −p_v/n (zero for n = 0).
    pub fn solve_channel(&self, n: usize, load: &AxialLoad, channel: Channel) -> Result<Response> {
        if let System::Revolution(h) = &self.systems[n] {
            return Ok(Response::Revolution(Box::new(h.solve(load, channel)?)));
        }
        let load = match channel {
            Channel::Normal => load.clone(),
            Channel::Circumferential if n == 0 => scaled(load, 0.0),
            Channel::Circumferential => scaled(load, -1.0 / n as f64),
        };
        let load = &load;
        Ok(match &self.systems[n] {
            System::Shell(h) => Response::Beam(h.solve(load)?.beam().clone()),
            System::Axisymmetric(a) => Response::Beam(a.solve(load)?),
            System::Tube(t) => Response::Beam(t.solve(load)?),
            System::Local(c) => Response::Local(*c, load.clone()),
            System::Ring(c) => Response::Uniform(c * resultant(load) / self.face_width),
            System::Revolution(_) => unreachable!("answered above"),
        })
    }

    /// [`Self::solve_channel`] for several loads of harmonic n; a shell of revolution
    /// solves them in one pass ([`RevolutionHarmonic::solve_many`]), with the same
    /// responses.
    pub fn solve_channels(
        &self,
        n: usize,
        loads: &[(&AxialLoad, Channel)],
    ) -> Result<Vec<Response>> {
        if let System::Revolution(h) = &self.systems[n] {
            return Ok(h
                .solve_many(loads)?
                .into_iter()
                .map(|d| Response::Revolution(Box::new(d)))
                .collect());
        }
        loads
            .iter()
            .map(|&(load, channel)| self.solve_channel(n, load, channel))
            .collect()
    }

    /// [`Self::solve_channels`] for every harmonic n = 0 … N, in parallel (rayon), in
    /// order. Harmonics n ≥ 1 of a shell of revolution on one meridian take the load
    /// vectors built once for the first of them
    /// ([`RevolutionHarmonic::load_vectors`]): the same responses, bit for bit.
    pub fn solve_channels_all(
        &self,
        loads: &[(&AxialLoad, Channel)],
    ) -> Result<Vec<Vec<Response>>> {
        let first = self.systems.iter().skip(1).find_map(|s| match s {
            System::Revolution(h) => Some(h),
            _ => None,
        });
        let shared = first.map(|h| h.load_vectors(loads)).transpose()?;
        (0..self.systems.len())
            .into_par_iter()
            .map(|n| match (&self.systems[n], first, &shared) {
                (System::Revolution(h), Some(f), Some(vectors))
                    if n >= 1 && Arc::ptr_eq(h.meridian(), f.meridian()) =>
                {
                    let vectors: Vec<&[f64]> = vectors.iter().map(Vec::as_slice).collect();
                    Ok(h.solve_vectors(&vectors)
                        .into_iter()
                        .map(|d| Response::Revolution(Box::new(d)))
                        .collect())
                }
                _ => self.solve_channels(n, loads),
            })
            .collect()
    }

    /// The harmonics this model resolves; the others answer every load with zero.
    pub fn parity(&self) -> Parity {
        self.parity
    }

    /// True if the model answers a circumferential load as the generalised normal load
    /// −p_v/n (semi-momentless and ring), false if the channels are independent
    /// (`revolution`).
    pub fn folds_tangential(&self) -> bool {
        !self
            .systems
            .iter()
            .any(|s| matches!(s, System::Revolution(_)))
    }

    /// Highest harmonic N.
    pub fn harmonics(&self) -> usize {
        self.responses.len() - 1
    }

    /// The response of harmonic n to bore row l's unit resultant.
    pub fn row_response(&self, n: usize, l: usize) -> &Response {
        &self.responses[n][l]
    }

    /// The amplitudes W, V, U of harmonic n at z under bore row l's unit resultant.
    pub fn row_amplitudes(&self, n: usize, l: usize, z: f64) -> Amplitudes {
        self.responses[n][l].amplitudes(n, z, self.length, self.radius)
    }

    /// The weighted mean over bore row l of f(z).
    pub fn row_mean(&self, l: usize, f: &dyn Fn(f64) -> f64) -> f64 {
        self.rows[l].quadrature.iter().map(|&(z, w)| w * f(z)).sum()
    }

    /// The bore compliance of harmonic n between the rows, per unit force: the mean over
    /// row l of W under a unit force on row l′ spread as that row around a unit
    /// circumferential harmonic, c_n(l, l′) = mean_l(W_n,l′)/(πR) (2πR for n = 0),
    /// symmetrised (Maxwell–Betti holds to the quadrature).
    pub fn bore_compliance(&self, n: usize) -> Vec<Vec<f64>> {
        let rows = self.rows.len();
        let f = if n == 0 { 2.0 } else { 1.0 } * std::f64::consts::PI * self.radius;
        let mut c = vec![vec![0.0; rows]; rows];
        for (l, row) in c.iter_mut().enumerate() {
            for (lp, v) in row.iter_mut().enumerate() {
                *v = self.row_mean(l, &|z| self.responses[n][lp].at(z, self.length).0) / f;
            }
        }
        let mut sym = c.clone();
        for (l, row) in sym.iter_mut().enumerate() {
            for (lp, v) in row.iter_mut().enumerate() {
                *v = 0.5 * (c[l][lp] + c[lp][l]);
            }
        }
        sym
    }

    /// The displacement field for load coefficients `(C_n, S_n)` of each bore row,
    /// `[n][l]`, per unit resultant of the row (see the module docs).
    pub fn field(&self, coefficients: Vec<Vec<(f64, f64)>>) -> FlexsplineField<'_> {
        FlexsplineField::new(self, coefficients)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The responses of [`FlexsplineResponse::solve_channels_all`], whose harmonics
    /// n ≥ 1 share the first one's load vectors, are each harmonic's own
    /// [`FlexsplineResponse::solve_channels`], bit for bit: paper-1's face hats on both
    /// channels and a bore row, on the shell of revolution (the default, which shares)
    /// and the semi-momentless shell (which does not), amplitudes along the cup.
    #[test]
    fn shared_load_vectors_give_each_harmonics_own_responses() {
        for model in ["revolution", "semi-momentless"] {
            let set = [format!("flexspline.model={model}")];
            let drive = crate::presets::find("paper-1")
                .unwrap()
                .load(&set)
                .unwrap()
                .drive;
            let geometry = DriveGeometry::new(&drive);
            let fs = FlexsplineResponse::new(&drive, &geometry, 12).unwrap();
            let b = fs.face_width;
            let hats = [
                AxialLoad::unit_hat(0.0, 0.0, 0.5 * b),
                AxialLoad::unit_hat(0.25 * b, 0.5 * b, 0.75 * b),
            ];
            let mut loads: Vec<(&AxialLoad, Channel)> = Vec::new();
            for channel in [Channel::Normal, Channel::Circumferential] {
                loads.extend(hats.iter().map(|h| (h, channel)));
            }
            loads.push((&fs.rows[0].load, Channel::Normal));
            let all = fs.solve_channels_all(&loads).unwrap();
            assert_eq!(all.len(), 13);
            for (n, responses) in all.iter().enumerate() {
                let own = fs.solve_channels(n, &loads).unwrap();
                for (a, o) in responses.iter().zip(&own) {
                    for i in 0..=10 {
                        let z = fs.length * i as f64 / 10.0;
                        let (x, y) = (
                            a.amplitudes(n, z, fs.length, fs.radius),
                            o.amplitudes(n, z, fs.length, fs.radius),
                        );
                        assert!(
                            x.w.to_bits() == y.w.to_bits()
                                && x.v.to_bits() == y.v.to_bits()
                                && x.u.to_bits() == y.u.to_bits(),
                            "{model}, n = {n}, z = {z}"
                        );
                    }
                }
            }
        }
    }
}
