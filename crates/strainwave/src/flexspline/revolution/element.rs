//! The conical-frustum element of one Fourier harmonic: Sanders–Koiter strains, the
//! section's stiffness and the element matrices (see the module docs of
//! [`super`] for the derivation and the signs).

use super::super::hermite::{shape, shape_curvature, shape_slope};

/// The stiffness of a shell section per unit area.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Meridional membrane stiffness A_s, N/m (E h/(1 − ν²), plus the teeth's uniaxial
    /// share on a toothed rim).
    pub meridional: f64,
    /// Circumferential membrane stiffness A = E h/(1 − ν²), N/m.
    pub membrane: f64,
    /// Poisson's ratio ν.
    pub poisson: f64,
    /// Bending stiffness D = E h³/(12(1 − ν²)), N·m.
    pub bending: f64,
}

impl Section {
    /// An isotropic section of thickness `h`, plus `extra` N/m of uniaxial meridional
    /// membrane stiffness.
    pub fn isotropic(young: f64, poisson: f64, h: f64, extra: f64) -> Self {
        let a = young * h / (1.0 - poisson * poisson);
        Section {
            meridional: a + extra,
            membrane: a,
            poisson,
            bending: young * h.powi(3) / (12.0 * (1.0 - poisson * poisson)),
        }
    }

    /// σ = C ε for the generalised strains [ε_s, ε_φ, γ, κ_s, κ_φ, 2κ_sφ]: the resultants
    /// [N_s, N_φ, N_sφ, M_s, M_φ, M_sφ].
    pub fn stress(&self, e: &[f64; 6]) -> [f64; 6] {
        let (a, nu, d) = (self.membrane, self.poisson, self.bending);
        [
            self.meridional * e[0] + nu * a * e[1],
            nu * a * e[0] + a * e[1],
            0.5 * (1.0 - nu) * a * e[2],
            d * (e[3] + nu * e[4]),
            d * (nu * e[3] + e[4]),
            0.5 * (1.0 - nu) * d * e[5],
        ]
    }

    /// Strain energy per unit area ½ εᵀ C ε.
    pub(crate) fn energy_density(&self, e: &[f64; 6]) -> f64 {
        0.5 * self
            .stress(e)
            .iter()
            .zip(e)
            .map(|(s, x)| s * x)
            .sum::<f64>()
    }
}

/// The amplitudes of one harmonic and their meridional derivatives at a point:
/// u = U cos nφ, v = V sin nφ, w = W cos nφ (the cosine family).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Fields {
    /// U, U′.
    pub u: (f64, f64),
    /// V, V′.
    pub v: (f64, f64),
    /// W, W′, W″.
    pub w: (f64, f64, f64),
}

/// The local geometry of a conical meridian: radius r and direction cosines
/// r′ = dr/ds, z′ = dz/ds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cone {
    /// Parallel radius r, m.
    pub r: f64,
    /// dr/ds.
    pub dr: f64,
    /// dz/ds.
    pub dz: f64,
}

/// Sanders–Koiter strains of harmonic n on a cone (module docs, "Strains"):
/// the amplitudes of [ε_s, ε_φ, γ, κ_s, κ_φ, 2κ_sφ] (the first two and κ's with
/// cos nφ, γ and the twist with sin nφ).
pub fn strains(n: f64, c: Cone, f: &Fields) -> [f64; 6] {
    let Cone { r, dr, dz } = c;
    let (u, du) = f.u;
    let (v, dv) = f.v;
    let (w, dw, ddw) = f.w;
    let rotation_about_normal = 0.5 * (dv + (n * u + dr * v) / r);
    [
        du,
        (n * v + dr * u + dz * w) / r,
        dv - (n * u + dr * v) / r,
        -ddw,
        -dr * dw / r + (n * n * w + n * dz * v) / (r * r),
        2.0 * n * dw / r - 2.0 * dr * (n * w + dz * v) / (r * r)
            + dz * dv / r
            + dz / r * rotation_about_normal,
    ]
}

/// [`strains`] as a polynomial in the harmonic n: [S₀, S₁, S₂] with
/// ε(n) = S₀ + n S₁ + n² S₂ (only κ_φ has an n² term, n² W / r²).
pub fn strain_powers(c: Cone, f: &Fields) -> [[f64; 6]; 3] {
    let Cone { r, dr, dz } = c;
    let (u, du) = f.u;
    let (v, dv) = f.v;
    let (w, dw, ddw) = f.w;
    let rr = r * r;
    [
        [
            du,
            (dr * u + dz * w) / r,
            dv - dr * v / r,
            -ddw,
            -dr * dw / r,
            -2.0 * dr * dz * v / rr + dz * dv / r + dz / r * 0.5 * (dv + dr * v / r),
        ],
        [
            0.0,
            v / r,
            -u / r,
            0.0,
            dz * v / rr,
            2.0 * dw / r - 2.0 * dr * w / rr + dz / r * 0.5 * u / r,
        ],
        [0.0, 0.0, 0.0, 0.0, w / rr, 0.0],
    ]
}

/// Degrees of freedom of an element, local order: U_a, V_a, W_a, W′_a, then U and V at
/// ξ = 1/3 and 2/3, then U_b, V_b, W_b, W′_b.
pub(crate) const ELEMENT_DOFS: usize = 12;
/// Local positions of the four Lagrange values of U and V, and of the Hermite DOFs of W.
const U_AT: [usize; 4] = [0, 4, 6, 8];
const V_AT: [usize; 4] = [1, 5, 7, 9];
const W_AT: [usize; 4] = [2, 3, 10, 11];

/// Cubic Lagrange shape functions on ξ = 0, 1/3, 2/3, 1 and their ξ-derivatives.
fn lagrange(xi: f64) -> ([f64; 4], [f64; 4]) {
    let (a, b, c, d) = (xi, xi - 1.0 / 3.0, xi - 2.0 / 3.0, xi - 1.0);
    let n = [
        -4.5 * b * c * d,
        13.5 * a * c * d,
        -13.5 * a * b * d,
        4.5 * a * b * c,
    ];
    let dn = [
        -4.5 * (c * d + b * d + b * c),
        13.5 * (c * d + a * d + a * c),
        -13.5 * (b * d + a * d + a * b),
        4.5 * (b * c + a * c + a * b),
    ];
    (n, dn)
}

/// The fields at ξ of an element of length `l` for local DOFs `q`.
pub fn fields(l: f64, xi: f64, q: &[f64; ELEMENT_DOFS]) -> Fields {
    let (ln, dln) = lagrange(xi);
    let (h, dh, ddh) = (shape(l, xi), shape_slope(l, xi), shape_curvature(l, xi));
    let mut f = Fields::default();
    for i in 0..4 {
        f.u.0 += ln[i] * q[U_AT[i]];
        f.u.1 += dln[i] / l * q[U_AT[i]];
        f.v.0 += ln[i] * q[V_AT[i]];
        f.v.1 += dln[i] / l * q[V_AT[i]];
        f.w.0 += h[i] * q[W_AT[i]];
        f.w.1 += dh[i] * q[W_AT[i]];
        f.w.2 += ddh[i] * q[W_AT[i]];
    }
    f
}

/// Local DOFs from an end node's global DOFs (u_r, u_z, v, χ) and the interior ones:
/// U = r′u_r + z′u_z, W = z′u_r − r′u_z (module docs, "Degrees of freedom").
pub fn to_local(c: Cone, g: &[f64; ELEMENT_DOFS]) -> [f64; ELEMENT_DOFS] {
    let mut q = *g;
    for o in [0, 8] {
        q[o] = c.dr * g[o] + c.dz * g[o + 1];
        q[o + 1] = g[o + 2];
        q[o + 2] = c.dz * g[o] - c.dr * g[o + 1];
        q[o + 3] = g[o + 3];
    }
    q
}

/// The transpose of [`to_local`]: global forces from local ones.
pub(crate) fn to_global(c: Cone, f: &[f64; ELEMENT_DOFS]) -> [f64; ELEMENT_DOFS] {
    let mut g = *f;
    for o in [0, 8] {
        g[o] = c.dr * f[o] + c.dz * f[o + 2];
        g[o + 1] = c.dz * f[o] - c.dr * f[o + 2];
        g[o + 2] = f[o + 1];
        g[o + 3] = f[o + 3];
    }
    g
}

/// Gauss–Legendre points and weights on [0, 1] (5 points).
pub const GAUSS5: [(f64, f64); 5] = [
    (0.046_910_077_030_668, 0.118_463_442_528_095),
    (0.230_765_344_947_158, 0.239_314_335_249_683),
    (0.5, 0.284_444_444_444_444),
    (0.769_234_655_052_842, 0.239_314_335_249_683),
    (0.953_089_922_969_332, 0.118_463_442_528_095),
];

/// The element of a conical frustum from (r_a, z_a) to (r_b, z_b).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frustum {
    /// Start (r, z), m.
    pub a: (f64, f64),
    /// End (r, z), m.
    pub b: (f64, f64),
    /// The section.
    pub section: Section,
}

impl Frustum {
    /// Meridional length l.
    pub fn length(&self) -> f64 {
        (self.b.0 - self.a.0).hypot(self.b.1 - self.a.1)
    }

    /// The cone at ξ.
    pub fn cone(&self, xi: f64) -> Cone {
        let l = self.length();
        Cone {
            r: self.a.0 + (self.b.0 - self.a.0) * xi,
            dr: (self.b.0 - self.a.0) / l,
            dz: (self.b.1 - self.a.1) / l,
        }
    }

    /// ∫ over the parallel of cos² nφ (or sin²): π, or 2π for n = 0.
    pub fn circumference_factor(n: usize) -> f64 {
        if n == 0 {
            std::f64::consts::TAU
        } else {
            std::f64::consts::PI
        }
    }

    /// The fields of each unit global DOF at each Gauss point of [`GAUSS5`]: they do not
    /// depend on the harmonic ([`Self::stiffness`], [`Self::stiffness_powers`]).
    pub fn unit_fields(&self) -> UnitFields {
        let l = self.length();
        GAUSS5.map(|(xi, _)| {
            let cone = self.cone(xi);
            std::array::from_fn(|j| {
                let mut g = [0.0; ELEMENT_DOFS];
                g[j] = 1.0;
                fields(l, xi, &to_local(cone, &g))
            })
        })
    }

    /// Element stiffness in global DOFs: ∫ Bᵀ C B c_n r ds with c_n of
    /// [`Self::circumference_factor`], 5-point Gauss along the meridian, the strains B
    /// of harmonic n evaluated at each point (the reference for
    /// [`Self::stiffness_powers`]).
    pub fn stiffness(&self, n: usize) -> [[f64; ELEMENT_DOFS]; ELEMENT_DOFS] {
        let unit = self.unit_fields();
        let l = self.length();
        let nf = n as f64;
        let cn = Self::circumference_factor(n);
        let mut k = [[0.0; ELEMENT_DOFS]; ELEMENT_DOFS];
        for ((xi, wg), unit) in GAUSS5.into_iter().zip(&unit) {
            let cone = self.cone(xi);
            // Columns of B in global DOFs: the strains of each unit global DOF.
            let b: [[f64; 6]; ELEMENT_DOFS] = std::array::from_fn(|j| strains(nf, cone, &unit[j]));
            let scale = wg * l * cn * cone.r;
            let cb: [[f64; 6]; ELEMENT_DOFS] = b.map(|col| self.section.stress(&col));
            for (row, bi) in k.iter_mut().zip(&b) {
                for (kij, cbj) in row.iter_mut().zip(&cb) {
                    *kij += scale * bi.iter().zip(cbj).map(|(x, y)| x * y).sum::<f64>();
                }
            }
        }
        k
    }

    /// The element stiffness as a polynomial in the harmonic: K(n) = c_n Σ_p n^p K_p,
    /// p = 0 … 4, with K_p = Σ_{q+t=p} ∫ B_qᵀ C B_t r ds and B_q the strains' powers
    /// ([`strain_powers`]; the strains are quadratic in n, so the energy is quartic).
    /// Built once per element, it gives every harmonic's matrix in five products an
    /// entry ([`stiffness_at`]) instead of a Gauss sum over the strains of each n.
    pub fn stiffness_powers(&self) -> StiffnessPowers {
        let l = self.length();
        let mut k = [[[0.0; ELEMENT_DOFS]; ELEMENT_DOFS]; 5];
        for ((xi, wg), unit) in GAUSS5.into_iter().zip(self.unit_fields()) {
            let cone = self.cone(xi);
            // B_q's columns: the strain powers of each unit global DOF.
            let powers = unit.map(|f| strain_powers(cone, &f));
            let b: [[[f64; 6]; ELEMENT_DOFS]; 3] =
                std::array::from_fn(|q| std::array::from_fn(|j| powers[j][q]));
            let cb = b.map(|bq| bq.map(|col| self.section.stress(&col)));
            let scale = wg * l * cone.r;
            for (q, bq) in b.iter().enumerate() {
                for (t, cbt) in cb.iter().enumerate() {
                    for (row, bi) in k[q + t].iter_mut().zip(bq) {
                        for (kij, cbj) in row.iter_mut().zip(cbt) {
                            *kij += scale * bi.iter().zip(cbj).map(|(x, y)| x * y).sum::<f64>();
                        }
                    }
                }
            }
        }
        k
    }
}

/// An element stiffness's powers in the harmonic, [`Frustum::stiffness_powers`]:
/// `[p][i][j]` = (K_p)_ij.
pub(crate) type StiffnessPowers = [[[f64; ELEMENT_DOFS]; ELEMENT_DOFS]; 5];

/// Harmonic n's element stiffness c_n Σ_p n^p K_p from its powers (Horner in n).
pub fn stiffness_at(n: usize, k: &StiffnessPowers) -> [[f64; ELEMENT_DOFS]; ELEMENT_DOFS] {
    let nf = n as f64;
    let cn = Frustum::circumference_factor(n);
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let p = |q: usize| k[q][i][j];
            cn * ((((p(4) * nf + p(3)) * nf + p(2)) * nf + p(1)) * nf + p(0))
        })
    })
}

/// The fields of each unit global DOF of an element at each Gauss point,
/// [`Frustum::unit_fields`].
pub(crate) type UnitFields = [[Fields; ELEMENT_DOFS]; GAUSS5.len()];

#[cfg(test)]
mod tests {
    use super::*;

    /// A rigid-body motion of harmonic 0 or 1 as local amplitudes on a cone at
    /// (r, z): n = 1 translation along x, rotation about y, n = 0 translation along z.
    fn rigid(n: usize, kind: usize, c: Cone, z: f64) -> Fields {
        // Global (u_r, u_z, v) amplitudes and their s-derivatives (r′, z′ along s).
        let (ur, uz, v, dur, duz, dv) = match (n, kind) {
            // e_x = cos φ e_r − sin φ e_φ: u_r = 1, v = −1 (v = V sin φ).
            (1, 0) => (1.0, 0.0, -1.0, 0.0, 0.0, 0.0),
            // Ω e_y × X for the cosine family: u_r = z, u_z = −r, v = −z.
            (1, 1) => (z, -c.r, -z, c.dz, -c.dr, -c.dz),
            // e_z.
            (0, _) => (0.0, 1.0, 0.0, 0.0, 0.0, 0.0),
            _ => unreachable!(),
        };
        let u = (c.dr * ur + c.dz * uz, c.dr * dur + c.dz * duz);
        let w = c.dz * ur - c.dr * uz;
        let dw = c.dz * dur - c.dr * duz;
        Fields {
            u,
            v: (v, dv),
            w: (w, dw, 0.0),
        }
    }

    #[test]
    fn rigid_body_motions_have_no_strain_on_any_cone() {
        for (dr, dz) in [(0.0, 1.0), (-1.0, 0.0), (0.6, 0.8), (-0.28, -0.96)] {
            let c = Cone { r: 0.08, dr, dz };
            for (n, kind) in [(0, 0), (1, 0), (1, 1)] {
                let e = strains(n as f64, c, &rigid(n, kind, c, 0.013));
                for (i, x) in e.iter().enumerate() {
                    let scale = if i < 3 { 1.0 } else { 1.0 / c.r };
                    assert!(
                        x.abs() < 1e-14 * scale.max(1.0),
                        "cone {dr},{dz} n {n} kind {kind} strain {i}: {x}"
                    );
                }
            }
        }
    }

    #[test]
    fn sanders_strains_of_a_cylinder_are_the_textbook_ones() {
        // Sanders (1959) on a cylinder of radius R, x axial:
        // 2κ_xθ = (−2 w_xθ + (3/2) v_x − (1/2) u_θ/R)/R, κ_θ = −(w_θθ − v_θ)/R².
        let (r, n) = (0.08, 3.0);
        let f = Fields {
            u: (0.3, -0.2),
            v: (0.7, 0.4),
            w: (-0.5, 0.9, 1.3),
        };
        let e = strains(
            n,
            Cone {
                r,
                dr: 0.0,
                dz: 1.0,
            },
            &f,
        );
        // Cosine family: w_xθ = −n W′ sin, v_x = V′ sin, u_θ = −n U sin.
        let twist = (2.0 * n * f.w.1 + 1.5 * f.v.1 + 0.5 * n * f.u.0 / r) / r;
        assert!((e[5] - twist).abs() < 1e-12);
        assert!((e[4] - (n * n * f.w.0 + n * f.v.0) / (r * r)).abs() < 1e-12);
        assert!((e[1] - (n * f.v.0 + f.w.0) / r).abs() < 1e-12);
        assert!((e[2] - (f.v.1 - n * f.u.0 / r)).abs() < 1e-12);
    }

    /// The strains' powers in n sum to the strains of every harmonic, on a cylinder, a
    /// cone and a flat ring.
    #[test]
    fn the_strains_are_their_powers_summed() {
        let f = Fields {
            u: (0.3, -0.2),
            v: (0.7, 0.4),
            w: (-0.5, 0.9, 1.3),
        };
        for (dr, dz) in [(0.0, 1.0), (0.6, 0.8), (-1.0, 0.0)] {
            let c = Cone { r: 0.08, dr, dz };
            let [s0, s1, s2] = strain_powers(c, &f);
            for n in [0.0, 1.0, 2.0, 7.0, 128.0] {
                let e = strains(n, c, &f);
                for k in 0..6 {
                    let sum = s0[k] + n * s1[k] + n * n * s2[k];
                    assert!((e[k] - sum).abs() <= 1e-13 * e[k].abs().max(1.0), "{n} {k}");
                }
            }
        }
    }

    /// Every harmonic's element stiffness from the powers is the Gauss sum over that
    /// harmonic's strains, to 10⁻¹³ of its largest entry (n = 0 … 300, a toothed rim's
    /// cylinder, a cone and a flat disc); it fails if a power is left out.
    #[test]
    fn the_stiffness_powers_give_each_harmonics_stiffness() {
        let section = Section::isotropic(2.06e11, 0.3, 0.0016, 3.0e7);
        for (a, b) in [
            ((0.08, 0.0), (0.08, 0.004)),
            ((0.08, 0.0), (0.075, 0.003)),
            ((0.08, 0.0), (0.07, 0.0)),
        ] {
            let el = Frustum { a, b, section };
            let powers = el.stiffness_powers();
            for n in 0..=300 {
                let (direct, from) = (el.stiffness(n), stiffness_at(n, &powers));
                let largest = direct.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
                for (x, y) in direct.iter().flatten().zip(from.iter().flatten()) {
                    assert!((x - y).abs() <= 1e-13 * largest, "n = {n}: {x} against {y}");
                }
            }
        }
    }

    #[test]
    fn the_element_interpolates_its_nodal_values() {
        let mut q = [0.0; ELEMENT_DOFS];
        for (i, v) in q.iter_mut().enumerate() {
            *v = i as f64 + 1.0;
        }
        let l = 0.004;
        let a = fields(l, 0.0, &q);
        let b = fields(l, 1.0, &q);
        let third = fields(l, 1.0 / 3.0, &q);
        assert!((a.u.0 - q[0]).abs() < 1e-12 && (a.v.0 - q[1]).abs() < 1e-12);
        assert!((a.w.0 - q[2]).abs() < 1e-12 && (a.w.1 - q[3]).abs() < 1e-9);
        assert!((b.u.0 - q[8]).abs() < 1e-12 && (b.w.0 - q[10]).abs() < 1e-12);
        assert!((third.u.0 - q[4]).abs() < 1e-12 && (third.v.0 - q[5]).abs() < 1e-12);
        let g = to_global(
            Cone {
                r: 0.1,
                dr: 0.6,
                dz: 0.8,
            },
            &q,
        );
        let back = to_local(
            Cone {
                r: 0.1,
                dr: 0.6,
                dz: 0.8,
            },
            &g,
        );
        // T is orthogonal on the end nodes: Tᵀ then T gives back q.
        for (x, y) in q.iter().zip(&back) {
            assert!((x - y).abs() < 1e-12);
        }
    }
}
