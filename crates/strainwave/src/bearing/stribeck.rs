//! Load distribution of a radial ball bearing with rigid rings under a radial load
//! (Stribeck 1901; Harris & Kotzalas, "Rolling Bearing Analysis", 5th ed. 2007,
//! vol. 1, "Distribution of internal loading in statically loaded bearings"). This is
//! the classical check of the ball law (docs/model.md §9), not the flexible bearing of the
//! wave generator.
//!
//! Model: n balls equally spaced, ball j at ψ_j = 2πj/n from the load line (ball 0
//! on it). The inner ring moves by δ_r along the load relative to the outer ring;
//! ball j is compressed by δ_j = δ_r cos ψ_j − c, where c is the **radial**
//! clearance (half of Harris's diametral clearance P_d: c = P_d/2). A ball carries
//! Q_j = K δ_j^{3/2} if δ_j > 0 and nothing otherwise; K is the load–deflection
//! constant of the ball (both contacts in series, see
//! [`crate::contact::hertz::BallContacts::stiffness`]). A negative c is a radial
//! preload. Equilibrium: Σ Q_j cos ψ_j = F_r.

use std::f64::consts::PI;

use crate::checks::{finite, positive};
use crate::error::{Error, Result};

/// A radial ball bearing with rigid rings: ball count, ball stiffness, clearance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidRingBearing {
    ball_count: usize,
    ball_stiffness: f64,
    radial_clearance: f64,
}

/// The solved load distribution of a [`RigidRingBearing`] under a radial load.
#[derive(Debug, Clone, PartialEq)]
pub struct RadialLoadDistribution {
    /// Radial displacement δ_r of the inner ring along the load, m.
    pub radial_displacement: f64,
    /// Radial clearance c used, m.
    pub radial_clearance: f64,
    /// Ball angles ψ_j = 2πj/n from the load line, rad.
    pub ball_angles: Vec<f64>,
    /// Ball loads Q_j, N (zero for unloaded balls).
    pub ball_loads: Vec<f64>,
}

impl RadialLoadDistribution {
    /// The largest ball load Q_max (the ball on the load line), N.
    pub fn max_load(&self) -> f64 {
        self.ball_loads.iter().copied().fold(0.0, f64::max)
    }

    /// Number of balls that carry load.
    pub fn loaded_count(&self) -> usize {
        self.ball_loads.iter().filter(|&&q| q > 0.0).count()
    }

    /// The radial reaction Σ Q_j cos ψ_j, N; equals F_r at equilibrium.
    pub fn radial_reaction(&self) -> f64 {
        self.ball_angles
            .iter()
            .zip(&self.ball_loads)
            .map(|(psi, q)| q * psi.cos())
            .sum()
    }

    /// Half-angle ψ_l of the loaded zone, cos ψ_l = c/δ_r (Harris & Kotzalas);
    /// π when every ball is loaded (preload larger than the displacement).
    pub fn load_zone_half_angle(&self) -> f64 {
        let ratio = self.radial_clearance / self.radial_displacement;
        if ratio <= -1.0 {
            PI
        } else {
            ratio.min(1.0).acos()
        }
    }

    /// Harris's load-distribution factor ε = (1 − c/δ_r)/2 (ε = 1/2 without
    /// clearance: half the circle loaded).
    pub fn load_factor(&self) -> f64 {
        0.5 * (1.0 - self.radial_clearance / self.radial_displacement)
    }
}

impl RigidRingBearing {
    /// A bearing of n ≥ 3 balls, each with Q = K δ^{3/2} (K > 0, N/m^{3/2}), and
    /// radial clearance c (m; negative for preload).
    pub fn new(ball_count: usize, ball_stiffness: f64, radial_clearance: f64) -> Result<Self> {
        if ball_count < 3 {
            return Err(Error::invalid(
                "ball_count",
                ball_count,
                "a radial bearing needs at least 3 balls",
            ));
        }
        positive("ball_stiffness", ball_stiffness)?;
        finite("radial_clearance", radial_clearance)?;
        Ok(Self {
            ball_count,
            ball_stiffness,
            radial_clearance,
        })
    }

    /// Ball angles ψ_j = 2πj/n, rad.
    pub fn ball_angles(&self) -> Vec<f64> {
        let n = self.ball_count as f64;
        (0..self.ball_count)
            .map(|j| 2.0 * PI * j as f64 / n)
            .collect()
    }

    /// cos ψ_j of every ball, exactly zero for a ball at a quarter turn (so that, with
    /// no clearance, a ball at ψ = ±90° touches without load instead of carrying a
    /// rounding-error load).
    fn ball_cosines(&self) -> Vec<f64> {
        let n = self.ball_count;
        (0..n)
            .map(|j| {
                let quarter = (4 * j) % n == 0 && ((4 * j) / n) % 2 == 1;
                if quarter {
                    0.0
                } else {
                    (2.0 * PI * j as f64 / n as f64).cos()
                }
            })
            .collect()
    }

    /// Compression of a ball with cos ψ for a ring displacement δ_r:
    /// δ = δ_r cos ψ − c.
    fn compression(&self, displacement: f64, cos_psi: f64) -> f64 {
        displacement * cos_psi - self.radial_clearance
    }

    /// Ball loads Q_j = K max(δ_r cos ψ_j − c, 0)^{3/2} for a displacement δ_r.
    pub fn ball_loads(&self, displacement: f64) -> Vec<f64> {
        self.ball_cosines()
            .into_iter()
            .map(|cos| {
                let delta = self.compression(displacement, cos);
                if delta > 0.0 {
                    self.ball_stiffness * delta * delta.sqrt()
                } else {
                    0.0
                }
            })
            .collect()
    }

    /// Radial reaction Σ Q_j cos ψ_j and its derivative Σ (3/2) K δ_j^{1/2} cos² ψ_j
    /// with respect to δ_r. The reaction never decreases with δ_r.
    fn reaction(&self, displacement: f64) -> (f64, f64) {
        let k = self.ball_stiffness;
        self.ball_cosines()
            .into_iter()
            .fold((0.0, 0.0), |(force, slope), cos| {
                let delta = self.compression(displacement, cos);
                if delta > 0.0 {
                    let root = delta.sqrt();
                    (
                        force + k * delta * root * cos,
                        slope + 1.5 * k * root * cos * cos,
                    )
                } else {
                    (force, slope)
                }
            })
    }

    /// A bracket [lo, hi] of δ_r with reaction(lo) ≤ F_r ≤ reaction(hi). At
    /// lo = max(c, 0) the reaction is zero (no ball compressed, or a symmetric
    /// preload); hi starts where the ball on the load line alone carries F_r.
    fn bracket(&self, radial_load: f64) -> Result<(f64, f64)> {
        let lo = self.radial_clearance.max(0.0);
        let reach = (radial_load / self.ball_stiffness).powf(2.0 / 3.0);
        let mut hi = lo + reach + self.radial_clearance.abs();
        for _ in 0..200 {
            if self.reaction(hi).0 >= radial_load {
                return Ok((lo, hi));
            }
            hi = lo + 2.0 * (hi - lo);
        }
        Err(Error::invalid(
            "radial_load",
            radial_load,
            "no ring displacement carries this load",
        ))
    }

    /// Solves Σ_j K (δ_r cos ψ_j − c)_+^{3/2} cos ψ_j = F_r for δ_r (Harris &
    /// Kotzalas) by Newton's method kept inside a shrinking bracket (a bisection step
    /// whenever Newton would leave it), to |residual| ≤ 1e-13 F_r or a bracket of a
    /// few ulps. Without clearance and for many balls Q_max ≈ 4.37 F_r/n (Stribeck).
    pub fn radial_load_distribution(&self, radial_load: f64) -> Result<RadialLoadDistribution> {
        positive("radial_load", radial_load)?;
        let (mut lo, mut hi) = self.bracket(radial_load)?;
        let mut x = hi;
        for _ in 0..200 {
            let (force, slope) = self.reaction(x);
            let residual = force - radial_load;
            if residual.abs() <= 1e-13 * radial_load {
                return Ok(self.distribution(x));
            }
            if residual < 0.0 {
                lo = x;
            } else {
                hi = x;
            }
            if hi - lo <= 4.0 * f64::EPSILON * hi {
                return Ok(self.distribution(x));
            }
            let newton = x - residual / slope;
            x = if slope > 0.0 && newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
        }
        Err(Error::invalid(
            "radial_load",
            radial_load,
            "the load distribution did not converge in 200 iterations",
        ))
    }

    fn distribution(&self, displacement: f64) -> RadialLoadDistribution {
        RadialLoadDistribution {
            radial_displacement: displacement,
            radial_clearance: self.radial_clearance,
            ball_angles: self.ball_angles(),
            ball_loads: self.ball_loads(displacement),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const K: f64 = 8.0e9; // N/m^1.5, a ball of ~10 mm in steel grooves

    fn rel(got: f64, expected: f64) -> f64 {
        ((got - expected) / expected).abs()
    }

    /// Composite Simpson rule on [a, b] with n (even) panels.
    fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
        let h = (b - a) / n as f64;
        let inner: f64 = (1..n)
            .map(|i| f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 })
            .sum();
        (f(a) + f(b) + inner) * h / 3.0
    }

    /// Stribeck–Sjövall integral (Harris & Kotzalas), ε ≤ 1:
    /// J_r(ε) = (1/2π) ∫_{−ψ_l}^{ψ_l} [1 − (1 − cos ψ)/(2ε)]^{3/2} cos ψ dψ,
    /// cos ψ_l = 1 − 2ε. The substitution ψ = ψ_l sin t smooths the end points.
    fn j_r(epsilon: f64) -> f64 {
        let psi_l = (1.0 - 2.0 * epsilon).acos();
        let f = |t: f64| {
            let psi = psi_l * t.sin();
            let base = (1.0 - (1.0 - psi.cos()) / (2.0 * epsilon)).max(0.0);
            base.powf(1.5) * psi.cos() * psi_l * t.cos()
        };
        simpson(f, -PI / 2.0, PI / 2.0, 20_000) / (2.0 * PI)
    }

    #[test]
    fn many_balls_give_stribecks_constant() {
        let j = j_r(0.5);
        assert!((1.0 / j - 4.37).abs() < 0.005, "1/J_r(0.5) = {}", 1.0 / j);
        let bearing = RigidRingBearing::new(500, K, 0.0).unwrap();
        let fr = 5000.0;
        let d = bearing.radial_load_distribution(fr).unwrap();
        let constant = d.max_load() * 500.0 / fr;
        assert!(
            (constant - 1.0 / j).abs() < 1e-3,
            "{constant} vs {}",
            1.0 / j
        );
        assert!((d.load_factor() - 0.5).abs() < 1e-15);
    }

    #[test]
    fn finite_ball_counts_match_the_direct_sum() {
        // Zero clearance: Q_j = Q_max cos^{3/2} ψ_j on the loaded half, so
        // F_r = Q_max Σ cos^{5/2} ψ_j and Q_max n/F_r = n / Σ_{cos ψ_j > 0} cos^{5/2} ψ_j.
        for n in [9, 12, 15] {
            let sum: f64 = (0..n)
                .map(|j| (2.0 * PI * j as f64 / n as f64).cos())
                .filter(|&c| c > 0.0)
                .map(|c| c.powf(2.5))
                .sum();
            let expected = n as f64 / sum;
            let fr = 3000.0;
            let d = RigidRingBearing::new(n, K, 0.0)
                .unwrap()
                .radial_load_distribution(fr)
                .unwrap();
            let got = d.max_load() * n as f64 / fr;
            assert!(rel(got, expected) < 1e-10, "n = {n}: {got} vs {expected}");
            assert!((got - 4.37).abs() < 0.1, "n = {n}: {got}");
        }
    }

    #[test]
    fn clearance_narrows_the_loaded_zone_and_raises_the_peak() {
        let fr = 4000.0;
        let tight = RigidRingBearing::new(12, K, 0.0).unwrap();
        let loose = RigidRingBearing::new(12, K, 40e-6).unwrap();
        let (t, l) = (
            tight.radial_load_distribution(fr).unwrap(),
            loose.radial_load_distribution(fr).unwrap(),
        );
        assert!(l.max_load() > t.max_load());
        assert!(l.loaded_count() < t.loaded_count());
        assert!(l.load_zone_half_angle() < t.load_zone_half_angle());
        assert!((t.load_zone_half_angle() - PI / 2.0).abs() < 1e-15);
        // No clearance: the balls at 0, ±30°, ±60° carry load, those at ±90° touch.
        assert_eq!(t.loaded_count(), 5);
        // The ball on the load line is compressed by δ_r − c.
        let q0 = K * (l.radial_displacement - 40e-6).powf(1.5);
        assert!(rel(l.ball_loads[0], q0) < 1e-12);
    }

    #[test]
    fn clearance_with_many_balls_matches_the_stribeck_integral() {
        let bearing = RigidRingBearing::new(2000, K, 5e-6).unwrap();
        let fr = 20_000.0;
        let d = bearing.radial_load_distribution(fr).unwrap();
        let epsilon = d.load_factor();
        assert!(epsilon < 0.5 && epsilon > 0.2, "ε = {epsilon}");
        let got = d.max_load() * 2000.0 / fr;
        let expected = 1.0 / j_r(epsilon);
        assert!(rel(got, expected) < 1e-3, "{got} vs {expected}");
    }

    #[test]
    fn equilibrium_holds_to_rounding() {
        for (n, c, fr) in [
            (9, 0.0, 1.0),
            (12, 20e-6, 1.0e4),
            (15, -5e-6, 500.0),
            (24, 3e-6, 2.0e5),
            (500, 0.0, 5.0e3),
        ] {
            let d = RigidRingBearing::new(n, K, c)
                .unwrap()
                .radial_load_distribution(fr)
                .unwrap();
            assert!(rel(d.radial_reaction(), fr) < 1e-10, "n = {n}, c = {c}");
            assert!(d.ball_loads.iter().all(|&q| q >= 0.0));
        }
    }

    #[test]
    fn preload_loads_every_ball_at_light_load() {
        let d = RigidRingBearing::new(12, K, -20e-6)
            .unwrap()
            .radial_load_distribution(10.0)
            .unwrap();
        assert_eq!(d.loaded_count(), 12);
        assert_eq!(d.load_zone_half_angle(), PI);
    }

    #[test]
    fn bad_input_names_the_parameter() {
        let b = RigidRingBearing::new(12, K, 0.0).unwrap();
        for fr in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(
                b.radial_load_distribution(fr).unwrap_err().key(),
                Some("radial_load")
            );
        }
        assert_eq!(
            RigidRingBearing::new(2, K, 0.0).unwrap_err().key(),
            Some("ball_count")
        );
        assert_eq!(
            RigidRingBearing::new(12, 0.0, 0.0).unwrap_err().key(),
            Some("ball_stiffness")
        );
        assert_eq!(
            RigidRingBearing::new(12, K, f64::NAN).unwrap_err().key(),
            Some("radial_clearance")
        );
    }
}
