//! Cubic Hermite elements for a beam on an elastic foundation with piecewise-constant
//! coefficients,
//!
//! ```text
//!     (EI W'')'' + k W = q(z),    0 ≤ z ≤ L,
//! ```
//!
//! the form every shell harmonic of [`super::harmonic`] and [`super::axisymmetric`]
//! reduces to. Nothing here knows about shells: `EI` is "the stiffness of the W''''
//! term" and `k` "the foundation modulus", in whatever units the caller uses
//! (for the shell harmonics: N·m and N/m³, with q in N/m² and W in m).
//!
//! Each node carries two degrees of freedom, W and W' (in that order), so node i owns
//! DOFs 2i and 2i + 1. On an element of length l with ξ = (z − z_a)/l ∈ [0, 1] the
//! shape functions are
//!
//! ```text
//!     N1 = 1 − 3ξ² + 2ξ³,   N2 = l (ξ − 2ξ² + ξ³),
//!     N3 = 3ξ² − 2ξ³,       N4 = l (ξ³ − ξ²),
//! ```
//!
//! the element stiffness is ∫ EI N_i'' N_j'' dz, the consistent foundation matrix
//! ∫ k N_i N_j dz, and consistent load vectors are ∫ q N_i dz (a line load P at z0 gives
//! P N_i(z0)). The global matrix is symmetric positive definite as soon as the beam
//! cannot move as a rigid body, and is banded with half-bandwidth 3; it is factorised
//! once by a banded Cholesky factorisation (O(DOFs)), and every solve afterwards costs
//! O(DOFs).
//!
//! Boundary conditions: the natural ones (EI W'' = 0, (EI W'')' = 0) need nothing; the
//! essential ones (W = 0, W' = 0) are imposed by [`EndCondition`] at either end.

use std::sync::Arc;

use super::band::{BandCholesky, BandMatrix};
use crate::checks::positive as finite_positive;
use crate::error::{Error, Result};

/// Shape functions N1..N4 at ξ ∈ [0, 1] of an element of length `l`.
pub fn shape(l: f64, xi: f64) -> [f64; 4] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    [
        1.0 - 3.0 * x2 + 2.0 * x3,
        l * (xi - 2.0 * x2 + x3),
        3.0 * x2 - 2.0 * x3,
        l * (x3 - x2),
    ]
}

/// First derivatives dN_i/dz at ξ.
pub(crate) fn shape_slope(l: f64, xi: f64) -> [f64; 4] {
    let x2 = xi * xi;
    [
        6.0 * (x2 - xi) / l,
        1.0 - 4.0 * xi + 3.0 * x2,
        6.0 * (xi - x2) / l,
        3.0 * x2 - 2.0 * xi,
    ]
}

/// Second derivatives d²N_i/dz² at ξ.
pub(crate) fn shape_curvature(l: f64, xi: f64) -> [f64; 4] {
    [
        (12.0 * xi - 6.0) / (l * l),
        (6.0 * xi - 4.0) / l,
        (6.0 - 12.0 * xi) / (l * l),
        (6.0 * xi - 2.0) / l,
    ]
}

/// Third derivatives d³N_i/dz³ (constant on the element).
pub(crate) fn shape_third(l: f64) -> [f64; 4] {
    let l2 = l * l;
    [12.0 / (l2 * l), 6.0 / l2, -12.0 / (l2 * l), 6.0 / l2]
}

/// Element bending stiffness ∫ EI N_i'' N_j'' dz.
pub(crate) fn bending_matrix(ei: f64, l: f64) -> [[f64; 4]; 4] {
    let c = ei / (l * l * l);
    let (l1, l2) = (l, l * l);
    [
        [12.0 * c, 6.0 * l1 * c, -12.0 * c, 6.0 * l1 * c],
        [6.0 * l1 * c, 4.0 * l2 * c, -6.0 * l1 * c, 2.0 * l2 * c],
        [-12.0 * c, -6.0 * l1 * c, 12.0 * c, -6.0 * l1 * c],
        [6.0 * l1 * c, 2.0 * l2 * c, -6.0 * l1 * c, 4.0 * l2 * c],
    ]
}

/// Consistent element foundation matrix ∫ k N_i N_j dz.
pub(crate) fn foundation_matrix(k: f64, l: f64) -> [[f64; 4]; 4] {
    let c = k * l / 420.0;
    let (l1, l2) = (l, l * l);
    [
        [156.0 * c, 22.0 * l1 * c, 54.0 * c, -13.0 * l1 * c],
        [22.0 * l1 * c, 4.0 * l2 * c, 13.0 * l1 * c, -3.0 * l2 * c],
        [54.0 * c, 13.0 * l1 * c, 156.0 * c, -22.0 * l1 * c],
        [-13.0 * l1 * c, -3.0 * l2 * c, -22.0 * l1 * c, 4.0 * l2 * c],
    ]
}

/// Consistent element load of a line load `p` at ξ: p N_i(ξ).
pub(crate) fn point_load_vector(l: f64, xi: f64, p: f64) -> [f64; 4] {
    shape(l, xi).map(|n| p * n)
}

/// Consistent element load of a load varying linearly from `qa` at ξ = 0 to `qb` at
/// ξ = 1: ∫ q N_i dz. A uniform load is `qa = qb`: q l (1/2, l/12, 1/2, −l/12).
pub fn linear_load_vector(l: f64, qa: f64, qb: f64) -> [f64; 4] {
    [
        l * (7.0 * qa + 3.0 * qb) / 20.0,
        l * l * (qa / 20.0 + qb / 30.0),
        l * (3.0 * qa + 7.0 * qb) / 20.0,
        -l * l * (qa / 30.0 + qb / 20.0),
    ]
}

/// Three-point Gauss–Legendre rule on [0, 1]: exact for polynomials of degree ≤ 5.
const GAUSS3: [(f64, f64); 3] = [
    (0.112_701_665_379_258_31, 5.0 / 18.0),
    (0.5, 8.0 / 18.0),
    (0.887_298_334_620_741_7, 5.0 / 18.0),
];

/// One piece of the beam with constant coefficients.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BeamPiece {
    /// Length of the piece.
    pub length: f64,
    /// Coefficient of the W'''' term (EI).
    pub stiffness: f64,
    /// Foundation modulus k (may be zero).
    pub foundation: f64,
    /// Number of equal elements on this piece, ≥ 1.
    pub elements: usize,
}

/// The mesh: nodes along z from 0 to L and, per element, EI and k.
#[derive(Debug, Clone, PartialEq)]
pub struct BeamMesh {
    nodes: Vec<f64>,
    stiffness: Vec<f64>,
    foundation: Vec<f64>,
}

impl BeamMesh {
    /// Builds the mesh of consecutive pieces starting at z = 0. Errors name
    /// `beam.pieces[i].<field>`.
    pub(crate) fn from_pieces(pieces: &[BeamPiece]) -> Result<Self> {
        if pieces.is_empty() {
            return Err(Error::invalid(
                "beam.pieces",
                "[]",
                "needs at least one piece",
            ));
        }
        let mut nodes = vec![0.0];
        let mut stiffness = Vec::new();
        let mut foundation = Vec::new();
        let mut z0 = 0.0;
        for (i, p) in pieces.iter().enumerate() {
            finite_positive(&format!("beam.pieces[{i}].length"), p.length)?;
            finite_positive(&format!("beam.pieces[{i}].stiffness"), p.stiffness)?;
            if !p.foundation.is_finite() || p.foundation < 0.0 {
                return Err(Error::invalid(
                    &format!("beam.pieces[{i}].foundation"),
                    p.foundation,
                    "must be a finite number, not negative",
                ));
            }
            if p.elements == 0 {
                return Err(Error::invalid(
                    &format!("beam.pieces[{i}].elements"),
                    0,
                    "needs at least one element",
                ));
            }
            let l = p.length / p.elements as f64;
            for e in 1..=p.elements {
                let z = if e == p.elements {
                    z0 + p.length
                } else {
                    z0 + l * e as f64
                };
                nodes.push(z);
                stiffness.push(p.stiffness);
                foundation.push(p.foundation);
            }
            z0 += p.length;
        }
        Ok(BeamMesh {
            nodes,
            stiffness,
            foundation,
        })
    }

    /// Node positions, from 0 to L.
    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// Length L of the beam.
    pub fn length(&self) -> f64 {
        *self.nodes.last().unwrap_or(&0.0)
    }

    /// Number of elements.
    pub(crate) fn element_count(&self) -> usize {
        self.stiffness.len()
    }

    /// Number of degrees of freedom, 2 × nodes.
    pub fn dof_count(&self) -> usize {
        2 * self.nodes.len()
    }

    /// (EI, k) of element `e`.
    pub fn coefficients(&self, e: usize) -> (f64, f64) {
        (self.stiffness[e], self.foundation[e])
    }

    /// Length of element `e`.
    pub(crate) fn element_length(&self, e: usize) -> f64 {
        self.nodes[e + 1] - self.nodes[e]
    }

    /// The element holding `z` and the local coordinate ξ ∈ [0, 1]. A node belongs to
    /// the element on its right (the last node to the last element). Positions within
    /// 10⁻⁹ L outside [0, L] are taken as the end; farther ones are an error (`key`
    /// names the caller's parameter).
    pub(crate) fn locate(&self, z: f64, key: &str) -> Result<(usize, f64)> {
        let len = self.length();
        let tol = 1e-9 * len;
        if !z.is_finite() || z < -tol || z > len + tol {
            return Err(Error::invalid(
                key,
                z,
                format!("must lie on the axis, 0 ≤ z ≤ {len} m"),
            ));
        }
        let z = z.clamp(0.0, len);
        let ne = self.element_count();
        // First node strictly greater than z, minus one.
        let e = self.nodes.partition_point(|&x| x <= z).saturating_sub(1);
        let e = e.min(ne - 1);
        let l = self.element_length(e);
        let xi = ((z - self.nodes[e]) / l).clamp(0.0, 1.0);
        Ok((e, xi))
    }

    /// Consistent global load vector ∫ q N_i dz of a load.
    pub fn load_vector(&self, load: &AxialLoad) -> Result<Vec<f64>> {
        let mut f = vec![0.0; self.dof_count()];
        match load {
            AxialLoad::Point { z, force } => {
                check_finite("load.force", *force)?;
                let (e, xi) = self.locate(*z, "load.z")?;
                let fe = point_load_vector(self.element_length(e), xi, *force);
                for (i, v) in fe.iter().enumerate() {
                    f[2 * e + i] += v;
                }
            }
            AxialLoad::Uniform {
                from,
                to,
                intensity,
            } => {
                check_order("load.to", *from, *to)?;
                self.add_piecewise_linear(&[(*from, *intensity), (*to, *intensity)], &mut f)?;
            }
            AxialLoad::Hat {
                left,
                peak,
                right,
                intensity,
            } => {
                check_order("load.peak", *left, *peak)?;
                check_order("load.right", *peak, *right)?;
                self.add_piecewise_linear(
                    &[(*left, 0.0), (*peak, *intensity), (*right, 0.0)],
                    &mut f,
                )?;
            }
            AxialLoad::PiecewiseLinear(points) => {
                for w in points.windows(2) {
                    check_order("load.points", w[0].0, w[1].0)?;
                }
                self.add_piecewise_linear(points, &mut f)?;
            }
        }
        Ok(f)
    }

    /// Adds ∫ q N_i dz of a piecewise-linear q, exactly: every piece of q is cut at the
    /// nodes and integrated by three-point Gauss (the integrand is a quartic).
    fn add_piecewise_linear(&self, points: &[(f64, f64)], f: &mut [f64]) -> Result<()> {
        for &(z, q) in points {
            self.locate(z, "load.z")?;
            check_finite("load.intensity", q)?;
        }
        let len = self.length();
        for w in points.windows(2) {
            let ((za, qa), (zb, qb)) = (w[0], w[1]);
            let (za, zb) = (za.clamp(0.0, len), zb.clamp(0.0, len));
            if zb <= za {
                continue;
            }
            let slope = (qb - qa) / (zb - za);
            let (e0, _) = self.locate(za, "load.z")?;
            for e in e0..self.element_count() {
                let (n0, n1) = (self.nodes[e], self.nodes[e + 1]);
                if n0 >= zb {
                    break;
                }
                let (a, b) = (za.max(n0), zb.min(n1));
                if b <= a {
                    continue;
                }
                let l = n1 - n0;
                for (g, wg) in GAUSS3 {
                    let z = a + g * (b - a);
                    let q = qa + slope * (z - za);
                    let n = shape(l, (z - n0) / l);
                    for i in 0..4 {
                        f[2 * e + i] += wg * (b - a) * q * n[i];
                    }
                }
            }
        }
        Ok(())
    }
}

fn check_finite(key: &str, v: f64) -> Result<()> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(Error::invalid(key, v, "must be a finite number"))
    }
}

fn check_order(key: &str, a: f64, b: f64) -> Result<()> {
    if a <= b {
        Ok(())
    } else {
        Err(Error::invalid(
            key,
            b,
            format!("positions must not decrease (follows {a})"),
        ))
    }
}

/// Essential conditions at an end of the beam.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EndCondition {
    /// Nothing imposed: EI W'' = 0 and (EI W'')' = 0 hold weakly.
    Free,
    /// W = 0; EI W'' = 0 holds weakly.
    Pinned,
    /// W = 0 and W' = 0.
    Clamped,
    /// W' = 0; (EI W'')' = 0 holds weakly (a symmetry plane).
    Guided,
}

impl EndCondition {
    fn fixes(self) -> (bool, bool) {
        match self {
            EndCondition::Free => (false, false),
            EndCondition::Pinned => (true, false),
            EndCondition::Clamped => (true, true),
            EndCondition::Guided => (false, true),
        }
    }
}

/// Half-bandwidth of the Hermite beam's matrix (two DOFs a node).
const BAND: usize = 3;

/// A linear function a + b z that the supports allow: a mode with no bending energy,
/// held only by the foundation.
#[derive(Debug, Clone, PartialEq)]
struct LinearMode {
    a: f64,
    b: f64,
    /// Its DOF vector (a + b z_i, b).
    dofs: Vec<f64>,
    /// K_f Z with the DOFs that y does not use set to zero.
    coupling: Vec<f64>,
    /// A_yy⁻¹ coupling.
    response: Vec<f64>,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The DOFs held at zero in y (the supports of the end conditions and the anchors) and
/// the linear functions a + b z that the supports allow, in (a, b̃ = b L): every
/// support is a row of a 2-column system, and its null space is the modes. The
/// anchors hold y so that it excludes the modes: with two modes W and W' at z = 0,
/// with one the DOF where the mode is largest (never a support).
fn supports_and_anchors(
    ndof: usize,
    left: EndCondition,
    right: EndCondition,
) -> (Vec<bool>, Vec<[f64; 2]>) {
    let mut fixed = vec![false; ndof];
    let (w0, s0) = left.fixes();
    let (w1, s1) = right.fixes();
    fixed[0] = w0;
    fixed[1] = s0;
    fixed[ndof - 2] = w1;
    fixed[ndof - 1] = s1;

    let mut rows: Vec<[f64; 2]> = Vec::new();
    if w0 {
        rows.push([1.0, 0.0]);
    }
    if s0 || s1 {
        rows.push([0.0, 1.0]);
    }
    if w1 {
        rows.push([1.0, 1.0]);
    }
    let scaled: Vec<[f64; 2]> = match rows.first() {
        None => vec![[1.0, 0.0], [0.0, 1.0]],
        Some(r) => {
            let nv = [-r[1], r[0]];
            if rows
                .iter()
                .all(|q| (q[0] * nv[0] + q[1] * nv[1]).abs() < 1e-12)
            {
                vec![nv]
            } else {
                vec![]
            }
        }
    };
    match scaled.len() {
        2 => {
            fixed[0] = true;
            fixed[1] = true;
        }
        1 => {
            let [a, bt] = scaled[0];
            let cand = [(0, a), (1, bt), (ndof - 2, a + bt), (ndof - 1, bt)];
            let (i, _) = cand.iter().copied().fold((0, 0.0), |best, c| {
                if c.1.abs() > best.1 {
                    (c.0, c.1.abs())
                } else {
                    best
                }
            });
            fixed[i] = true;
        }
        _ => {}
    }
    (fixed, scaled)
}

/// The banded K = Σ_e (bending + foundation) of the elements, with the `fixed` DOFs
/// decoupled (each solved as zero).
fn assemble(mesh: &BeamMesh, fixed: &[bool]) -> BandMatrix {
    let mut band = BandMatrix::zeros(mesh.dof_count(), BAND);
    for e in 0..mesh.element_count() {
        let l = mesh.element_length(e);
        let (ei, k) = mesh.coefficients(e);
        let kb = bending_matrix(ei, l);
        let kf = foundation_matrix(k, l);
        for r in 0..4 {
            for c in 0..=r {
                band.add(2 * e + r, 2 * e + c, kb[r][c] + kf[r][c]);
            }
        }
    }
    for (i, &fx) in fixed.iter().enumerate() {
        if fx {
            band.hold(i);
        }
    }
    band
}

impl LinearMode {
    /// The mode (a, b̃ = b L) on `mesh`: its DOFs, its coupling K_f Z (the `fixed`
    /// DOFs zero) and A_yy⁻¹ of that by the factorised y system.
    fn new(
        mesh: &BeamMesh,
        fixed: &[bool],
        factor: &BandCholesky,
        [a, bt]: [f64; 2],
        len: f64,
    ) -> Self {
        let ndof = mesh.dof_count();
        let (a, b) = (a, bt / len);
        let mut z = vec![0.0; ndof];
        for (i, &zn) in mesh.nodes().iter().enumerate() {
            z[2 * i] = a + b * zn;
            z[2 * i + 1] = b;
        }
        let mut g = vec![0.0; ndof];
        for e in 0..mesh.element_count() {
            let kf = foundation_matrix(mesh.coefficients(e).1, mesh.element_length(e));
            for r in 0..4 {
                for c in 0..4 {
                    g[2 * e + r] += kf[r][c] * z[2 * e + c];
                }
            }
        }
        let mut coupling = g;
        for (v, &fx) in coupling.iter_mut().zip(fixed) {
            if fx {
                *v = 0.0;
            }
        }
        let mut response = coupling.clone();
        factor.solve(&mut response);
        LinearMode {
            a,
            b,
            dofs: z,
            coupling,
            response,
        }
    }
}

/// The inverse of the Schur complement S_ij = Z_iᵀ K_f Z_j − g_iᵀ A_yy⁻¹ g_j of the
/// modes (Z_iᵀ K_f Z_j from the elements); `None` where S is not positive definite
/// (the beam can move as a rigid body).
fn schur_inverse(mesh: &BeamMesh, modes: &[LinearMode]) -> Option<[[f64; 2]; 2]> {
    let m = modes.len();
    let mut s = [[0.0; 2]; 2];
    for i in 0..m {
        for j in 0..m {
            let zkz: f64 = (0..mesh.element_count())
                .map(|e| {
                    let kf = foundation_matrix(mesh.coefficients(e).1, mesh.element_length(e));
                    let (zi, zj) = (
                        &modes[i].dofs[2 * e..2 * e + 4],
                        &modes[j].dofs[2 * e..2 * e + 4],
                    );
                    kf.iter()
                        .zip(zi)
                        .map(|(row, a)| a * dot(row, zj))
                        .sum::<f64>()
                })
                .sum();
            s[i][j] = zkz - dot(&modes[i].coupling, &modes[j].response);
        }
    }
    match m {
        0 => Some([[0.0; 2]; 2]),
        1 => {
            if s[0][0].is_nan() || s[0][0] <= 0.0 {
                return None;
            }
            Some([[1.0 / s[0][0], 0.0], [0.0, 0.0]])
        }
        _ => {
            let det = s[0][0] * s[1][1] - s[0][1] * s[1][0];
            let ok = s[0][0] > 0.0 && s[1][1] > 0.0 && det > 1e-12 * s[0][0] * s[1][1];
            if !ok {
                return None;
            }
            Some([
                [s[1][1] / det, -s[0][1] / det],
                [-s[1][0] / det, s[0][0] / det],
            ])
        }
    }
}

/// The assembled and factorised beam: build once, solve for many loads.
///
/// The linear functions W = a + b z that the supports allow have no bending energy;
/// with a soft foundation (k ≪ EI/l⁴, e.g. the n = 2 harmonic of a short cup) they
/// carry most of the deflection, while their stiffness, stored inside K = K_b + K_f,
/// would be drowned by rounding of the bending terms (relative error ~ ε/(βl)⁴). So
/// they are split off: W = Σ α_j Z_j + y, with y held by as many extra "anchor"
/// supports as there are such modes. The y part is the banded system (bending
/// dominated, well posed), the α part a bordered block whose entries come from K_f
/// alone (K_b Z = 0 exactly), eliminated by a 1×1 or 2×2 Schur complement.
#[derive(Debug, Clone, PartialEq)]
pub struct BeamSystem {
    mesh: Arc<BeamMesh>,
    /// DOFs held at zero in y: the supports and the anchors.
    fixed: Vec<bool>,
    factor: BandCholesky,
    modes: Vec<LinearMode>,
    /// Inverse of the Schur complement S = Zᵀ K_f Z − gᵀ A_yy⁻¹ g (m × m, m ≤ 2).
    schur_inv: [[f64; 2]; 2],
}

impl BeamSystem {
    /// Assembles K = Σ (bending + foundation), imposes the end conditions and
    /// factorises. A beam that can still move as a rigid body (no foundation and not
    /// enough supports) is an `ends` error.
    pub fn new(mesh: BeamMesh, left: EndCondition, right: EndCondition) -> Result<Self> {
        let ndof = mesh.dof_count();
        let len = mesh.length();
        let singular = || {
            Error::invalid(
                "ends",
                format!("{left:?}–{right:?}"),
                "the beam can move as a rigid body: it has no foundation and too few supports",
            )
        };
        let (fixed, scaled) = supports_and_anchors(ndof, left, right);
        let factor = assemble(&mesh, &fixed).cholesky().map_err(|_| singular())?;
        let modes: Vec<LinearMode> = scaled
            .into_iter()
            .map(|ab| LinearMode::new(&mesh, &fixed, &factor, ab, len))
            .collect();
        let schur_inv = schur_inverse(&mesh, &modes).ok_or_else(singular)?;
        Ok(BeamSystem {
            mesh: Arc::new(mesh),
            fixed,
            factor,
            modes,
            schur_inv,
        })
    }

    /// The mesh.
    pub fn mesh(&self) -> &BeamMesh {
        &self.mesh
    }

    /// Consistent load vector of a load on this mesh.
    pub fn load_vector(&self, load: &AxialLoad) -> Result<Vec<f64>> {
        self.mesh.load_vector(load)
    }

    /// Deflection under a load.
    pub fn solve(&self, load: &AxialLoad) -> Result<BeamDeflection> {
        let f = self.mesh.load_vector(load)?;
        self.solve_vector(&f)
    }

    /// Deflection under a consistent load vector (length [`BeamMesh::dof_count`]);
    /// entries at supported DOFs are reactions and are ignored.
    pub(crate) fn solve_vector(&self, f: &[f64]) -> Result<BeamDeflection> {
        if f.len() != self.mesh.dof_count() {
            return Err(Error::invalid(
                "load_vector.len",
                f.len(),
                format!("must be {}", self.mesh.dof_count()),
            ));
        }
        let mut y: Vec<f64> = f
            .iter()
            .zip(&self.fixed)
            .map(|(&v, &fx)| if fx { 0.0 } else { v })
            .collect();
        self.factor.solve(&mut y);
        let m = self.modes.len();
        let mut r = [0.0; 2];
        for (i, mode) in self.modes.iter().enumerate() {
            r[i] = dot(&mode.dofs, f) - dot(&mode.coupling, &y);
        }
        let mut alpha = [0.0; 2];
        for (al, row) in alpha.iter_mut().zip(&self.schur_inv).take(m) {
            *al = dot(&row[..m], &r[..m]);
        }
        let (mut a, mut b) = (0.0, 0.0);
        for (mode, &al) in self.modes.iter().zip(&alpha) {
            for (v, h) in y.iter_mut().zip(&mode.response) {
                *v -= al * h;
            }
            a += al * mode.a;
            b += al * mode.b;
        }
        for (v, &fx) in y.iter_mut().zip(&self.fixed) {
            if fx {
                *v = 0.0;
            }
        }
        Ok(BeamDeflection {
            mesh: Arc::clone(&self.mesh),
            linear: (a, b),
            dofs: y,
        })
    }

    /// fᵢᵀ K⁻¹ fⱼ for every pair of load vectors: the Bubnov–Galerkin compliance
    /// matrix when the loads are the basis functions (symmetric).
    pub(crate) fn compliance_matrix(&self, loads: &[Vec<f64>]) -> Result<Vec<Vec<f64>>> {
        let sols = loads
            .iter()
            .map(|f| self.solve_vector(f))
            .collect::<Result<Vec<_>>>()?;
        Ok(loads
            .iter()
            .map(|fi| sols.iter().map(|s| s.work(fi)).collect())
            .collect())
    }
}

/// A solved deflection W(z) = a + b z + y(z), y on the Hermite mesh (the linear part
/// is kept apart so that W'' and the bending energy do not suffer from cancellation).
#[derive(Debug, Clone, PartialEq)]
pub struct BeamDeflection {
    mesh: Arc<BeamMesh>,
    linear: (f64, f64),
    dofs: Vec<f64>,
}

impl BeamDeflection {
    /// The mesh.
    pub fn mesh(&self) -> &BeamMesh {
        &self.mesh
    }

    /// Full DOF vector (W_0, W'_0, W_1, W'_1, …).
    pub(crate) fn dofs(&self) -> Vec<f64> {
        let (a, b) = self.linear;
        let mut x = self.dofs.clone();
        for (i, &z) in self.mesh.nodes().iter().enumerate() {
            x[2 * i] += a + b * z;
            x[2 * i + 1] += b;
        }
        x
    }

    fn element_dofs(&self, e: usize) -> [f64; 4] {
        [
            self.dofs[2 * e],
            self.dofs[2 * e + 1],
            self.dofs[2 * e + 2],
            self.dofs[2 * e + 3],
        ]
    }

    /// [W, W', W'', W'''] at z. W'' and W''' are taken from the element on the right
    /// of a node (the last element at z = L); they jump between elements.
    pub fn derivatives(&self, z: f64) -> Result<[f64; 4]> {
        let (e, xi) = self.mesh.locate(z, "z")?;
        let zc = self.mesh.nodes[e] + xi * self.mesh.element_length(e);
        let l = self.mesh.element_length(e);
        let x = self.element_dofs(e);
        let dot = |n: [f64; 4]| n.iter().zip(&x).map(|(a, b)| a * b).sum::<f64>();
        let (a, b) = self.linear;
        Ok([
            a + b * zc + dot(shape(l, xi)),
            b + dot(shape_slope(l, xi)),
            dot(shape_curvature(l, xi)),
            dot(shape_third(l)),
        ])
    }

    /// W(z).
    pub fn value(&self, z: f64) -> Result<f64> {
        Ok(self.derivatives(z)?[0])
    }

    /// W'(z).
    pub fn slope(&self, z: f64) -> Result<f64> {
        Ok(self.derivatives(z)?[1])
    }

    /// W''(z).
    pub fn curvature(&self, z: f64) -> Result<f64> {
        Ok(self.derivatives(z)?[2])
    }

    /// W'''(z).
    pub fn third_derivative(&self, z: f64) -> Result<f64> {
        Ok(self.derivatives(z)?[3])
    }

    /// (EI, k) at z (element on the right of a node).
    pub fn coefficients(&self, z: f64) -> Result<(f64, f64)> {
        let (e, _) = self.mesh.locate(z, "z")?;
        Ok(self.mesh.coefficients(e))
    }

    /// Strain energy ½ xᵀ K x = ½ ∫ (EI W''² + k W²) dz (the bending part from the
    /// non-linear part y alone, which is exact: K_b annihilates a + b z).
    pub fn strain_energy(&self) -> f64 {
        let x = self.dofs();
        let mut u = 0.0;
        for e in 0..self.mesh.element_count() {
            let l = self.mesh.element_length(e);
            let (ei, k) = self.mesh.coefficients(e);
            let (kb, kf) = (bending_matrix(ei, l), foundation_matrix(k, l));
            let y = self.element_dofs(e);
            let xe = &x[2 * e..2 * e + 4];
            for r in 0..4 {
                for c in 0..4 {
                    u += 0.5 * (y[r] * kb[r][c] * y[c] + xe[r] * kf[r][c] * xe[c]);
                }
            }
        }
        u
    }

    /// Work fᵀ x of a consistent load vector on this deflection (for a load q(z):
    /// ∫ q W dz).
    pub fn work(&self, f: &[f64]) -> f64 {
        let (a, b) = self.linear;
        let lin: f64 = self
            .mesh
            .nodes()
            .iter()
            .enumerate()
            .map(|(i, &z)| f[2 * i] * (a + b * z) + f[2 * i + 1] * b)
            .sum();
        lin + dot(f, &self.dofs)
    }
}

mod load;
#[cfg(test)]
mod tests;

pub use load::AxialLoad;
