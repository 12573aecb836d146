//! Classical Hertz theory of an elliptical point contact between two elastic bodies
//! (Hertz 1881; Harris & Kotzalas, "Rolling Bearing Analysis", 5th ed. 2007, vol. 1,
//! chapters "Rolling bearing macrogeometry" and "Contact stress and deformation";
//! Hamrock & Dowson, "Ball Bearing Mechanics", NASA TM-81691, 1981, ch. 3).
//!
//! Conventions:
//! - Each body has two principal curvatures at the contact point, in two principal
//!   planes shared by both bodies (true for a ball on any surface). Convex is
//!   positive, concave negative: a raceway groove has curvature −1/r_g.
//! - The plane sums A' = ρ_1,1 + ρ_2,1 and B' = ρ_1,2 + ρ_2,2 must both be positive,
//!   otherwise the bodies are conformal in that plane and do not touch at a point.
//! - The curvature sum is Σρ = A' + B' and the reduced radius R = 1/Σρ.
//! - E' is the effective modulus of Hamrock & Dowson,
//!   2/E' = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂, which is twice the E* of Johnson.
//! - κ = a/b ≥ 1 is the ellipticity; the major semi-axis a lies in the principal
//!   plane with the smaller curvature sum (across the rolling direction for a ball
//!   in a groove).
//! - The complete elliptic integrals K(e), E(e) take the modulus e, e² = 1 − 1/κ².
//!
//! SI throughout: metres, newtons, pascals.

use std::f64::consts::PI;

use crate::checks::{finite, positive};
use crate::error::{Error, Result};

/// Elastic constants of one body: Young's modulus E (Pa) and Poisson's ratio ν.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Elastic {
    young_modulus: f64,
    poisson_ratio: f64,
}

impl Elastic {
    /// An isotropic elastic body; E must be positive and −1 < ν ≤ 0.5.
    pub fn new(young_modulus: f64, poisson_ratio: f64) -> Result<Self> {
        positive("young_modulus", young_modulus)?;
        finite("poisson_ratio", poisson_ratio)?;
        if !(poisson_ratio > -1.0 && poisson_ratio <= 0.5) {
            return Err(Error::invalid(
                "poisson_ratio",
                poisson_ratio,
                "must lie in (-1, 0.5]",
            ));
        }
        Ok(Self {
            young_modulus,
            poisson_ratio,
        })
    }

    /// Young's modulus E, Pa.
    pub fn young_modulus(&self) -> f64 {
        self.young_modulus
    }

    /// Poisson's ratio ν.
    pub fn poisson_ratio(&self) -> f64 {
        self.poisson_ratio
    }

    /// (1 − ν²)/E, the half-space compliance factor.
    fn compliance(&self) -> f64 {
        (1.0 - self.poisson_ratio * self.poisson_ratio) / self.young_modulus
    }
}

/// Effective modulus of two bodies (Hamrock & Dowson 1981, ch. 3; Harris & Kotzalas
/// "Contact stress and deformation" write the same sum as Σ(1 − ν²)/E):
/// E' = 2 / [(1 − ν₁²)/E₁ + (1 − ν₂²)/E₂].
/// Note E' = 2E*, with E* the reduced modulus of Johnson's "Contact Mechanics".
pub(crate) fn effective_modulus(body_1: &Elastic, body_2: &Elastic) -> f64 {
    2.0 / (body_1.compliance() + body_2.compliance())
}

/// Principal curvatures of one body at the contact point, 1/m, in the two principal
/// planes shared by both bodies; convex positive, concave negative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Curvatures {
    /// Curvature in principal plane 1 (for a bearing: the rolling direction).
    pub plane_1: f64,
    /// Curvature in principal plane 2 (for a bearing: across the groove).
    pub plane_2: f64,
}

impl Curvatures {
    /// A sphere of radius r: ρ₁ = ρ₂ = 1/r (a negative r is a spherical seat).
    pub fn sphere(radius: f64) -> Self {
        Self {
            plane_1: 1.0 / radius,
            plane_2: 1.0 / radius,
        }
    }

    /// A flat surface: ρ₁ = ρ₂ = 0.
    pub fn flat() -> Self {
        Self {
            plane_1: 0.0,
            plane_2: 0.0,
        }
    }
}

/// Curvature sum (Harris & Kotzalas, "Rolling bearing macrogeometry"):
/// Σρ = ρ_I1 + ρ_I2 + ρ_II1 + ρ_II2, 1/m. The reduced radius is R = 1/Σρ.
pub(crate) fn curvature_sum(body_1: Curvatures, body_2: Curvatures) -> f64 {
    body_1.plane_1 + body_1.plane_2 + body_2.plane_1 + body_2.plane_2
}

/// Curvature difference (Harris & Kotzalas, "Rolling bearing macrogeometry"):
/// F(ρ) = |(ρ_I1 − ρ_I2) + (ρ_II1 − ρ_II2)| / Σρ, in [0, 1) for a point contact.
/// The absolute value makes it independent of which plane is called 1.
/// NaN when Σρ = 0 (no point contact).
pub(crate) fn curvature_difference(body_1: Curvatures, body_2: Curvatures) -> f64 {
    let diff = (body_1.plane_1 - body_1.plane_2) + (body_2.plane_1 - body_2.plane_2);
    diff.abs() / curvature_sum(body_1, body_2)
}

/// Sums of the arithmetic-geometric mean of 1 and the complementary modulus k' (Abramowitz
/// & Stegun 17.6): K = π/(2 a_N), and with c₀² = 1 − k'², c_n = c_{n−1}²/(4a_n),
/// S = Σ_{n≥0} 2^{n−1} c_n² (so E = K (1 − S)) and T = Σ_{n≥1} 2^n c_n².
/// c_n is formed without subtraction, so all three are accurate to rounding.
struct Agm {
    k: f64,
    s: f64,
    t: f64,
    m: f64,
}

fn agm(complementary_modulus: f64) -> Agm {
    let kc = complementary_modulus;
    let m = (1.0 - kc) * (1.0 + kc);
    let (mut a, mut b, mut c) = (1.0_f64, kc, m.sqrt());
    let (mut s, mut t, mut weight) = (0.5 * m, 0.0, 1.0);
    for _ in 0..64 {
        let a_next = 0.5 * (a + b);
        b = (a * b).sqrt();
        c = c * c / (4.0 * a_next);
        a = a_next;
        let c2 = c * c;
        s += weight * c2;
        t += 2.0 * weight * c2;
        weight *= 2.0;
        if weight * c2 <= f64::EPSILON * f64::EPSILON * s.max(f64::MIN_POSITIVE) {
            break;
        }
    }
    Agm {
        k: PI / (2.0 * a),
        s,
        t,
        m,
    }
}

/// Complete elliptic integrals of the first and second kind with modulus e,
/// K(e) = ∫₀^{π/2} dθ / √(1 − e² sin²θ) and E(e) = ∫₀^{π/2} √(1 − e² sin²θ) dθ,
/// by the arithmetic-geometric mean (Abramowitz & Stegun 17.6.1–17.6.4; exact to
/// rounding, quadratic convergence). Returns (K, E); 0 ≤ e < 1.
pub fn complete_elliptic_integrals(modulus: f64) -> Result<(f64, f64)> {
    finite("modulus", modulus)?;
    if !(0.0..1.0).contains(&modulus) {
        return Err(Error::invalid("modulus", modulus, "must lie in [0, 1)"));
    }
    let g = agm(((1.0 - modulus) * (1.0 + modulus)).sqrt());
    Ok((g.k, g.k * (1.0 - g.s)))
}

/// The Hertz relation between ellipticity and curvature difference (Hertz 1881;
/// Harris & Kotzalas, "Contact stress and deformation"; Hamrock & Dowson ch. 3):
/// F(ρ) = [(κ² + 1) E(e) − 2 K(e)] / [(κ² − 1) E(e)],  e² = 1 − 1/κ².
/// Evaluated in the cancellation-free form F = (S − T/e²)/(1 − S) of the AGM sums,
/// so it stays accurate as κ → 1 (where F ≈ 3e²/8). NaN for κ < 1 or non-finite κ.
pub(crate) fn curvature_difference_of_ellipticity(kappa: f64) -> f64 {
    if !(kappa.is_finite() && kappa >= 1.0) {
        return f64::NAN;
    }
    let g = agm(1.0 / kappa);
    if g.m == 0.0 {
        return 0.0;
    }
    (g.s - g.t / g.m) / (1.0 - g.s)
}

/// Hamrock & Brewe (1983) fit of the ellipticity, used only as the starting value of
/// the exact solve: κ ≈ 1.0339 (R_y/R_x)^0.636, with R_y/R_x = (1 + F)/(1 − F).
pub(crate) fn hamrock_brewe_ellipticity(curvature_difference: f64) -> f64 {
    let f = curvature_difference;
    1.0339 * ((1.0 + f) / (1.0 - f)).powf(0.636)
}

/// The ellipticity κ = a/b ≥ 1 that satisfies the exact Hertz relation
/// F(ρ) = [(κ² + 1)E − 2K]/[(κ² − 1)E] for the given curvature difference
/// (Harris & Kotzalas, "Contact stress and deformation"). F(κ) rises monotonically
/// from 0 at κ = 1 towards 1, so a bracket grown from the Hamrock–Brewe estimate is
/// bisected to rounding.
pub fn ellipticity(curvature_difference: f64) -> Result<f64> {
    let target = finite("curvature_difference", curvature_difference)?;
    if !(0.0..1.0).contains(&target) {
        return Err(Error::invalid(
            "curvature_difference",
            target,
            "must lie in [0, 1) for a point contact",
        ));
    }
    if target == 0.0 {
        return Ok(1.0);
    }
    let residual = |kappa: f64| curvature_difference_of_ellipticity(kappa) - target;
    let (mut lo, mut hi) = bracket_ellipticity(target, &residual)?;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if residual(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// A bracket [lo, hi] of the ellipticity with residual(lo) ≤ 0 ≤ residual(hi).
fn bracket_ellipticity(target: f64, residual: &impl Fn(f64) -> f64) -> Result<(f64, f64)> {
    let start = hamrock_brewe_ellipticity(target).max(1.0);
    let mut lo = (start / 1.25).max(1.0);
    while residual(lo) > 0.0 {
        lo = (lo / 2.0).max(1.0);
    }
    let mut hi = start * 1.25;
    while residual(hi) < 0.0 {
        hi *= 2.0;
        if !hi.is_finite() {
            return Err(Error::invalid(
                "curvature_difference",
                target,
                "too close to 1: the contact ellipse is unbounded",
            ));
        }
    }
    Ok((lo, hi))
}

/// Which principal plane holds the major semi-axis a of the contact ellipse.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Plane {
    /// Principal plane 1 (the rolling direction for a bearing).
    First,
    /// Principal plane 2 (across the groove for a bearing).
    Second,
}

/// Which raceway a ball touches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Race {
    /// Inner raceway: convex in the rolling direction.
    Inner,
    /// Outer raceway: concave in the rolling direction.
    Outer,
}

/// Contact ellipse, pressure and approach of a Hertz point contact under one load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HertzSolution {
    /// Major semi-axis a, m.
    pub semi_major: f64,
    /// Minor semi-axis b, m.
    pub semi_minor: f64,
    /// Maximum (central) pressure p₀ = 3Q/(2πab), Pa.
    pub max_pressure: f64,
    /// Mutual approach δ of distant points of the two bodies, m.
    pub approach: f64,
}

/// A Hertz elliptical point contact: geometry, ellipticity and elastic modulus, ready
/// to be loaded. Everything that does not depend on the load is solved once here.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointContact {
    curvature_sum: f64,
    curvature_difference: f64,
    major_axis_plane: Plane,
    ellipticity: f64,
    elliptic_k: f64,
    elliptic_e: f64,
    effective_modulus: f64,
}

impl PointContact {
    /// The contact of two bodies with the given principal curvatures (common
    /// principal planes) and elastic constants. Solves the ellipticity exactly from
    /// F(ρ) (see [`ellipticity`]) and evaluates K(e), E(e) there.
    pub fn new(
        body_1: Curvatures,
        body_2: Curvatures,
        elastic_1: &Elastic,
        elastic_2: &Elastic,
    ) -> Result<Self> {
        for c in [
            body_1.plane_1,
            body_1.plane_2,
            body_2.plane_1,
            body_2.plane_2,
        ] {
            finite("curvature", c)?;
        }
        let sum_1 = body_1.plane_1 + body_2.plane_1;
        let sum_2 = body_1.plane_2 + body_2.plane_2;
        for (plane, sum) in [("1", sum_1), ("2", sum_2)] {
            if sum <= 0.0 {
                return Err(Error::invalid(
                    "curvature",
                    format!("{sum} 1/m in plane {plane}"),
                    "the curvature sum of both bodies in each principal plane must be \
                     positive: otherwise the surfaces are conformal and there is no point contact",
                ));
            }
        }
        let difference = curvature_difference(body_1, body_2);
        let kappa = ellipticity(difference)?;
        let g = agm(1.0 / kappa);
        Ok(Self {
            curvature_sum: sum_1 + sum_2,
            curvature_difference: difference,
            major_axis_plane: if sum_1 <= sum_2 {
                Plane::First
            } else {
                Plane::Second
            },
            ellipticity: kappa,
            elliptic_k: g.k,
            elliptic_e: g.k * (1.0 - g.s),
            effective_modulus: effective_modulus(elastic_1, elastic_2),
        })
    }

    /// A ball of diameter D_w in a raceway groove of radius r_g = f·D_w, on a race
    /// whose surface at the contact is at radius R from the bearing axis (contact
    /// angle 0). Curvatures (Harris & Kotzalas, "Rolling bearing macrogeometry"):
    /// ball ρ_I1 = ρ_I2 = 2/D_w; race ρ_II1 = +1/R (inner, convex) or −1/R (outer,
    /// concave) in the rolling direction, ρ_II2 = −1/(f D_w) across the groove.
    /// Needs f > 1/2 and, for the outer race, R > D_w/2.
    pub fn ball_on_race(
        ball_diameter: f64,
        groove_ratio: f64,
        race_radius: f64,
        race: Race,
        ball: &Elastic,
        ring: &Elastic,
    ) -> Result<Self> {
        positive("ball_diameter", ball_diameter)?;
        finite("groove_ratio", groove_ratio)?;
        if groove_ratio <= 0.5 {
            return Err(Error::invalid(
                "groove_ratio",
                groove_ratio,
                "the groove radius must exceed the ball radius (f > 0.5)",
            ));
        }
        positive("race_radius", race_radius)?;
        if race == Race::Outer && race_radius <= 0.5 * ball_diameter {
            return Err(Error::invalid(
                "race_radius",
                race_radius,
                "the outer race radius must exceed the ball radius",
            ));
        }
        let rolling = match race {
            Race::Inner => 1.0 / race_radius,
            Race::Outer => -1.0 / race_radius,
        };
        let groove = Curvatures {
            plane_1: rolling,
            plane_2: -1.0 / (groove_ratio * ball_diameter),
        };
        Self::new(Curvatures::sphere(0.5 * ball_diameter), groove, ball, ring)
    }

    /// Curvature sum Σρ, 1/m.
    pub fn curvature_sum(&self) -> f64 {
        self.curvature_sum
    }

    /// Reduced radius R = 1/Σρ, m.
    pub fn reduced_radius(&self) -> f64 {
        1.0 / self.curvature_sum
    }

    /// Curvature difference F(ρ).
    pub fn curvature_difference(&self) -> f64 {
        self.curvature_difference
    }

    /// Ellipticity κ = a/b.
    pub fn ellipticity(&self) -> f64 {
        self.ellipticity
    }

    /// The principal plane that holds the major semi-axis a.
    pub fn major_axis_plane(&self) -> Plane {
        self.major_axis_plane
    }

    /// Complete elliptic integral of the first kind K(e) at the solved κ.
    pub fn elliptic_k(&self) -> f64 {
        self.elliptic_k
    }

    /// Complete elliptic integral of the second kind E(e) at the solved κ.
    pub fn elliptic_e(&self) -> f64 {
        self.elliptic_e
    }

    /// Effective modulus E', Pa.
    pub fn effective_modulus(&self) -> f64 {
        self.effective_modulus
    }

    /// Contact ellipse, maximum pressure and approach under a normal load Q ≥ 0
    /// (Hamrock & Dowson 1981, ch. 3; equivalent to Harris & Kotzalas's a*, b*, δ*):
    /// a = (6 κ² E Q R / (π E'))^{1/3},  b = (6 E Q R / (π κ E'))^{1/3},
    /// δ = K [ (9 / (2 E R)) (Q / (π κ E'))² ]^{1/3},  p₀ = 3Q / (2π a b),
    /// with R = 1/Σρ. For κ = 1 these reduce to Hertz's circular contact
    /// a = (3QR/E')^{1/3} = (3Q R_J/(4E*))^{1/3} with R_J = 2R, E* = E'/2.
    pub fn solve(&self, load: f64) -> Result<HertzSolution> {
        finite("load", load)?;
        if load < 0.0 {
            return Err(Error::invalid(
                "load",
                load,
                "a Hertz contact carries compression only (load ≥ 0)",
            ));
        }
        let (kappa, e, r, ep) = (
            self.ellipticity,
            self.elliptic_e,
            self.reduced_radius(),
            self.effective_modulus,
        );
        let a = (6.0 * kappa * kappa * e * load * r / (PI * ep)).cbrt();
        let b = (6.0 * e * load * r / (PI * kappa * ep)).cbrt();
        let q = load / (PI * kappa * ep);
        let approach = self.elliptic_k * (9.0 / (2.0 * e * r) * q * q).cbrt();
        let max_pressure = if load == 0.0 {
            0.0
        } else {
            3.0 * load / (2.0 * PI * a * b)
        };
        Ok(HertzSolution {
            semi_major: a,
            semi_minor: b,
            max_pressure,
            approach,
        })
    }

    /// The approach δ under a load Q ≥ 0, m (see [`PointContact::solve`]).
    pub fn approach(&self, load: f64) -> Result<f64> {
        Ok(self.solve(load)?.approach)
    }

    /// Load–deflection constant K of Q = K δ^{3/2}, N/m^{3/2} (Hamrock & Dowson 1981,
    /// ch. 3; Harris & Kotzalas, "Contact stress and deformation"):
    /// K = π κ E' √(2 E R / (9 K³)), the inverse of the approach formula of
    /// [`PointContact::solve`].
    pub fn stiffness(&self) -> f64 {
        let (e, k) = (self.elliptic_e, self.elliptic_k);
        PI * self.ellipticity
            * self.effective_modulus
            * (2.0 * e * self.reduced_radius() / (9.0 * k * k * k)).sqrt()
    }

    /// The load Q = K δ^{3/2} at an approach δ; zero for δ ≤ 0 (no tension).
    pub fn load_at_approach(&self, approach: f64) -> f64 {
        hertz_load(self.stiffness(), approach)
    }
}

/// Q = K δ^{3/2} for δ > 0, zero for δ ≤ 0; NaN stays NaN.
fn hertz_load(stiffness: f64, approach: f64) -> f64 {
    if approach <= 0.0 {
        0.0
    } else {
        stiffness * approach * approach.sqrt()
    }
}

/// Series combination of two Hertz contacts that carry the same load (a ball between
/// two raceways; Harris & Kotzalas, "Distribution of internal loading"):
/// δ = δ_i + δ_o = Q^{2/3}(K_i^{−2/3} + K_o^{−2/3}), so Q = K δ^{3/2} with
/// K = (K_i^{−2/3} + K_o^{−2/3})^{−3/2}.
pub fn series_stiffness(stiffness_1: f64, stiffness_2: f64) -> f64 {
    (stiffness_1.powf(-2.0 / 3.0) + stiffness_2.powf(-2.0 / 3.0)).powf(-1.5)
}

/// The two contacts of one ball: inner and outer raceway, in series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallContacts {
    /// Ball on the inner raceway.
    pub inner: PointContact,
    /// Ball on the outer raceway.
    pub outer: PointContact,
}

impl BallContacts {
    /// Both contacts of a ball of diameter D_w with groove ratios f_i, f_o and race
    /// radii R_i (inner, convex) and R_o (outer, concave) at the contact points; see
    /// [`PointContact::ball_on_race`].
    pub fn new(
        ball_diameter: f64,
        groove_ratio_inner: f64,
        groove_ratio_outer: f64,
        inner_race_radius: f64,
        outer_race_radius: f64,
        ball: &Elastic,
        rings: &Elastic,
    ) -> Result<Self> {
        let contact =
            |f, r, race| PointContact::ball_on_race(ball_diameter, f, r, race, ball, rings);
        Ok(Self {
            inner: contact(groove_ratio_inner, inner_race_radius, Race::Inner)
                .map_err(|e| rename(e, "groove_ratio", "groove_ratio_inner"))
                .map_err(|e| rename(e, "race_radius", "inner_race_radius"))?,
            outer: contact(groove_ratio_outer, outer_race_radius, Race::Outer)
                .map_err(|e| rename(e, "groove_ratio", "groove_ratio_outer"))
                .map_err(|e| rename(e, "race_radius", "outer_race_radius"))?,
        })
    }

    /// Load–deflection constant of the ball, K = (K_i^{−2/3} + K_o^{−2/3})^{−3/2}
    /// ([`series_stiffness`]), N/m^{3/2}.
    pub fn stiffness(&self) -> f64 {
        series_stiffness(self.inner.stiffness(), self.outer.stiffness())
    }

    /// Total approach δ_i + δ_o of the ball under a load Q ≥ 0, m.
    pub fn approach(&self, load: f64) -> Result<f64> {
        Ok(self.inner.approach(load)? + self.outer.approach(load)?)
    }

    /// The ball load Q = K δ^{3/2} at a total approach δ; zero for δ ≤ 0.
    pub fn load_at_approach(&self, approach: f64) -> f64 {
        hertz_load(self.stiffness(), approach)
    }
}

/// Gives an invalid-value error the caller's name for the parameter.
fn rename(error: Error, from: &str, to: &str) -> Error {
    match error {
        Error::Invalid { key, value, reason } if key == from => Error::Invalid {
            key: to.to_string(),
            value,
            reason,
        },
        other => other,
    }
}

#[cfg(test)]
mod tests;
