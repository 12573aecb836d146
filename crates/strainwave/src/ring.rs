//! Thin inextensible ring under radial point forces: the closed forms and their
//! Fourier series (docs/model.md §2 "Cam" and §9). The cam's first form is the deflection
//! of such a ring under four equal forces at ±β from the major axis.
//!
//! Conventions: radial deflection w positive outwards, forces P positive outwards,
//! results in units of P R³/(E I) (deflection) and P R (bending moment). The ring is
//! inextensible, w'' + w = −M R²/(E I), so harmonic n of the load gives
//! w_n = q_n R⁴ / (E I (n² − 1)²); n = 0 and n = 1 carry no deformation.

use std::f64::consts::PI;

/// Wraps an angle into [0, π): the period of a two-force (two-wave) load.
fn wrap_half_turn(theta: f64) -> f64 {
    theta.rem_euclid(PI)
}

/// Closed-form radial deflection of a ring pulled by two opposite radial forces at
/// θ = 0 and θ = π (Castigliano / the ODE w'' + w = −MR²/EI with
/// M(θ) = PR(1/π − sin θ / 2), 0 ≤ θ ≤ π):
/// w(θ) = −1/π − θ cos θ / 4 + (π/8) cos θ + sin θ / 4,  in P R³/(E I).
/// Along the load w(0) = π/8 − 1/π; across, w(π/2) = 1/4 − 1/π.
pub fn two_force_deflection(theta: f64) -> f64 {
    let t = wrap_half_turn(theta);
    -1.0 / PI - t * t.cos() / 4.0 + PI / 8.0 * t.cos() + t.sin() / 4.0
}

/// Closed-form bending moment of the two-force ring, M(θ) = PR(1/π − sin θ/2) for
/// 0 ≤ θ ≤ π, in P R; positive where it increases the curvature (outer fibre in
/// tension: at the loads). Checked against CalculiX, docs/validation-calculix.md.
pub fn two_force_moment(theta: f64) -> f64 {
    let t = wrap_half_turn(theta);
    1.0 / PI - t.sin() / 2.0
}

/// Closed-form deflection under four equal outward forces at ±β and π ± β: the
/// superposition of two two-force rings turned by ±β. In P R³/(E I).
pub fn four_force_deflection(theta: f64, beta: f64) -> f64 {
    two_force_deflection(theta - beta) + two_force_deflection(theta + beta)
}

/// Closed-form bending moment under the four forces, in P R.
pub fn four_force_moment(theta: f64, beta: f64) -> f64 {
    two_force_moment(theta - beta) + two_force_moment(theta + beta)
}

/// Fourier cosine coefficient n of the four-force deflection, in P R³/(E I):
/// a_n = (4/π) cos(nβ)/(n² − 1)² for even n ≥ 2, zero otherwise.
/// With β = 0 this is twice the two-force ring.
pub fn four_force_coefficient(n: usize, beta: f64) -> f64 {
    if n < 2 || n % 2 == 1 {
        return 0.0;
    }
    let nf = n as f64;
    4.0 / PI * (nf * beta).cos() / (nf * nf - 1.0).powi(2)
}

/// Fourier series of the four-force deflection truncated at `harmonics`.
pub fn four_force_deflection_series(theta: f64, beta: f64, harmonics: usize) -> f64 {
    (2..=harmonics)
        .map(|n| four_force_coefficient(n, beta) * (n as f64 * theta).cos())
        .sum()
}

/// Fourier series of the four-force bending moment, M = −(E I/R²)(w'' + w):
/// M_n = a_n (n² − 1) in P R.
pub fn four_force_moment_series(theta: f64, beta: f64, harmonics: usize) -> f64 {
    (2..=harmonics)
        .map(|n| {
            let nf = n as f64;
            four_force_coefficient(n, beta) * (nf * nf - 1.0) * (nf * theta).cos()
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(clippy::approx_constant)] // Roark's rounded table values, on purpose.
    fn two_force_ring_classical_values() {
        // Roark: change of diameter along the load 0.1488 PR³/EI, across 0.1366.
        assert!((2.0 * two_force_deflection(0.0) - (PI / 4.0 - 2.0 / PI)).abs() < 1e-15);
        assert!((2.0 * two_force_deflection(0.0) - 0.1488).abs() < 1e-4);
        assert!((-2.0 * two_force_deflection(PI / 2.0) - 0.1366).abs() < 1e-4);
        // Moment at the load PR/π, across PR(1/π − 1/2).
        assert!((two_force_moment(0.0) - 0.3183).abs() < 1e-4);
        assert!((two_force_moment(PI / 2.0) + 0.1817).abs() < 1e-4);
    }

    #[test]
    fn two_force_closed_form_is_inextensible_and_symmetric() {
        let n = 2000;
        let mean: f64 = (0..n)
            .map(|i| two_force_deflection(2.0 * PI * (i as f64 + 0.5) / n as f64))
            .sum::<f64>()
            / n as f64;
        assert!(mean.abs() < 1e-9, "mean {mean}");
        for t in [0.1, 0.7, 1.3] {
            assert!((two_force_deflection(t) - two_force_deflection(-t)).abs() < 1e-14);
            assert!((two_force_deflection(t) - two_force_deflection(PI - t)).abs() < 1e-14);
        }
    }

    #[test]
    fn four_force_series_matches_closed_form() {
        for beta_deg in [0.0f64, 30.0, 35.0, 45.0] {
            let beta = beta_deg.to_radians();
            for i in 0..=36 {
                let t = (i as f64 * 5.0).to_radians();
                let closed = four_force_deflection(t, beta);
                let series = four_force_deflection_series(t, beta, 400);
                // The tail of Σ 1/n⁴ beyond 400 is below 1e-8.
                assert!(
                    (closed - series).abs() < 1e-8,
                    "β={beta_deg} θ={t}: {closed} {series}"
                );
            }
            // Moments: the series converges like 1/n², compare away from the loads.
            for t in [0.0f64, 10.0, 60.0, 90.0] {
                let t = t.to_radians();
                if (t - beta).abs() < 0.05 {
                    continue;
                }
                let closed = four_force_moment(t, beta);
                let series = four_force_moment_series(t, beta, 4000);
                assert!(
                    (closed - series).abs() < 2e-3,
                    "β={beta_deg} θ={t}: {closed} {series}"
                );
            }
        }
    }
}
