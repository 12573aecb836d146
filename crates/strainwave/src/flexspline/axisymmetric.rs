//! Harmonics n = 0 and n = 1 of the flexspline, which the semi-momentless equation of
//! [`super::harmonic`] does not cover, and the torsion of the tube.
//!
//! - **n = 0, axisymmetric** (w = W(z)): the hoop is a membrane and the wall bends
//!   axially, D W'''' + (A/R²) W = q_0, with q_0 the mean radial pressure (N/m²). A is
//!   the membrane stiffness E h: the axial force is zero (free open end, no axial
//!   load), so the hoop is in uniaxial stress, N_φ = A W/R. D is used for the axial
//!   bending (E h³/(12(1 − ν²)) for a plain wall; pass a different segment for a
//!   toothed rim whose teeth stiffen the axial bending). A point force F (N, outwards)
//!   contributes the line load F/(2πR).
//! - **n = 1, tube bending** (w = W cos φ, v = −W sin φ: the section translates by W
//!   without deforming): an Euler beam of the whole tube, EI = π A R³ (= π E h R³),
//!   under the lateral line load π R q_1, q_1 = p_w − p_v (the n = 1 case of
//!   q_n = p_w − p_v/n + m (n² − 1)/(nR); the moment does no work on a rigid
//!   translation). Divided by πR this is A R² W'''' = q_1, the shell-harmonic
//!   equation with n = 1 and no foundation, so loads and W have the same units as
//!   for n ≥ 2. Zero shear strain γ = 0 makes it Euler–Bernoulli (no shear
//!   deflection). A point force (F_r, F_φ) at φ0 contributes
//!   (F_r cos φ0 − F_φ sin φ0)/(πR) to the cosine family.
//! - **torsion**: a thin tube, twist rate T/(2π R³ G h).

use super::harmonic::{ShellEnds, ShellGeometry, ShellSegment};
use super::hermite::{AxialLoad, BeamDeflection, BeamMesh, BeamPiece, BeamSystem, EndCondition};
use crate::error::{Error, Result};
use std::f64::consts::PI;

fn validated_pieces(
    radius: f64,
    segments: &[ShellSegment],
    coefficients: impl Fn(&ShellSegment) -> (f64, f64),
) -> Result<BeamMesh> {
    ShellGeometry {
        radius,
        segments: segments.to_vec(),
        ends: ShellEnds::Pipe,
    }
    .validate()?;
    let pieces: Vec<BeamPiece> = segments
        .iter()
        .map(|s| {
            let (ei, k) = coefficients(s);
            BeamPiece {
                length: s.length,
                stiffness: ei,
                foundation: k,
                elements: s.elements,
            }
        })
        .collect();
    BeamMesh::from_pieces(&pieces)
}

/// The condition at z = L: a cup's diaphragm clamps the wall, a pipe's end is free.
fn far_end(ends: ShellEnds) -> EndCondition {
    match ends {
        ShellEnds::Cup => EndCondition::Clamped,
        ShellEnds::Pipe => EndCondition::Free,
    }
}

/// Harmonic n = 0: D W'''' + (A/R²) W = q_0, open end free.
#[derive(Debug, Clone, PartialEq)]
pub struct AxisymmetricShell {
    radius: f64,
    system: BeamSystem,
}

impl AxisymmetricShell {
    /// Builds and factorises; `far_end` is the condition at z = L (a cup's diaphragm:
    /// `Clamped` if it is stiff against rotation of the wall, `Pinned` if not; a pipe:
    /// `Free`).
    pub fn new(radius: f64, segments: &[ShellSegment], far_end: EndCondition) -> Result<Self> {
        let mesh = validated_pieces(radius, segments, |s| {
            (
                s.bending_stiffness,
                s.membrane_stiffness / (radius * radius),
            )
        })?;
        let system = BeamSystem::new(mesh, EndCondition::Free, far_end)?;
        Ok(AxisymmetricShell { radius, system })
    }

    /// From a shell geometry: a cup clamped at the diaphragm, a pipe free.
    pub fn for_geometry(geometry: &ShellGeometry) -> Result<Self> {
        Self::new(geometry.radius, &geometry.segments, far_end(geometry.ends))
    }

    /// The beam system.
    pub fn system(&self) -> &BeamSystem {
        &self.system
    }

    /// Decay rate β = (A/(4 D R²))^{1/4} of a segment, 1/m.
    pub fn decay_rate(&self, segment: &ShellSegment) -> f64 {
        (segment.membrane_stiffness / (4.0 * segment.bending_stiffness * self.radius.powi(2)))
            .powf(0.25)
    }

    /// W(z) under a distribution of the mean pressure q_0 (N/m², line loads N/m).
    pub fn solve(&self, load: &AxialLoad) -> Result<BeamDeflection> {
        self.system.solve(load)
    }

    /// Line load (N/m) of a radial point force (N, outwards) in harmonic 0.
    pub fn point_force_load(&self, radial: f64) -> f64 {
        radial / (2.0 * PI * self.radius)
    }

    /// Hoop membrane force N_φ = A W/R, N/m (tension positive).
    pub fn hoop_force(&self, d: &BeamDeflection, z: f64) -> Result<f64> {
        let (_, k) = d.coefficients(z)?;
        // k = A/R² ⇒ A/R = k R.
        Ok(k * self.radius * d.value(z)?)
    }

    /// Axial bending moment M_z = −D W'', N·m/m (the sign of the beam convention:
    /// positive when it makes W'' negative).
    pub fn axial_moment(&self, d: &BeamDeflection, z: f64) -> Result<f64> {
        let (ei, _) = d.coefficients(z)?;
        Ok(-ei * d.curvature(z)?)
    }
}

/// Harmonic n = 1: the tube as an Euler beam, A R² W'''' = q_1 (π A R³ W'''' = π R q_1).
#[derive(Debug, Clone, PartialEq)]
pub struct TubeBending {
    radius: f64,
    system: BeamSystem,
}

impl TubeBending {
    /// Builds and factorises; `far_end` at z = L (`Clamped` for a cup on its output
    /// support). The open end is free. A pipe left free at both ends is refused
    /// (`ends`): it has rigid-body modes; support it (e.g. `Clamped` where it is
    /// mounted).
    pub fn new(radius: f64, segments: &[ShellSegment], far_end: EndCondition) -> Result<Self> {
        let mesh = validated_pieces(radius, segments, |s| {
            (s.membrane_stiffness * radius * radius, 0.0)
        })?;
        let system = BeamSystem::new(mesh, EndCondition::Free, far_end).map_err(|_| {
            Error::invalid(
                "flexspline.kind",
                format!("{far_end:?}"),
                "the tube (harmonic 1) needs a support that stops translation and tilt",
            )
        })?;
        Ok(TubeBending { radius, system })
    }

    /// From a shell geometry: a cup clamped at the diaphragm; a pipe is refused.
    pub fn for_geometry(geometry: &ShellGeometry) -> Result<Self> {
        Self::new(geometry.radius, &geometry.segments, far_end(geometry.ends))
    }

    /// The beam system.
    pub fn system(&self) -> &BeamSystem {
        &self.system
    }

    /// W(z), the lateral displacement of the section along φ = 0, under a
    /// distribution of q_1 = p_w − p_v (N/m², line loads N/m).
    pub fn solve(&self, load: &AxialLoad) -> Result<BeamDeflection> {
        self.system.solve(load)
    }

    /// Bending moment of the tube M = π A R³ W'' (N·m), the usual beam moment with W''
    /// as curvature.
    pub fn bending_moment(&self, d: &BeamDeflection, z: f64) -> Result<f64> {
        let (ei, _) = d.coefficients(z)?;
        Ok(PI * self.radius * ei * d.curvature(z)?)
    }
}

/// Twist (rad) at `z_obs` relative to the diaphragm (z = L) of a cup under a unit
/// torque (N·m) about the axis applied at `z_load`: ∫ ds/(2π R³ G h(s)) from
/// max(z_obs, z_load) to L. `shear_stiffness[i]` is G h of segment i, N/m
/// (E h/(2(1 + ν)) for a plain wall).
pub fn torsion_compliance(
    geometry: &ShellGeometry,
    shear_stiffness: &[f64],
    z_obs: f64,
    z_load: f64,
) -> Result<f64> {
    geometry.validate()?;
    if geometry.ends != ShellEnds::Cup {
        return Err(Error::invalid(
            "flexspline.kind",
            format!("{:?}", geometry.ends),
            "torsion needs the diaphragm of a cup to react the torque",
        ));
    }
    if shear_stiffness.len() != geometry.segments.len() {
        return Err(Error::invalid(
            "flexspline.shear_stiffness",
            shear_stiffness.len(),
            format!("needs one value per segment ({})", geometry.segments.len()),
        ));
    }
    let len = geometry.length();
    for (key, z) in [("flexspline.z_obs", z_obs), ("flexspline.z_load", z_load)] {
        if !z.is_finite() || z < 0.0 || z > len * (1.0 + 1e-9) {
            return Err(Error::invalid(
                key,
                z,
                format!("must lie on the axis, 0 ≤ z ≤ {len} m"),
            ));
        }
    }
    let start = z_obs.max(z_load);
    let r3 = geometry.radius.powi(3);
    let mut z0: f64 = 0.0;
    let mut twist = 0.0;
    for (i, (s, &gh)) in geometry.segments.iter().zip(shear_stiffness).enumerate() {
        if !gh.is_finite() || gh <= 0.0 {
            return Err(Error::invalid(
                &format!("flexspline.shear_stiffness[{i}]"),
                gh,
                "must be positive",
            ));
        }
        let (a, b) = (z0.max(start), z0 + s.length);
        if b > a {
            twist += (b - a) / (2.0 * PI * r3 * gh);
        }
        z0 += s.length;
    }
    Ok(twist)
}

#[cfg(test)]
mod tests {
    use super::*;

    const E: f64 = 2.1e11;
    const NU: f64 = 0.3;
    const R: f64 = 0.08;

    #[test]
    fn axisymmetric_end_load_matches_hetenyi() {
        let seg = ShellSegment::isotropic(0.2, 1.5e-3, E, NU, 200);
        let sh = AxisymmetricShell::new(R, &[seg], EndCondition::Clamped).unwrap();
        let beta = sh.decay_rate(&seg);
        assert!(beta * 0.2 > 15.0);
        let k = seg.membrane_stiffness / (R * R);
        let d = sh.solve(&AxialLoad::unit_point(0.0)).unwrap();
        let w0 = 2.0 * beta / k;
        assert!((d.value(0.0).unwrap() - w0).abs() < 1e-6 * w0);
        let z = 1.0 / beta;
        let expect = w0 * (-1.0f64).exp() * 1.0f64.cos();
        assert!((d.value(z).unwrap() - expect).abs() < 1e-5 * w0);
        // Hoop force at the end: N_φ = A W/R.
        let nphi = sh.hoop_force(&d, 0.0).unwrap();
        assert!((nphi - seg.membrane_stiffness * w0 / R).abs() < 1e-6 * nphi.abs());
    }

    #[test]
    fn axisymmetric_uniform_pressure_on_pipe() {
        // Long pipe, uniform pressure: W = q R²/A exactly (no end effect when free).
        let seg = ShellSegment::isotropic(0.1, 1.5e-3, E, NU, 7);
        let sh = AxisymmetricShell::new(R, &[seg], EndCondition::Free).unwrap();
        let d = sh
            .solve(&AxialLoad::Uniform {
                from: 0.0,
                to: 0.1,
                intensity: 1e5,
            })
            .unwrap();
        let expect = 1e5 * R * R / seg.membrane_stiffness;
        assert!((d.value(0.037).unwrap() - expect).abs() < 1e-9 * expect);
    }

    #[test]
    fn tube_cantilever_is_exact() {
        // Two segments; the tip deflection of a cantilever with a tip force F:
        // q_1 = F/(πR) as a line load; W(0) = F L³/(3 π A R³) for a uniform tube.
        let seg = ShellSegment::isotropic(0.12, 1.0e-3, E, NU, 3);
        let tube = TubeBending::new(R, &[seg, seg], EndCondition::Clamped).unwrap();
        let f = 100.0;
        let d = tube
            .solve(&AxialLoad::Point {
                z: 0.0,
                force: f / (PI * R),
            })
            .unwrap();
        let l: f64 = 0.24;
        let expect = f * l.powi(3) / (3.0 * PI * seg.membrane_stiffness * R.powi(3));
        assert!((d.value(0.0).unwrap() - expect).abs() < 1e-12 * expect);
        // Moment at the root: F L.
        let m = tube.bending_moment(&d, l).unwrap();
        assert!((m - f * l).abs() < 1e-9 * f * l, "{m}");
        let g = ShellGeometry {
            radius: R,
            segments: vec![seg],
            ends: ShellEnds::Pipe,
        };
        assert_eq!(
            TubeBending::for_geometry(&g).unwrap_err().key(),
            Some("flexspline.kind")
        );
    }

    #[test]
    fn torsion_of_two_segments() {
        let g = ShellGeometry {
            radius: R,
            segments: vec![
                ShellSegment::isotropic(0.03, 2e-3, E, NU, 1),
                ShellSegment::isotropic(0.09, 1e-3, E, NU, 1),
            ],
            ends: ShellEnds::Cup,
        };
        let gh = [E / 2.6 * 2e-3, E / 2.6 * 1e-3];
        let c = torsion_compliance(&g, &gh, 0.0, 0.01).unwrap();
        let expect = (0.02 / gh[0] + 0.09 / gh[1]) / (2.0 * PI * R.powi(3));
        assert!((c - expect).abs() < 1e-12 * expect);
        // Symmetric in its arguments (it depends on the max only).
        assert_eq!(c, torsion_compliance(&g, &gh, 0.01, 0.0).unwrap());
    }
}
