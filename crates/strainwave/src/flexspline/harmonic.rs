//! One Fourier harmonic n ≥ 2 of the semi-momentless cylindrical shell: a beam on an
//! elastic foundation along the axis (derivation and sign conventions in
//! [`super`]).
//!
//! ```text
//!     (A R²/n⁴) W'''' + (D (n² − 1)²/R⁴) W = q_n(z),
//!     q_n = p_w − p_v/n + m (n² − 1)/(n R),
//! ```
//!
//! A = membrane (axial) stiffness, N/m; D = circumferential bending stiffness, N·m;
//! q_n, p_w, p_v in N/m² and m in N/m (a moment per unit area); W in m. A line load
//! P (N/m of circumference) at z0 is q_n = P δ(z − z0).
//!
//! [`ShellHarmonic`] assembles and factorises once; every load after that is one
//! O(DOFs) solve.

use super::hermite::{AxialLoad, BeamDeflection, BeamMesh, BeamPiece, BeamSystem, EndCondition};
use crate::checks::positive;
use crate::error::{Error, Result};

/// How the flexspline ends at z = L (z = 0 is always the open, free end).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShellEnds {
    /// A cup: the diaphragm keeps the section round (w = v = 0 ⇒ W = 0) and leaves the
    /// axial displacement free (N_z = 0 ⇒ W'' = 0, natural): a simple support.
    Cup,
    /// A pipe: both ends free (N_z = 0 and N_zφ = 0 ⇒ W'' = W''' = 0, natural).
    Pipe,
}

/// One axial segment of the shell with constant stiffness.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShellSegment {
    /// Axial length, m.
    pub length: f64,
    /// Axial membrane stiffness A = N_z/ε_z, N/m (E h for a plain wall; see the module
    /// docs for why not E h/(1 − ν²)).
    pub membrane_stiffness: f64,
    /// Circumferential bending stiffness D = M_φ/κ_φ, N·m (E h³/(12(1 − ν²))).
    pub bending_stiffness: f64,
    /// Number of Hermite elements on the segment, ≥ 1.
    pub elements: usize,
}

impl ShellSegment {
    /// A plain isotropic wall of thickness `thickness`: A = E h, D = E h³/(12(1 − ν²)).
    pub fn isotropic(
        length: f64,
        thickness: f64,
        youngs_modulus: f64,
        poisson_ratio: f64,
        elements: usize,
    ) -> Self {
        let (h, e, nu) = (thickness, youngs_modulus, poisson_ratio);
        ShellSegment {
            length,
            membrane_stiffness: e * h,
            bending_stiffness: e * h * h * h / (12.0 * (1.0 - nu * nu)),
            elements,
        }
    }
}

/// The shell: mid-surface radius and segments from the open end (z = 0) to the
/// diaphragm or the far end (z = L). For a flexspline: the toothed rim first, then the
/// smooth wall.
#[derive(Debug, Clone, PartialEq)]
pub struct ShellGeometry {
    /// Mid-surface radius R, m.
    pub radius: f64,
    /// Segments in order of increasing z.
    pub segments: Vec<ShellSegment>,
    /// End conditions.
    pub ends: ShellEnds,
}

fn check_harmonic(n: usize) -> Result<()> {
    if n < 2 {
        Err(Error::invalid(
            "flexspline.harmonic",
            n,
            "a shell harmonic needs n ≥ 2 (n = 0 and n = 1 are in flexspline::axisymmetric)",
        ))
    } else {
        Ok(())
    }
}

impl ShellGeometry {
    /// Total length L, m.
    pub fn length(&self) -> f64 {
        self.segments.iter().map(|s| s.length).sum()
    }

    /// Checks radius, segments, stiffnesses and element counts; errors name
    /// `flexspline.radius`, `flexspline.segments[i].<field>`.
    pub fn validate(&self) -> Result<()> {
        positive("flexspline.radius", self.radius)?;
        if self.segments.is_empty() {
            return Err(Error::invalid(
                "flexspline.segments",
                "[]",
                "needs at least one segment",
            ));
        }
        for (i, s) in self.segments.iter().enumerate() {
            positive(&format!("flexspline.segments[{i}].length"), s.length)?;
            positive(
                &format!("flexspline.segments[{i}].membrane_stiffness"),
                s.membrane_stiffness,
            )?;
            positive(
                &format!("flexspline.segments[{i}].bending_stiffness"),
                s.bending_stiffness,
            )?;
            if s.elements == 0 {
                return Err(Error::invalid(
                    &format!("flexspline.segments[{i}].elements"),
                    0,
                    "needs at least one element",
                ));
            }
        }
        Ok(())
    }

    /// The segment holding z (the one on the right at a boundary).
    pub fn segment_at(&self, z: f64) -> usize {
        let mut z0 = 0.0;
        for (i, s) in self.segments.iter().enumerate() {
            z0 += s.length;
            if z < z0 {
                return i;
            }
        }
        self.segments.len() - 1
    }
}

/// Axial "beam" stiffness of harmonic n: A R²/n⁴, N·m.
pub(crate) fn axial_stiffness(n: usize, radius: f64, membrane_stiffness: f64) -> f64 {
    let n4 = (n as f64).powi(4);
    membrane_stiffness * radius * radius / n4
}

/// Foundation modulus of harmonic n: D (n² − 1)²/R⁴, N/m³.
pub(crate) fn foundation_modulus(n: usize, radius: f64, bending_stiffness: f64) -> f64 {
    let m = (n * n) as f64 - 1.0;
    bending_stiffness * m * m / radius.powi(4)
}

/// The ring special case (no axial variation, a uniform load per unit width):
/// W = q R⁴/(D (n² − 1)²). `load` is q_n in N/m²; the result in m. (A ring of width b
/// under a line load P cos nφ per unit circumference has q = P/b.)
pub fn ring_deflection(n: usize, radius: f64, bending_stiffness: f64, load: f64) -> Result<f64> {
    check_harmonic(n)?;
    positive("flexspline.radius", radius)?;
    positive("flexspline.bending_stiffness", bending_stiffness)?;
    Ok(load / foundation_modulus(n, radius, bending_stiffness))
}

/// Harmonic n of a concentrated force at angle `angle` (rad) and axial position z0:
/// a radial force `radial` (N, outwards), a tangential force `tangential` (N, along
/// +φ) and a moment `moment` about the axial line (N·m, positive with θ). Returns
/// (P_cos, P_sin), the generalised line loads (N/m) of the cosine family
/// (w = W cos nφ, v = −(W/n) sin nφ) and the sine family (w = W sin nφ,
/// v = (W/n) cos nφ), to be used as `AxialLoad::Point { z: z0, force: P }`:
///
/// ```text
///   P_cos = [F_r cos nφ0 − (F_φ/n) sin nφ0 + M (n² − 1)/(nR) sin nφ0] / (πR),
///   P_sin = [F_r sin nφ0 + (F_φ/n) cos nφ0 − M (n² − 1)/(nR) cos nφ0] / (πR).
/// ```
///
/// The bracket is the work of the force on the unit mode (W = 1) at φ0; dividing by
/// πR (= ∫cos² nφ R dφ) makes it a load of the harmonic equation.
pub fn point_force_load(
    n: usize,
    radius: f64,
    angle: f64,
    radial: f64,
    tangential: f64,
    moment: f64,
) -> Result<(f64, f64)> {
    check_harmonic(n)?;
    positive("flexspline.radius", radius)?;
    let nf = n as f64;
    let (s, c) = (nf * angle).sin_cos();
    let rot = (nf * nf - 1.0) / (nf * radius);
    let scale = 1.0 / (std::f64::consts::PI * radius);
    let p_cos = radial * c - tangential / nf * s + moment * rot * s;
    let p_sin = radial * s + tangential / nf * c - moment * rot * c;
    Ok((p_cos * scale, p_sin * scale))
}

/// One shell harmonic n ≥ 2, assembled and factorised.
#[derive(Debug, Clone, PartialEq)]
pub struct ShellHarmonic {
    n: usize,
    geometry: ShellGeometry,
    system: BeamSystem,
}

impl ShellHarmonic {
    /// Builds and factorises harmonic `n` of the shell.
    pub fn new(n: usize, geometry: &ShellGeometry) -> Result<Self> {
        check_harmonic(n)?;
        geometry.validate()?;
        let r = geometry.radius;
        let pieces: Vec<BeamPiece> = geometry
            .segments
            .iter()
            .map(|s| BeamPiece {
                length: s.length,
                stiffness: axial_stiffness(n, r, s.membrane_stiffness),
                foundation: foundation_modulus(n, r, s.bending_stiffness),
                elements: s.elements,
            })
            .collect();
        let mesh = BeamMesh::from_pieces(&pieces)?;
        let far = match geometry.ends {
            ShellEnds::Cup => EndCondition::Pinned,
            ShellEnds::Pipe => EndCondition::Free,
        };
        let system = BeamSystem::new(mesh, EndCondition::Free, far).map_err(|_| {
            Error::invalid(
                "flexspline.kind",
                format!("{:?}", geometry.ends),
                "singular shell harmonic",
            )
        })?;
        Ok(ShellHarmonic {
            n,
            geometry: geometry.clone(),
            system,
        })
    }

    /// The harmonic number n.
    pub fn harmonic(&self) -> usize {
        self.n
    }

    /// The geometry.
    pub fn geometry(&self) -> &ShellGeometry {
        &self.geometry
    }

    /// The underlying beam system (mesh, factorisation).
    pub fn system(&self) -> &BeamSystem {
        &self.system
    }

    /// A R²/n⁴ of segment `segment`, N·m.
    pub fn axial_stiffness(&self, segment: usize) -> f64 {
        axial_stiffness(
            self.n,
            self.geometry.radius,
            self.geometry.segments[segment].membrane_stiffness,
        )
    }

    /// D (n² − 1)²/R⁴ of segment `segment`, N/m³.
    pub fn foundation_modulus(&self, segment: usize) -> f64 {
        foundation_modulus(
            self.n,
            self.geometry.radius,
            self.geometry.segments[segment].bending_stiffness,
        )
    }

    /// Decay rate β = (k/(4 EI))^{1/4} of segment `segment`, 1/m: the solution
    /// oscillates and decays like e^{−βz} cos βz. Elements should be shorter than
    /// about 1/(2β) where the load varies.
    pub fn decay_rate(&self, segment: usize) -> f64 {
        (self.foundation_modulus(segment) / (4.0 * self.axial_stiffness(segment))).powf(0.25)
    }

    /// The generalised load q_n = p_w − p_v/n + m (n² − 1)/(nR) from the harmonic
    /// amplitudes of the radial pressure p_w, the tangential traction p_v (N/m²) and
    /// the distributed moment m (N/m) about the axial line, all of the same family
    /// (cosine: p_w cos nφ, p_v sin nφ, m sin nφ; sine: p_w sin nφ, −p_v cos nφ,
    /// −m cos nφ). The same combination turns line loads (N/m, N/m, N) into a line
    /// load.
    pub fn generalised_load(&self, radial: f64, tangential: f64, moment: f64) -> f64 {
        let nf = self.n as f64;
        radial - tangential / nf + moment * (nf * nf - 1.0) / (nf * self.geometry.radius)
    }

    /// Consistent load vector of an axial load distribution of q_n.
    pub fn load_vector(&self, load: &AxialLoad) -> Result<Vec<f64>> {
        self.system.load_vector(load)
    }

    /// W(z) under a load distribution of q_n.
    pub fn solve(&self, load: &AxialLoad) -> Result<ShellDeflection> {
        Ok(self.wrap(self.system.solve(load)?))
    }

    /// W(z) under a consistent load vector (e.g. a sum of [`Self::load_vector`]s).
    pub fn solve_vector(&self, f: &[f64]) -> Result<ShellDeflection> {
        Ok(self.wrap(self.system.solve_vector(f)?))
    }

    fn wrap(&self, beam: BeamDeflection) -> ShellDeflection {
        ShellDeflection {
            n: self.n,
            radius: self.geometry.radius,
            beam,
        }
    }

    /// Influence coefficient: W at `z_obs` due to a unit line load harmonic
    /// (q_n = 1 N/m · δ(z − z_load)), m per N/m. Symmetric in its arguments.
    pub fn influence(&self, z_obs: f64, z_load: f64) -> Result<f64> {
        self.system.mesh().locate(z_obs, "flexspline.z_obs")?;
        self.system
            .solve(&AxialLoad::unit_point(z_load))?
            .value(z_obs)
    }

    /// Influence matrix `G[i][j]` = W(`z_obs[i]`) due to a unit line load at `z_load[j]`; one
    /// solve per load.
    pub fn influence_matrix(&self, z_obs: &[f64], z_load: &[f64]) -> Result<Vec<Vec<f64>>> {
        let cols = z_load
            .iter()
            .map(|&z| self.system.solve(&AxialLoad::unit_point(z)))
            .collect::<Result<Vec<_>>>()?;
        z_obs
            .iter()
            .map(|&z| cols.iter().map(|c| c.value(z)).collect())
            .collect()
    }

    /// Bubnov–Galerkin compliance `C[i][j]` = ∫ φ_i W_j dz, with W_j the deflection under
    /// the load φ_j: the loads are their own weights (hats, points, …). Symmetric.
    pub fn galerkin_matrix(&self, loads: &[AxialLoad]) -> Result<Vec<Vec<f64>>> {
        let f = loads
            .iter()
            .map(|l| self.system.load_vector(l))
            .collect::<Result<Vec<_>>>()?;
        self.system.compliance_matrix(&f)
    }
}

/// A solved harmonic: W(z) with w = W cos nφ (or sin nφ), and the fields that follow.
#[derive(Debug, Clone, PartialEq)]
pub struct ShellDeflection {
    n: usize,
    radius: f64,
    beam: BeamDeflection,
}

impl ShellDeflection {
    /// The beam solution (DOFs, derivatives, energy).
    pub fn beam(&self) -> &BeamDeflection {
        &self.beam
    }

    /// W(z), radial amplitude, m (outwards).
    pub fn w(&self, z: f64) -> Result<f64> {
        self.beam.value(z)
    }

    /// W'(z).
    pub fn slope(&self, z: f64) -> Result<f64> {
        self.beam.slope(z)
    }

    /// W''(z) (piecewise linear; from the element on the right of a node).
    pub fn curvature(&self, z: f64) -> Result<f64> {
        self.beam.curvature(z)
    }

    /// Tangential amplitude V = −W/n, m (v = V sin nφ in the cosine family).
    pub fn v(&self, z: f64) -> Result<f64> {
        Ok(-self.beam.value(z)? / self.n as f64)
    }

    /// Axial amplitude U = −R W'/n², m (u = U cos nφ, positive towards z = L).
    pub fn u(&self, z: f64) -> Result<f64> {
        let nf = self.n as f64;
        Ok(-self.radius * self.beam.slope(z)? / (nf * nf))
    }

    /// Axial membrane force amplitude N_z = A ε_z = −A R W''/n² (N/m, tension
    /// positive; N_z cos nφ).
    pub fn axial_force(&self, z: f64) -> Result<f64> {
        let (ei, _) = self.beam.coefficients(z)?;
        let nf = self.n as f64;
        // A R W''/n² = (EI n⁴/R²) R W''/n² = EI n² W''/R.
        Ok(-ei * nf * nf * self.beam.curvature(z)? / self.radius)
    }

    /// Rotation of the normal about the axial line, Θ = W (n² − 1)/(nR) (rad;
    /// θ = Θ sin nφ in the cosine family).
    pub fn rotation(&self, z: f64) -> Result<f64> {
        let nf = self.n as f64;
        Ok(self.beam.value(z)? * (nf * nf - 1.0) / (nf * self.radius))
    }

    /// Hoop bending moment amplitude M_φ = D κ_φ = D (n² − 1) W/R² (N·m/m; M_φ cos nφ),
    /// positive where the hoop curvature increases (the outer fibre is compressed).
    pub fn hoop_moment(&self, z: f64) -> Result<f64> {
        let (_, k) = self.beam.coefficients(z)?;
        let nf = self.n as f64;
        // D = k R⁴/(n² − 1)² ⇒ D (n² − 1)/R² = k R²/(n² − 1).
        Ok(k * self.radius * self.radius / (nf * nf - 1.0) * self.beam.value(z)?)
    }

    /// Strain energy per harmonic equation, ½ ∫ (EI W''² + k W²) dz (multiply by πR
    /// for the shell's energy in J).
    pub fn strain_energy(&self) -> f64 {
        self.beam.strain_energy()
    }

    /// Work ∫ q W dz of a consistent load vector on this deflection.
    pub fn work(&self, f: &[f64]) -> f64 {
        self.beam.work(f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    const E: f64 = 2.1e11;
    const NU: f64 = 0.3;
    const R: f64 = 0.08;

    fn steel(length: f64, h: f64, ne: usize) -> ShellSegment {
        ShellSegment::isotropic(length, h, E, NU, ne)
    }

    fn uniform_shell(n: usize, length: f64, ne: usize, ends: ShellEnds) -> ShellHarmonic {
        let g = ShellGeometry {
            radius: R,
            segments: vec![steel(length, 1.5e-3, ne)],
            ends,
        };
        ShellHarmonic::new(n, &g).unwrap()
    }

    fn flexspline(ne_rim: usize, ne_wall: usize, ends: ShellEnds) -> ShellHarmonic {
        let g = ShellGeometry {
            radius: R,
            segments: vec![steel(0.03, 2.5e-3, ne_rim), steel(0.09, 1.0e-3, ne_wall)],
            ends,
        };
        ShellHarmonic::new(2, &g).unwrap()
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn end_load_on_long_shell_matches_hetenyi() {
        // n = 6: β ≈ 23.7 /m, βL ≈ 24, so the far end does not matter.
        let h = uniform_shell(6, 1.0, 200, ShellEnds::Cup);
        let (k, beta) = (h.foundation_modulus(0), h.decay_rate(0));
        assert!(beta * 1.0 > 20.0);
        let p = 1.0e3;
        let d = h.solve(&AxialLoad::Point { z: 0.0, force: p }).unwrap();
        let w0 = 2.0 * p * beta / k;
        assert!(
            rel(d.w(0.0).unwrap(), w0) < 1e-6,
            "{} vs {w0}",
            d.w(0.0).unwrap()
        );
        for bz in [0.25, 0.5, 1.0, 1.5, 2.0, 3.0] {
            let z = bz / beta;
            let expect = w0 * (-bz).exp() * bz.cos();
            let got = d.w(z).unwrap();
            assert!(
                (got - expect).abs() < 1e-5 * w0,
                "βz = {bz}: {got} vs {expect}"
            );
        }
        // Slope at the end: W'(0) = −2Pβ²/k.
        let s0 = -2.0 * p * beta * beta / k;
        assert!(rel(d.slope(0.0).unwrap(), s0) < 1e-4);
    }

    #[test]
    fn middle_load_on_long_shell_matches_hetenyi() {
        let h = uniform_shell(6, 1.0, 200, ShellEnds::Pipe);
        let (k, beta) = (h.foundation_modulus(0), h.decay_rate(0));
        let d = h.solve(&AxialLoad::Point { z: 0.5, force: 1.0 }).unwrap();
        let w0 = beta / (2.0 * k);
        assert!(rel(d.w(0.5).unwrap(), w0) < 1e-6);
        for bx in [0.5, 1.0, 2.0] {
            let x = bx / beta;
            let expect = w0 * (-bx).exp() * (bx.cos() + bx.sin());
            for z in [0.5 - x, 0.5 + x] {
                assert!((d.w(z).unwrap() - expect).abs() < 1e-5 * w0);
            }
        }
    }

    #[test]
    fn refinement_converges_at_fourth_order() {
        // End load, βL ≈ 24: error of W(0) against Hetényi for N, 2N, 4N elements.
        let mut errs = Vec::new();
        for ne in [24, 48, 96] {
            let h = uniform_shell(6, 1.0, ne, ShellEnds::Pipe);
            let (k, beta) = (h.foundation_modulus(0), h.decay_rate(0));
            let d = h.solve(&AxialLoad::unit_point(0.0)).unwrap();
            errs.push(rel(d.w(0.0).unwrap(), 2.0 * beta / k));
        }
        assert!(errs[0] < 0.05, "{errs:?}");
        assert!(errs[1] < errs[0] / 8.0, "{errs:?}");
        assert!(errs[2] < errs[1] / 8.0, "{errs:?}");
    }

    #[test]
    fn influence_is_symmetric() {
        let h = flexspline(8, 16, ShellEnds::Cup);
        let zs = [0.0, 0.0071, 0.015, 0.03, 0.047, 0.1133];
        let g = h.influence_matrix(&zs, &zs).unwrap();
        for i in 0..zs.len() {
            for j in 0..zs.len() {
                let (a, b) = (g[i][j], g[j][i]);
                assert!(
                    (a - b).abs() <= 1e-10 * g[0][0].abs(),
                    "{i},{j}: {a} vs {b}"
                );
            }
            assert!(g[i][i] > 0.0);
        }
        assert_eq!(h.influence(0.047, 0.0071).unwrap(), g[4][1]);
        let hats = [
            AxialLoad::unit_hat(0.0, 0.0, 0.01),
            AxialLoad::unit_hat(0.0, 0.01, 0.02),
            AxialLoad::unit_hat(0.013, 0.025, 0.03),
        ];
        let c = h.galerkin_matrix(&hats).unwrap();
        for (i, row) in c.iter().enumerate() {
            for (j, cij) in row.iter().enumerate() {
                assert!((cij - c[j][i]).abs() <= 1e-10 * row[i].abs());
            }
        }
    }

    #[test]
    fn cup_and_free_end_conditions() {
        let mut curv = Vec::new();
        for ne in [4, 8, 16] {
            let h = flexspline(ne, 2 * ne, ShellEnds::Cup);
            let len = h.geometry().length();
            let d = h.solve(&AxialLoad::unit_hat(0.005, 0.015, 0.025)).unwrap();
            assert_eq!(d.w(len).unwrap(), 0.0);
            assert!(d.slope(len).unwrap() != 0.0, "the diaphragm does not clamp");
            // Scale of W'': its value at the middle of the rim.
            let scale = d.curvature(0.015).unwrap().abs();
            curv.push((
                d.curvature(0.0).unwrap().abs() / scale,
                d.curvature(len).unwrap().abs() / scale,
            ));
        }
        for w in curv.windows(2) {
            assert!(w[1].0 < w[0].0 && w[1].1 < w[0].1, "{curv:?}");
        }
        assert!(curv[2].0 < 1e-2 && curv[2].1 < 1e-2, "{curv:?}");
    }

    #[test]
    fn uniform_load_on_pipe_is_the_ring() {
        let g = ShellGeometry {
            radius: R,
            segments: vec![steel(0.03, 1.5e-3, 5), steel(0.07, 1.5e-3, 9)],
            ends: ShellEnds::Pipe,
        };
        let h = ShellHarmonic::new(3, &g).unwrap();
        let q = 2.0e4;
        let d = h
            .solve(&AxialLoad::Uniform {
                from: 0.0,
                to: 0.1,
                intensity: q,
            })
            .unwrap();
        let ring = ring_deflection(3, R, g.segments[0].bending_stiffness, q).unwrap();
        for z in [0.0, 0.013, 0.03, 0.061, 0.1] {
            assert!(
                rel(d.w(z).unwrap(), ring) < 1e-9,
                "{} vs {ring}",
                d.w(z).unwrap()
            );
            assert!(d.slope(z).unwrap().abs() < 1e-9 * ring / 0.1);
        }
        // Ring formula itself: W = q R⁴/(D (n² − 1)²).
        let dd = g.segments[0].bending_stiffness;
        assert!(rel(ring, q * R.powi(4) / (dd * 64.0)) < 1e-14);
    }

    #[test]
    fn strain_energy_is_half_the_work() {
        let h = flexspline(6, 12, ShellEnds::Cup);
        let load = AxialLoad::unit_hat(0.004, 0.02, 0.03);
        let f = h.load_vector(&load).unwrap();
        let d = h.solve_vector(&f).unwrap();
        // Energy by Gauss quadrature of the fields, independent of the matrices.
        let nodes = h.system().mesh().nodes().to_vec();
        let g = [
            (0.5 - 0.5 * (3.0f64 / 5.0).sqrt(), 5.0 / 18.0),
            (0.5, 8.0 / 18.0),
            (0.5 + 0.5 * (3.0f64 / 5.0).sqrt(), 5.0 / 18.0),
        ];
        let mut u = 0.0;
        for w in nodes.windows(2) {
            let l = w[1] - w[0];
            for (x, wg) in g {
                let z = w[0] + x * l;
                let (ei, k) = d.beam().coefficients(z).unwrap();
                let (ww, c) = (d.w(z).unwrap(), d.curvature(z).unwrap());
                u += 0.5 * wg * l * (ei * c * c + k * ww * ww);
            }
        }
        let work = d.work(&f);
        // The quadrature of W² (degree 6) with 3 points is not exact: 1e-6.
        assert!(rel(u, 0.5 * work) < 1e-6, "{u} vs {}", 0.5 * work);
        assert!(
            rel(d.strain_energy(), 0.5 * work) < 1e-12,
            "{}",
            rel(d.strain_energy(), 0.5 * work)
        );
        // The work of the hat equals ∫ q W dz by quadrature.
        let direct: f64 = (0..400)
            .map(|i| {
                let z = 0.004 + (i as f64 + 0.5) * 0.026 / 400.0;
                let q = if z < 0.02 {
                    (z - 0.004) / 0.016
                } else {
                    (0.03 - z) / 0.01
                };
                q * d.w(z).unwrap() * 0.026 / 400.0
            })
            .sum();
        assert!(rel(direct, work) < 1e-4);
    }

    #[test]
    fn derived_fields() {
        let h = flexspline(4, 8, ShellEnds::Cup);
        let d = h.solve(&AxialLoad::unit_point(0.0)).unwrap();
        let z = 0.05;
        let (w, s, c) = (
            d.w(z).unwrap(),
            d.slope(z).unwrap(),
            d.curvature(z).unwrap(),
        );
        assert_eq!(d.v(z).unwrap(), -w / 2.0);
        assert_eq!(d.u(z).unwrap(), -R * s / 4.0);
        assert_eq!(d.rotation(z).unwrap(), w * 3.0 / (2.0 * R));
        let seg = h.geometry().segments[1];
        let nz = -seg.membrane_stiffness * R * c / 4.0;
        assert!(rel(d.axial_force(z).unwrap(), nz) < 1e-12);
        let m = seg.bending_stiffness * 3.0 * w / (R * R);
        assert!(rel(d.hoop_moment(z).unwrap(), m) < 1e-12);
        // An outward load moves the open end outwards; the n = 2 cup cones.
        assert!(d.w(0.0).unwrap() > d.w(0.06).unwrap());
        assert!(d.w(0.06).unwrap() > 0.0);
    }

    #[test]
    fn point_force_harmonics_rotate_consistently() {
        // The response to a force at φ0 is the response to the same force at 0 turned
        // by φ0: (A, B) → (A cos nφ0 − B sin nφ0, A sin nφ0 + B cos nφ0).
        let n = 3;
        let (fr, ft, m) = (2.0, -0.7, 0.013);
        let (a, b) = point_force_load(n, R, 0.0, fr, ft, m).unwrap();
        for phi0 in [0.3, 1.1, 2.9] {
            let (s, c) = ((n as f64) * phi0).sin_cos();
            let (pc, ps) = point_force_load(n, R, phi0, fr, ft, m).unwrap();
            assert!((pc - (a * c - b * s)).abs() < 1e-12);
            assert!((ps - (a * s + b * c)).abs() < 1e-12);
        }
        // A radial force at φ0 = 0: F/(πR) in the cosine family only.
        let (pc, ps) = point_force_load(n, R, 0.0, 1.0, 0.0, 0.0).unwrap();
        assert!(rel(pc, 1.0 / (PI * R)) < 1e-14 && ps == 0.0);
        // The same combination as generalised_load for the cosine family at nφ0 = π/2.
        let h = uniform_shell(n, 0.1, 2, ShellEnds::Cup);
        let phi0 = PI / (2.0 * n as f64);
        let (pc, _) = point_force_load(n, R, phi0, 0.0, ft, m).unwrap();
        assert!(rel(pc, h.generalised_load(0.0, ft, m) / (PI * R)) < 1e-12);
    }

    #[test]
    fn inputs_are_validated() {
        let good = ShellGeometry {
            radius: R,
            segments: vec![steel(0.1, 1e-3, 4)],
            ends: ShellEnds::Cup,
        };
        let key = |n: usize, g: &ShellGeometry| {
            ShellHarmonic::new(n, g)
                .unwrap_err()
                .key()
                .map(str::to_string)
        };
        assert_eq!(key(1, &good).as_deref(), Some("flexspline.harmonic"));
        let mut g = good.clone();
        g.radius = -1.0;
        assert_eq!(key(2, &g).as_deref(), Some("flexspline.radius"));
        let mut g = good.clone();
        g.segments.push(steel(0.0, 1e-3, 2));
        assert_eq!(key(2, &g).as_deref(), Some("flexspline.segments[1].length"));
        let mut g = good.clone();
        g.segments[0].elements = 0;
        assert_eq!(
            key(2, &g).as_deref(),
            Some("flexspline.segments[0].elements")
        );
        let mut g = good.clone();
        g.segments[0].bending_stiffness = f64::NAN;
        assert_eq!(
            key(2, &g).as_deref(),
            Some("flexspline.segments[0].bending_stiffness")
        );
        let mut g = good.clone();
        g.segments[0].membrane_stiffness = 0.0;
        assert_eq!(
            key(2, &g).as_deref(),
            Some("flexspline.segments[0].membrane_stiffness")
        );
        g.segments.clear();
        assert_eq!(key(2, &g).as_deref(), Some("flexspline.segments"));
        let h = ShellHarmonic::new(2, &good).unwrap();
        assert_eq!(
            h.influence(0.2, 0.0).unwrap_err().key(),
            Some("flexspline.z_obs")
        );
        assert_eq!(h.influence(0.0, -0.1).unwrap_err().key(), Some("load.z"));
        assert!(ring_deflection(1, R, 1.0, 1.0).is_err());
    }

    #[test]
    fn soft_foundation_stays_accurate_on_fine_meshes() {
        // n = 2 cup: βL ≈ 0.3, k ≪ EI/l⁴. Without splitting off the linear mode the
        // rounding of K_b + K_f gave 1e-6 at 160 elements and 9 % at 1280.
        let w0 = |ne: usize| {
            let h = flexspline(ne / 4, 3 * ne / 4, ShellEnds::Cup);
            let d = h.solve(&AxialLoad::unit_hat(0.0, 0.015, 0.03)).unwrap();
            let f = h
                .load_vector(&AxialLoad::unit_hat(0.0, 0.015, 0.03))
                .unwrap();
            assert!(rel(d.strain_energy(), 0.5 * d.work(&f)) < 1e-9);
            d.w(0.0).unwrap()
        };
        let (coarse, fine) = (w0(80), w0(1280));
        assert!(rel(fine, coarse) < 1e-8, "{fine} vs {coarse}");
        // The cup cones: W is nearly linear, W(L/2) ≈ W(0)/2.
        let h = flexspline(20, 60, ShellEnds::Cup);
        let d = h.solve(&AxialLoad::unit_hat(0.0, 0.015, 0.03)).unwrap();
        assert!(rel(d.w(0.06).unwrap(), 0.5 * d.w(0.0).unwrap()) < 1e-3);
    }
}
