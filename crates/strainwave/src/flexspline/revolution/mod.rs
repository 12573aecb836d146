//! The flexspline as a general thin shell of revolution, harmonic by harmonic
//! (docs/model.md §4; issue "The wedge, decided (1 of 2)").
//!
//! The semi-analytical Fourier shell element of Grafton & Strome (1963) and Percy,
//! Pian, Klein & Navaratna (1965): the displacements are expanded in Fourier harmonics
//! around the axis, and each harmonic is a one-dimensional finite-element problem along
//! the meridian, with membrane *and* bending strains and no kinematic constraint
//! (unlike the semi-momentless theory of [`super::harmonic`]).
//!
//! # Geometry and signs
//!
//! The meridian is a chain of straight conical frusta (cylinders and annular plates are
//! the special cases), parametrised by the arc length s. At a point of radius r the
//! tangent is t = r′ e_r + z′ e_z (r′ = dr/ds, z′ = dz/ds, r′² + z′² = 1) and the normal
//! n = z′ e_r − r′ e_z; on the flexspline's cylinder (z′ = 1) n = e_r points outwards and
//! s = z runs from the open end to the diaphragm, as in [`super`]. Displacement
//! U = u t + v e_φ + w n. The rotation of the section about e_φ is χ = ∂w/∂s (the normal
//! turns by δn = −χ t − χ_φ e_φ, χ_φ = (∂w/∂φ − z′ v)/r).
//!
//! # Strains (Sanders 1959, Koiter's first approximation)
//!
//! On a cone (zero meridional curvature, parallel curvature z′/r):
//!
//! ```text
//!   ε_s = ∂u/∂s                         κ_s = −∂²w/∂s²
//!   ε_φ = (∂v/∂φ + r′u + z′w)/r          κ_φ = −r′ ∂w/∂s /r − (∂²w/∂φ² − z′ ∂v/∂φ)/r²
//!   γ   = ∂v/∂s + (∂u/∂φ − r′v)/r
//!   2κ_sφ = (−∂²w/∂s∂φ + r′χ_φ)/r − ∂χ_φ/∂s + (z′/r) ω,   ω = ½(∂v/∂s − (∂u/∂φ − r′v)/r)
//! ```
//!
//! the last term being Sanders' correction by the rotation about the normal ω, which
//! makes every rigid-body motion strain-free (tested on cones of any angle). On a
//! cylinder these are Sanders' equations, 2κ_xφ = (−2w_xφ + (3/2)v_x − (1/2)u_φ/R)/R.
//!
//! Constitutive law per unit area: N_s = A_s ε_s + νA ε_φ, N_φ = νA ε_s + A ε_φ,
//! N_sφ = (1 − ν)A γ/2, M_s = D(κ_s + νκ_φ), M_φ = D(νκ_s + κ_φ),
//! M_sφ = (1 − ν)D κ_sφ, with A = Eh/(1 − ν²), D = Eh³/(12(1 − ν²)) and, on the toothed
//! rim, A_s = A + E h_t s_m/p_m (the teeth rule of [`super::response`]: the teeth
//! run along the axis and add to its membrane stiffness only, as a uniaxial layer).
//!
//! # One harmonic
//!
//! Cosine family: u = U(s) cos nφ, v = V(s) sin nφ, w = W(s) cos nφ (the sine family,
//! the cosine family turned by π/(2n), obeys the same equations). Every strain is then
//! an amplitude times cos nφ (ε_s, ε_φ, κ_s, κ_φ) or sin nφ (γ, κ_sφ)
//! ([`element::strains`]), and the energy per harmonic is
//! c_n ∫ ½ εᵀCε r ds with c_n = π (2π for n = 0). Loads per unit area p_w cos nφ on w
//! and p_v sin nφ on v do the work c_n ∫ (p_w W + p_v V) r ds. For n = 0 the
//! circumferential amplitude (torsion) decouples and is held at zero; the torsion of
//! the cup is [`crate::analysis::loaded`]'s own compliance.
//!
//! # Degrees of freedom
//!
//! Elements ([`element::Frustum`]): W cubic Hermite (W, W′ at the ends), U and V cubic
//! Lagrange (values at ξ = 0, 1/3, 2/3, 1). U, V and W have the same polynomial
//! degree, so the inextensional modes (nV + W = 0, V′ = nU/r on a cylinder) are
//! represented exactly and the element does not lock. End nodes carry the global
//! (u_r, u_z, v, χ), so that a cylinder and a plate meet at a corner with their own
//! local (u, w); interior nodes carry the local (U, V). The global matrix is banded
//! (half-bandwidth 11) and factorised once per harmonic ([`super::band`]).

pub mod element;

use std::sync::Arc;

use self::element::{
    fields, stiffness_at, to_global, to_local, Frustum, Section, StiffnessPowers, ELEMENT_DOFS,
    GAUSS5,
};
use super::band::{BandCholesky, BandMatrix};
use super::hermite::{shape, AxialLoad};
use crate::error::{Error, Result};

/// A straight segment of the meridian with one section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// End point (r, z), m; the segment starts where the previous one ended.
    pub to: (f64, f64),
    /// The section.
    pub section: Section,
    /// Elements on the segment.
    pub elements: usize,
}

/// The meridian: a chain of frusta from `start`.
#[derive(Debug, Clone, PartialEq)]
pub struct Meridian {
    nodes: Vec<(f64, f64)>,
    elements: Vec<Frustum>,
    /// Each element's stiffness as a polynomial in the harmonic
    /// ([`Frustum::stiffness_powers`]), shared by all harmonics.
    stiffness_powers: Vec<StiffnessPowers>,
    /// Leading elements along the axis ([`Self::cylinder_elements`]).
    cylinder: usize,
}

/// A global degree of freedom of an end node.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dof {
    /// u_r.
    Radial = 0,
    /// u_z.
    Axial = 1,
    /// v.
    Circumferential = 2,
    /// χ, the rotation of the section about e_φ.
    Rotation = 3,
}

/// Global DOFs per element step (an end node and two interior nodes).
const STEP: usize = 8;

impl Meridian {
    /// The chain of segments from `start` (r, z).
    pub fn new(start: (f64, f64), segments: &[Segment]) -> Result<Self> {
        let mut nodes = vec![start];
        let mut elements = Vec::new();
        let mut at = start;
        for (i, s) in segments.iter().enumerate() {
            let len = (s.to.0 - at.0).hypot(s.to.1 - at.1);
            if s.elements == 0 || len.is_nan() || len <= 0.0 || !len.is_finite() {
                return Err(Error::invalid(
                    "flexspline.length_mm",
                    format!("segment {i} of the meridian"),
                    "a segment needs a positive length and at least one element",
                ));
            }
            for e in 0..s.elements {
                let t = (e + 1) as f64 / s.elements as f64;
                let b = (at.0 + (s.to.0 - at.0) * t, at.1 + (s.to.1 - at.1) * t);
                elements.push(Frustum {
                    a: *nodes.last().unwrap_or(&at),
                    b,
                    section: s.section,
                });
                nodes.push(b);
            }
            at = s.to;
        }
        if nodes.iter().any(|p| p.0.is_nan() || p.0 <= 0.0) {
            return Err(Error::invalid(
                "flexspline.hub_diameter_mm",
                "r ≤ 0",
                "the meridian must stay off the axis",
            ));
        }
        let cylinder = elements
            .iter()
            .take_while(|e| e.b.1 > e.a.1 && (e.b.0 - e.a.0).abs() < 1e-12)
            .count();
        Ok(Meridian {
            stiffness_powers: elements.iter().map(Frustum::stiffness_powers).collect(),
            nodes,
            elements,
            cylinder,
        })
    }

    /// Node positions (r, z).
    pub fn nodes(&self) -> &[(f64, f64)] {
        &self.nodes
    }

    /// The elements.
    pub fn elements(&self) -> &[Frustum] {
        &self.elements
    }

    /// Global DOF count.
    pub fn dof_count(&self) -> usize {
        STEP * self.elements.len() + 4
    }

    /// Index of the global DOF `dof` of node i.
    pub fn dof(&self, node: usize, dof: Dof) -> usize {
        STEP * node + dof as usize
    }

    /// Number of leading elements that run along the axis (the cylinder where loads
    /// and outputs are given by z).
    pub fn cylinder_elements(&self) -> usize {
        self.cylinder
    }

    /// The element of the cylinder holding z and ξ there.
    fn locate(&self, z: f64) -> Option<(usize, f64)> {
        let m = self.cylinder_elements();
        if m == 0 || !z.is_finite() {
            return None;
        }
        let (z0, z1) = (self.nodes[0].1, self.nodes[m].1);
        if z < z0 - 1e-12 || z > z1 + 1e-12 {
            return None;
        }
        let e = self.nodes[1..m].partition_point(|p| p.1 <= z).min(m - 1);
        let el = &self.elements[e];
        Some((e, ((z - el.a.1) / (el.b.1 - el.a.1)).clamp(0.0, 1.0)))
    }
}

/// The assembled and factorised system of one harmonic.
#[derive(Debug, Clone)]
pub struct RevolutionHarmonic {
    n: usize,
    meridian: Arc<Meridian>,
    held: Vec<bool>,
    factor: BandCholesky,
}

/// Which channel a load acts on: p_w cos nφ on w, or p_v sin nφ on v.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Channel {
    /// On the normal displacement.
    Normal,
    /// On the circumferential displacement.
    Circumferential,
}

impl RevolutionHarmonic {
    /// Assembles harmonic n on the meridian, holds the given (node, DOF) pairs at zero
    /// (and, for n = 0, every circumferential DOF) and factorises.
    pub fn new(n: usize, meridian: Arc<Meridian>, holds: &[(usize, Dof)]) -> Result<Self> {
        let ndof = meridian.dof_count();
        let mut k = BandMatrix::zeros(ndof, ELEMENT_DOFS - 1);
        for (e, powers) in meridian.stiffness_powers.iter().enumerate() {
            let ke = stiffness_at(n, powers);
            for (i, row) in ke.iter().enumerate() {
                for (j, &v) in row.iter().enumerate().take(i + 1) {
                    k.add(STEP * e + i, STEP * e + j, v);
                }
            }
        }
        let mut held = vec![false; ndof];
        for &(node, dof) in holds {
            if node < meridian.nodes.len() {
                held[meridian.dof(node, dof)] = true;
            }
        }
        if n == 0 {
            for node in 0..meridian.nodes.len() {
                held[meridian.dof(node, Dof::Circumferential)] = true;
            }
            for e in 0..meridian.elements.len() {
                held[STEP * e + 5] = true;
                held[STEP * e + 7] = true;
            }
        }
        // Scale of the held diagonals: the largest diagonal, so that the factor stays
        // well conditioned.
        let big = (0..ndof).map(|i| k.get(i, i)).fold(0.0, f64::max);
        for (i, &h) in held.iter().enumerate() {
            if h {
                k.hold(i);
                k.add(i, i, big - k.get(i, i));
            }
        }
        let factor = k.cholesky().map_err(|i| {
            Error::invalid(
                "flexspline.diaphragm",
                format!("harmonic {n}, DOF {i}"),
                "the shell can move as a rigid body: its supports do not hold this harmonic",
            )
        })?;
        Ok(RevolutionHarmonic {
            n,
            meridian,
            held,
            factor,
        })
    }

    /// Consistent load vector c_n ∫ p N r dz of an axial load on the cylinder, per unit
    /// area (a `Point` is a line load per unit length of parallel), on `channel`.
    pub fn load_vector(&self, load: &AxialLoad, channel: Channel) -> Result<Vec<f64>> {
        let m = &self.meridian;
        let mut f = vec![0.0; m.dof_count()];
        let cn = Frustum::circumference_factor(self.n);
        let mut add = |z: f64, weight: f64| -> Result<()> {
            let (e, xi) = m
                .locate(z)
                .ok_or_else(|| Error::invalid("load.z", z, "outside the flexspline's cylinder"))?;
            let el = &m.elements[e];
            let cone = el.cone(xi);
            let mut fl = [0.0; ELEMENT_DOFS];
            let scale = weight * cn * cone.r;
            match channel {
                Channel::Normal => {
                    let h = shape(el.length(), xi);
                    for (i, &at) in [2, 3, 10, 11].iter().enumerate() {
                        fl[at] = scale * h[i];
                    }
                }
                Channel::Circumferential => {
                    let mut q = [0.0; ELEMENT_DOFS];
                    for at in [1, 5, 7, 9] {
                        q[at] = 1.0;
                        fl[at] = scale * fields(el.length(), xi, &q).v.0;
                        q[at] = 0.0;
                    }
                }
            }
            let g = to_global(cone, &fl);
            for (i, v) in g.iter().enumerate() {
                f[STEP * e + i] += v;
            }
            Ok(())
        };
        match load {
            AxialLoad::Point { z, force } => add(*z, *force)?,
            AxialLoad::Uniform {
                from,
                to,
                intensity,
            } => piecewise(m, &[(*from, *intensity), (*to, *intensity)], &mut add)?,
            AxialLoad::Hat {
                left,
                peak,
                right,
                intensity,
            } => piecewise(
                m,
                &[(*left, 0.0), (*peak, *intensity), (*right, 0.0)],
                &mut add,
            )?,
            AxialLoad::PiecewiseLinear(points) => piecewise(m, points, &mut add)?,
        }
        Ok(f)
    }

    /// The deflection under a load vector (entries at held DOFs are reactions and are
    /// ignored).
    pub fn solve_vector(&self, f: &[f64]) -> RevolutionDeflection {
        let mut one = self.solve_vectors(std::slice::from_ref(&f));
        one.pop().expect("one load vector, one deflection")
    }

    /// The deflection under an axial load on `channel`.
    pub fn solve(&self, load: &AxialLoad, channel: Channel) -> Result<RevolutionDeflection> {
        Ok(self.solve_vector(&self.load_vector(load, channel)?))
    }

    /// The deflections under several axial loads, in one pass over the factor
    /// ([`BandCholesky::solve_many`]): each as [`Self::solve`] gives it, bit for bit.
    pub fn solve_many(&self, loads: &[(&AxialLoad, Channel)]) -> Result<Vec<RevolutionDeflection>> {
        let vectors = self.load_vectors(loads)?;
        let vectors: Vec<&[f64]> = vectors.iter().map(Vec::as_slice).collect();
        Ok(self.solve_vectors(&vectors))
    }

    /// [`Self::load_vector`] of each load. They depend on the harmonic only through
    /// the circumference factor c_n (2π at n = 0, π above), so harmonics n ≥ 1 on one
    /// meridian ([`Self::meridian`]) share them, bit for bit.
    pub fn load_vectors(&self, loads: &[(&AxialLoad, Channel)]) -> Result<Vec<Vec<f64>>> {
        loads
            .iter()
            .map(|&(load, channel)| self.load_vector(load, channel))
            .collect()
    }

    /// The meridian this harmonic is assembled on.
    pub fn meridian(&self) -> &Arc<Meridian> {
        &self.meridian
    }

    /// The deflections under load vectors (of this meridian's DOFs), solved together:
    /// the held DOFs' entries (reactions) ignored on the way in and zero on the way
    /// out.
    pub fn solve_vectors(&self, vectors: &[&[f64]]) -> Vec<RevolutionDeflection> {
        let (count, ndof) = (vectors.len(), self.held.len());
        let mut x = vec![0.0; ndof * count];
        for (c, f) in vectors.iter().enumerate() {
            for (i, (&v, &h)) in f.iter().zip(&self.held).enumerate() {
                x[i * count + c] = if h { 0.0 } else { v };
            }
        }
        self.factor.solve_many(&mut x, count);
        (0..count)
            .map(|c| RevolutionDeflection {
                n: self.n,
                meridian: Arc::clone(&self.meridian),
                dofs: (0..ndof)
                    .map(|i| if self.held[i] { 0.0 } else { x[i * count + c] })
                    .collect(),
            })
            .collect()
    }
}

/// Integrates a piecewise-linear load along the cylinder: each piece is cut at the
/// nodes and integrated by 5-point Gauss (exact for the cubic shapes times a linear
/// load), calling `add(z, weight)` at each point.
fn piecewise(
    m: &Meridian,
    points: &[(f64, f64)],
    add: &mut dyn FnMut(f64, f64) -> Result<()>,
) -> Result<()> {
    for &(z, q) in points {
        if !(z.is_finite() && q.is_finite()) {
            return Err(Error::invalid(
                "load",
                z,
                "positions and intensities must be finite",
            ));
        }
    }
    let top = m.cylinder_elements();
    let cuts: Vec<f64> = m.nodes[..=top].iter().map(|p| p.1).collect();
    for w in points.windows(2) {
        let ((za, qa), (zb, qb)) = (w[0], w[1]);
        if zb < za {
            return Err(Error::invalid(
                "load.points",
                zb,
                "must not decrease along z",
            ));
        }
        if zb == za {
            continue;
        }
        let slope = (qb - qa) / (zb - za);
        let mut bounds: Vec<f64> = vec![za];
        bounds.extend(cuts.iter().copied().filter(|&c| c > za && c < zb));
        bounds.push(zb);
        for pair in bounds.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            for (xi, wg) in GAUSS5 {
                let z = a + xi * (b - a);
                add(z, wg * (b - a) * (qa + slope * (z - za)))?;
            }
        }
    }
    Ok(())
}

/// A solved harmonic: the DOFs on the meridian.
#[derive(Debug, Clone, PartialEq)]
pub struct RevolutionDeflection {
    n: usize,
    meridian: Arc<Meridian>,
    dofs: Vec<f64>,
}

/// Amplitudes of a harmonic on the cylinder at z: w = W cos nφ, v = V sin nφ,
/// u = U cos nφ, and W′ = ∂W/∂z.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Amplitudes {
    /// W, m.
    pub w: f64,
    /// W′.
    pub dw: f64,
    /// V, m.
    pub v: f64,
    /// U, m.
    pub u: f64,
}

impl RevolutionDeflection {
    /// The element DOFs of element e in local form.
    fn local(&self, e: usize, xi: f64) -> ([f64; ELEMENT_DOFS], &Frustum) {
        let el = &self.meridian.elements[e];
        let mut g = [0.0; ELEMENT_DOFS];
        g.copy_from_slice(&self.dofs[STEP * e..STEP * e + ELEMENT_DOFS]);
        (to_local(el.cone(xi), &g), el)
    }

    /// Amplitudes at z on the cylinder (zero outside it).
    pub fn at(&self, z: f64) -> Amplitudes {
        let Some((e, xi)) = self.meridian.locate(z) else {
            return Amplitudes::default();
        };
        let (q, el) = self.local(e, xi);
        let f = fields(el.length(), xi, &q);
        Amplitudes {
            w: f.w.0,
            dw: f.w.1,
            v: f.v.0,
            u: f.u.0,
        }
    }

    /// Σ c_i d_i of deflections of one harmonic on one meridian (the first part's);
    /// empty parts give a zero deflection on an empty meridian.
    pub fn combination<'a>(parts: impl Iterator<Item = (f64, &'a RevolutionDeflection)>) -> Self {
        let mut out: Option<RevolutionDeflection> = None;
        for (c, d) in parts {
            let acc = out.get_or_insert_with(|| RevolutionDeflection {
                n: d.n,
                meridian: Arc::clone(&d.meridian),
                dofs: vec![0.0; d.dofs.len()],
            });
            debug_assert!(Arc::ptr_eq(&acc.meridian, &d.meridian) && acc.n == d.n);
            if c != 0.0 {
                for (a, x) in acc.dofs.iter_mut().zip(&d.dofs) {
                    *a += c * x;
                }
            }
        }
        out.unwrap_or_else(|| RevolutionDeflection {
            n: 0,
            meridian: Arc::new(Meridian {
                nodes: vec![(1.0, 0.0)],
                elements: Vec::new(),
                stiffness_powers: Vec::new(),
                cylinder: 0,
            }),
            dofs: vec![0.0; 4],
        })
    }

    /// Strain energy c_n ∫ ½ εᵀCε r ds, integrated from the strains of the solved
    /// fields (independently of the assembled matrix).
    pub fn strain_energy(&self) -> f64 {
        let cn = Frustum::circumference_factor(self.n);
        let mut sum = 0.0;
        for e in 0..self.meridian.elements.len() {
            for (xi, wg) in GAUSS5 {
                let (q, el) = self.local(e, xi);
                let cone = el.cone(xi);
                let eps = element::strains(self.n as f64, cone, &fields(el.length(), xi, &q));
                sum += wg * el.length() * cn * cone.r * el.section.energy_density(&eps);
            }
        }
        sum
    }

    /// The work fᵀx of a load vector on this deflection.
    pub fn work(&self, f: &[f64]) -> f64 {
        f.iter().zip(&self.dofs).map(|(a, b)| a * b).sum()
    }
}

#[cfg(test)]
mod tests;
