//! Rolling losses in the flexible bearing: the paper's equations (1)–(6).
//!
//! Per ball and race, eq. (1): T = k P^{2.1}/ρ², with ρ the reduced radius of the ball
//! in the groove. The paper prints (2) ρ = r_ж r_ш/(r_ж + r_ш); for a ball in a
//! groove the curvatures have opposite signs (the groove is concave), and the reduced
//! radius of the conforming pair is ρ = r_ж r_ш/(r_ж − r_ш). With the printed form
//! ρ ≈ 2.8 mm and k = 8.3·10⁻¹⁰ m³ a 1 kN ball would resist with ~100 N·m — more than
//! ten times the whole driving torque of drive 1; with the signed form ρ ≈ 190 mm
//! (inner groove, r_ж/D_w = 0.515) and the same ball resists with 0.05 N·m, which
//! puts η_H in the measured band. The signed form is the default
//! (`bearing.reduced_radius = "signed"`); docs/efficiency.md gives the numbers.
//!
//! Power, eq. (3): N_j = T_j (ω_ш + ω_h) + T_j (ω_ш − ω_g), with the ball's speed
//! from rolling without slip, eq. (6): ω_ш/ω_h = (r (1 + |ω_g/ω_h|) − 2 r_ш)/(2 r_ш),
//! r the outer-race radius. The paper uses one T_j for both races; here each race has
//! its own groove radius (the two terms of (3) get T_inner and T_outer), which is the
//! paper's formula when both grooves are equal. The loss moment on the cam is
//! L = Σ_j N_j/ω_h and eq. (5) reads η_H = (M_d − L)/M_d with M_d = M_d0 + L the
//! driving torque (M_d0, the lossless cam torque of the force analysis), i.e.
//! η_H = M_d0/(M_d0 + L).

use crate::drive::{DriveSpec, ReducedRadius};
use crate::kinematics;

/// The bearing's rolling-loss constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rolling {
    /// k of eq. (1), m³.
    pub k: f64,
    /// Reduced radius of the ball in the inner and outer grooves, m.
    pub rho: (f64, f64),
    /// Ball speed over cam speed, eq. (6).
    pub ball_speed_ratio: f64,
    /// |ω_g/ω_h|: the outer race's speed over the cam's.
    pub outer_speed_ratio: f64,
}

/// Reduced radius of a ball of radius `rb` in a groove of radius `rg`: signed
/// (r_ж r_ш/(r_ж − r_ш)) or as printed in eq. (2) (r_ж r_ш/(r_ж + r_ш)).
pub fn reduced_radius(rg: f64, rb: f64, form: ReducedRadius) -> f64 {
    match form {
        ReducedRadius::Signed => rg * rb / (rg - rb),
        ReducedRadius::Printed => rg * rb / (rg + rb),
    }
}

impl Rolling {
    /// The constants of a validated drive; `outer_race_radius` is r of eq. (6), m.
    pub fn new(drive: &DriveSpec, outer_race_radius: f64) -> Rolling {
        let b = &drive.bearing;
        let dw = b.ball_diameter_mm * 1e-3;
        let rb = dw / 2.0;
        let form = b.reduced_radius;
        let outer_speed_ratio = kinematics::flexspline_speed_ratio(drive).abs();
        Rolling {
            k: b.rolling_resistance_k,
            rho: (
                reduced_radius(b.groove_ratio_inner * dw, rb, form),
                reduced_radius(b.groove_ratio_outer * dw, rb, form),
            ),
            ball_speed_ratio: (outer_race_radius * (1.0 + outer_speed_ratio) - dw) / dw,
            outer_speed_ratio,
        }
    }

    /// Rolling moments (T_inner, T_outer) of a ball under load `p` (N), eq. (1), N·m.
    pub fn moments(&self, p: f64) -> (f64, f64) {
        let p21 = p.max(0.0).powf(2.1);
        (
            self.k * p21 / self.rho.0.powi(2),
            self.k * p21 / self.rho.1.powi(2),
        )
    }

    /// Loss moment on the cam of a set of ball loads, L = Σ N_j/ω_h (eq. 3), N·m.
    pub fn loss_moment(&self, ball_loads: &[f64]) -> f64 {
        let (wi, wo) = (
            self.ball_speed_ratio + 1.0,
            self.ball_speed_ratio - self.outer_speed_ratio,
        );
        ball_loads
            .iter()
            .map(|&p| {
                let (ti, to) = self.moments(p);
                ti * wi + to * wo
            })
            .sum()
    }
}

/// Generator efficiency from the lossless cam torque and the loss moment, eq. (5):
/// η_H = M_d0/(M_d0 + L) (0 where the cam does no work).
pub fn generator_efficiency(lossless_torque: f64, loss: f64) -> f64 {
    if lossless_torque > 0.0 {
        lossless_torque / (lossless_torque + loss)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn printed_reduced_radius_gives_absurd_moments_and_the_signed_one_does_not() {
        let d = DriveSpec::default();
        let mut printed = d.clone();
        printed.bearing.reduced_radius = ReducedRadius::Printed;
        let (a, b) = (Rolling::new(&d, 74.5e-3), Rolling::new(&printed, 74.5e-3));
        // Inner groove 0.515 D_w, D_w = 11.112 mm: 190.7 mm signed, 2.82 mm printed.
        assert!((a.rho.0 - 0.1907).abs() < 2e-4, "{}", a.rho.0);
        assert!((b.rho.0 - 0.00282).abs() < 1e-5, "{}", b.rho.0);
        // A 1 kN ball: ~0.05 N·m against ~200 N·m.
        let (ta, tb) = (a.moments(1000.0).0, b.moments(1000.0).0);
        assert!(ta > 0.03 && ta < 0.07, "{ta}");
        assert!(tb > 100.0, "{tb}");
    }

    #[test]
    fn ball_speed_ratio_is_equation_6() {
        // r (1 + 1/|U|) − 2 r_ш over 2 r_ш, |U| = 98.
        let d = DriveSpec::default();
        let r = 74.5e-3;
        let dw = d.bearing.ball_diameter_mm * 1e-3;
        let want = (r * (1.0 + 1.0 / 98.0) - dw) / dw;
        assert!((Rolling::new(&d, r).ball_speed_ratio - want).abs() < 1e-12);
    }

    #[test]
    fn losses_scale_as_load_to_the_power_2_1() {
        let r = Rolling::new(&DriveSpec::default(), 74.5e-3);
        let ratio = r.loss_moment(&[2000.0]) / r.loss_moment(&[1000.0]);
        assert!((ratio - 2f64.powf(2.1)).abs() < 1e-12);
        assert_eq!(r.loss_moment(&[0.0, -5.0]), 0.0);
        assert_eq!(generator_efficiency(8.0, 0.0), 1.0);
        assert!((generator_efficiency(8.0, 2.0) - 0.8).abs() < 1e-15);
    }
}
