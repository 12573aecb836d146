//! The outer ring of the flexible bearing out of its plane: the twist stiffness of a
//! thin circular ring under a distributed twisting moment, and the torsion constant of
//! its rectangular section (docs/model.md §4; the in-plane ring is [`crate::ring`]).

/// The twist stiffness of a thin circular ring per unit length, k_β(n), for a
/// distributed twisting moment m cos nφ about its circumferential axis, with the ring
/// free to move out of its plane (out-of-plane curved beam: bending curvature about the
/// radial axis κ_b = (β + u″/R)/R, torsion κ_t = (β′ − u′/R)/R, ′ = d/dφ, u the axial
/// displacement; rigid motions give zero). Eliminating u from the energy
/// ½ E I_r κ_b² + ½ G J κ_t²:
///
/// ```text
///   k_β(n) = E I_r G J (n² − 1)² / (R² (E I_r n² + G J)),
/// ```
///
/// so n = 0 is the eversion of the ring, β = m R²/(E I_r), and n = 1 the free tilt
/// (k_β = 0). E I_r about the radial axis (B³ t/12 for a section of width B and
/// thickness t), G J its torsion.
pub fn ring_twist_stiffness(n: usize, radius: f64, ei_r: f64, gj: f64) -> f64 {
    let n2 = (n * n) as f64;
    ei_r * gj * (n2 - 1.0).powi(2) / (radius * radius * (ei_r * n2 + gj))
}

/// The torsion constant of a solid rectangle a × b (a ≥ b), Roark's
/// J = a b³ (1/3 − 0.21 (b/a)(1 − (b/a)⁴/12)).
pub fn rectangle_torsion_constant(a: f64, b: f64) -> f64 {
    let (a, b) = if a >= b { (a, b) } else { (b, a) };
    let r = b / a;
    a * b.powi(3) * (1.0 / 3.0 - 0.21 * r * (1.0 - r.powi(4) / 12.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    const E: f64 = 2.08e11;

    #[test]
    fn a_ring_under_a_uniform_twisting_moment_everts_as_grashof_says() {
        // Eversion: a twisting moment m per unit length turns every section by
        // β = m R²/(E I_r) (Timoshenko, Strength of Materials II, the ring's eversion),
        // whatever the torsion stiffness.
        let (r, b, t): (f64, f64, f64) = (0.0745, 0.024, 0.003);
        let ei = E * t * b.powi(3) / 12.0;
        for gj in [1.0, 1e3, 1e6] {
            let k = ring_twist_stiffness(0, r, ei, gj);
            assert!((1.0 / k - r * r / ei).abs() < 1e-12 * r * r / ei);
        }
        // n = 1 is the rigid tilt.
        assert_eq!(ring_twist_stiffness(1, r, ei, 123.0), 0.0);
    }

    #[test]
    fn the_twist_stiffness_is_the_minimum_of_the_curved_beams_energy() {
        // Energy per unit length of u = U cos nφ, β = B cos nφ (mean over φ):
        // ¼ [E I_r (B − n²U/R)² + G J n² (B − U/R)²]/R²; minimised over U at B = 1 it is
        // ¼ k_β(n). Golden section over U.
        let (r, ei, gj) = (0.0745, 3.6e2, 8.0);
        for n in [2usize, 3, 6] {
            let nf = n as f64;
            let energy = |u: f64| {
                0.25 * (ei * (1.0 - nf * nf * u / r).powi(2) + gj * nf * nf * (1.0 - u / r).powi(2))
                    / (r * r)
            };
            let (mut a, mut b) = (-r, 2.0 * r);
            let g = (5f64.sqrt() - 1.0) / 2.0;
            for _ in 0..200 {
                let (c, d) = (b - g * (b - a), a + g * (b - a));
                if energy(c) < energy(d) {
                    b = d;
                } else {
                    a = c;
                }
            }
            let min = energy(0.5 * (a + b));
            let k = ring_twist_stiffness(n, r, ei, gj);
            assert!(
                (4.0 * min / k - 1.0).abs() < 1e-9,
                "n = {n}: {} vs {k}",
                4.0 * min
            );
        }
    }

    #[test]
    fn the_torsion_constant_of_a_rectangle_has_its_limits() {
        // Square: 0.1406 a⁴ (Roark, table 10.7); thin strip: a b³/3.
        assert!((rectangle_torsion_constant(1.0, 1.0) / 0.1406 - 1.0).abs() < 2e-3);
        let thin = rectangle_torsion_constant(1.0, 1e-3);
        assert!((thin / (1e-9 / 3.0) - 1.0).abs() < 1e-3);
    }
}
