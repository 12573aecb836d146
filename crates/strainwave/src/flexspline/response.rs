//! The flexspline's response to the bore pressure of the wave generator, harmonic by
//! harmonic, and the displacement field it produces (MODEL.md §4).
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
//!
//! Teeth rule: the teeth run along the axis but are interrupted around it, so they
//! add to the rim's axial membrane stiffness, A_rim = E (h_0 + h_t s_m/p_m) with h_t
//! the tooth height and s_m/p_m the tooth's share of the pitch at mid-height, and not to
//! its circumferential bending or hoop stiffness (D and the n = 0 hoop term use h_0).

use super::axisymmetric::{AxisymmetricShell, TubeBending};
use super::harmonic::{ShellEnds, ShellGeometry, ShellHarmonic, ShellSegment};
use super::hermite::{AxialLoad, BeamDeflection};
use crate::drive::{Drive, FlexsplineKind, FlexsplineModel};
use crate::error::Result;
use crate::geometry::DriveGeometry;
use crate::mesh::field::{DisplacementField, MidSurface};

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

/// Resultant ∫ q dz of a uniform or hat load.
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
        _ => 0.0,
    }
}

/// The flexspline's harmonic solvers and its unit band-load responses U_n(z),
/// n = 0..=N.
#[derive(Debug, Clone)]
pub struct FlexsplineResponse {
    systems: Vec<System>,
    responses: Vec<Response>,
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

/// Stiffnesses of the rim and the wall: (A_rim, D_rim, A_wall, D_wall).
fn stiffnesses(drive: &Drive, geometry: &DriveGeometry) -> (f64, f64, f64, f64) {
    let f = &drive.flexspline;
    let e = f.young_modulus_mpa * 1e6;
    let nu = f.poisson_ratio;
    let h0 = f.rim_thickness_mm * 1e-3;
    let h1 = f.wall_thickness_mm * 1e-3;
    let fs = &geometry.flexspline;
    let ht = fs.tip_radius - fs.root_radius;
    let mid = 0.5 * (fs.tip_radius + fs.form_radius.max(fs.root_radius));
    let share = (fs.tooth_thickness(mid) / (mid * fs.angular_pitch())).clamp(0.0, 1.0);
    let bending = |h: f64| e * h.powi(3) / (12.0 * (1.0 - nu * nu));
    (e * (h0 + ht * share), bending(h0), e * h1, bending(h1))
}

impl FlexsplineResponse {
    /// Builds the responses of a drive (`harmonics` = N).
    pub fn new(drive: &Drive, geometry: &DriveGeometry, harmonics: usize) -> Result<Self> {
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
            FlexsplineModel::Shell => {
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
                    if n <= shell_max {
                        systems.push(System::Shell(Box::new(ShellHarmonic::new(n, &geometry_n)?)));
                    } else {
                        systems.push(System::Local(1.0 / k_ring(n)));
                    }
                }
            }
        }
        let mut out = FlexsplineResponse {
            systems,
            responses: Vec::new(),
            radius: r,
            band,
            ball_plane: zb,
            length,
            face_width: b,
        };
        let unit = AxialLoad::Uniform {
            from: band.0,
            to: band.1,
            intensity: 1.0,
        };
        out.responses = (0..=harmonics)
            .map(|n| out.solve(n, &unit))
            .collect::<Result<_>>()?;
        Ok(out)
    }

    /// The response of harmonic n to an axial load shape (uniform or hat) of the
    /// generalised load per unit area q(z).
    pub fn solve(&self, n: usize, load: &AxialLoad) -> Result<Response> {
        Ok(match &self.systems[n] {
            System::Shell(h) => Response::Beam(h.solve(load)?.beam().clone()),
            System::Axisymmetric(a) => Response::Beam(a.solve(load)?),
            System::Tube(t) => Response::Beam(t.solve(load)?),
            System::Local(c) => Response::Local(*c, load.clone()),
            System::Ring(c) => Response::Uniform(c * resultant(load) / self.face_width),
        })
    }

    /// Highest harmonic N.
    pub fn harmonics(&self) -> usize {
        self.responses.len() - 1
    }

    /// U_n(z) and U_n′(z) for a unit-intensity band load.
    pub fn unit(&self, n: usize, z: f64) -> (f64, f64) {
        self.responses[n].at(z, self.length)
    }

    /// Mean of U_n over the band (Gauss–Legendre, 5 points on each of 4 pieces).
    pub fn band_mean(&self, n: usize) -> f64 {
        const X: [f64; 5] = [
            -0.906_179_845_938_664,
            -0.538_469_310_105_683,
            0.0,
            0.538_469_310_105_683,
            0.906_179_845_938_664,
        ];
        const W: [f64; 5] = [
            0.236_926_885_056_189,
            0.478_628_670_499_366,
            0.568_888_888_888_889,
            0.478_628_670_499_366,
            0.236_926_885_056_189,
        ];
        let (a, b) = self.band;
        let pieces = 4;
        let h = (b - a) / pieces as f64;
        let mut sum = 0.0;
        for p in 0..pieces {
            let c = a + (p as f64 + 0.5) * h;
            for (x, w) in X.iter().zip(W) {
                sum += w * self.unit(n, c + 0.5 * h * x).0 * 0.5 * h;
            }
        }
        sum / (b - a)
    }

    /// Radial displacement per unit total force for harmonic n, band-averaged:
    /// c_n = Ū_n/(π R B) (n ≥ 1), Ū_0/(2π R B).
    pub fn band_compliance(&self, n: usize) -> f64 {
        let w = self.band.1 - self.band.0;
        let f = if n == 0 { 2.0 } else { 1.0 };
        self.band_mean(n) / (f * std::f64::consts::PI * self.radius * w)
    }

    /// The displacement field for load coefficients `(C_n, S_n)` per unit total force
    /// (see the module docs).
    pub fn field(&self, coefficients: Vec<(f64, f64)>) -> FlexsplineField<'_> {
        FlexsplineField {
            response: self,
            coefficients,
        }
    }
}

/// The flexspline's displacement field under a given bore load.
#[derive(Debug, Clone)]
pub struct FlexsplineField<'a> {
    pub(crate) response: &'a FlexsplineResponse,
    /// (C_n, S_n) per harmonic, already divided by (π R B) or (2π R B).
    coefficients: Vec<(f64, f64)>,
}

impl FlexsplineField<'_> {
    /// Load coefficients per harmonic.
    pub fn coefficients(&self) -> &[(f64, f64)] {
        &self.coefficients
    }
}

/// Mid-surface displacement of harmonic n with load coefficients (C, S) and the
/// response U(z), U′(z), accumulated into (w, v, u, ∂w/∂φ). Semi-momentless kinematics
/// for n ≥ 1: v = (S cos nφ − C sin nφ) U/n, u = −R U′ (C cos nφ + S sin nφ)/n²;
/// n = 0 has w only.
pub fn add_harmonic(
    acc: &mut [f64; 4],
    n: usize,
    (c, s): (f64, f64),
    (un, dun): (f64, f64),
    phi: f64,
    radius: f64,
) {
    add_harmonic_sums(acc, n, [c * un, s * un, c * dun, s * dun], phi, radius);
}

/// [`add_harmonic`] for a sum of loads on one harmonic, given the sums
/// [Σ C U, Σ S U, Σ C U′, Σ S U′] (one sin/cos for all of them).
pub fn add_harmonic_sums(acc: &mut [f64; 4], n: usize, sums: [f64; 4], phi: f64, radius: f64) {
    let [cu, su, cdu, sdu] = sums;
    if n == 0 {
        acc[0] += cu;
        return;
    }
    let nf = n as f64;
    let (sn, cn) = (nf * phi).sin_cos();
    let tangential = su * cn - cu * sn;
    acc[0] += cu * cn + su * sn;
    acc[1] += tangential / nf;
    acc[2] += -radius * (cdu * cn + sdu * sn) / (nf * nf);
    acc[3] += nf * tangential;
}

/// ∂/∂φ of [`add_harmonic_sums`]: accumulates (∂w/∂φ, ∂v/∂φ, ∂u/∂φ, ∂²w/∂φ²), so that
/// [`mid_surface`] of the sums is the slope of the displacement (n = 0 adds nothing).
pub fn add_harmonic_slope(acc: &mut [f64; 4], n: usize, sums: [f64; 4], phi: f64, radius: f64) {
    if n == 0 {
        return;
    }
    let [cu, su, cdu, sdu] = sums;
    let nf = n as f64;
    let (sn, cn) = (nf * phi).sin_cos();
    let radial = cu * cn + su * sn;
    acc[0] += nf * (su * cn - cu * sn);
    acc[1] -= radial;
    acc[2] += -radius * (sdu * cn - cdu * sn) / nf;
    acc[3] -= nf * nf * radial;
}

/// The mid-surface displacement from accumulated (w, v, u, ∂w/∂φ): the rotation is
/// γ = (v − ∂w/∂φ)/R.
pub fn mid_surface(acc: [f64; 4], radius: f64) -> MidSurface {
    MidSurface {
        w: acc[0],
        v: acc[1],
        u: acc[2],
        rotation: (acc[1] - acc[3]) / radius,
    }
}

impl DisplacementField for FlexsplineField<'_> {
    fn at(&self, phi: f64, z: f64) -> MidSurface {
        let r = self.response.radius;
        let mut acc = [0.0; 4];
        for (n, &cs) in self.coefficients.iter().enumerate() {
            if cs != (0.0, 0.0) {
                add_harmonic(&mut acc, n, cs, self.response.unit(n, z), phi, r);
            }
        }
        mid_surface(acc, r)
    }
}
