//! Tests of the ball contacts: elliptic integrals, Hertz's closed forms, potential
//! theory, the grooves' curvatures and the load law.

use super::*;

fn steel() -> Elastic {
    Elastic::new(2.08e11, 0.3).unwrap()
}

fn rel(got: f64, expected: f64) -> f64 {
    ((got - expected) / expected).abs()
}

/// K(e) and E(e) by the midpoint rule on [0, π/2]; the integrands are smooth and
/// π-periodic, so the rule converges geometrically (independent of the AGM).
fn quadrature_k_e(modulus: f64, n: usize) -> (f64, f64) {
    let h = 0.5 * PI / n as f64;
    let (mut k, mut e) = (0.0, 0.0);
    for i in 0..n {
        let s = ((i as f64 + 0.5) * h).sin();
        let w = (1.0 - modulus * modulus * s * s).sqrt();
        k += h / w;
        e += h * w;
    }
    (k, e)
}

#[test]
fn elliptic_integrals_match_tabulated_values() {
    // Abramowitz & Stegun table 17.1 / DLMF 19.6: parameter m = e².
    let (k, e) = complete_elliptic_integrals(0.5_f64.sqrt()).unwrap();
    assert!(rel(k, 1.854_074_677_301_372) < 1e-15, "K(m=0.5) = {k}");
    assert!(rel(e, 1.350_643_881_047_675_5) < 1e-15, "E(m=0.5) = {e}");
    let (k, e) = complete_elliptic_integrals(0.9_f64.sqrt()).unwrap();
    assert!(rel(k, 2.578_092_113_348_173) < 1e-14, "K(m=0.9) = {k}");
    assert!(rel(e, 1.104_774_732_704_073) < 1e-14, "E(m=0.9) = {e}");
    let (k, e) = complete_elliptic_integrals(0.0).unwrap();
    assert_eq!((k, e), (PI / 2.0, PI / 2.0));
    for modulus in [0.1, 0.6, 0.95, 0.999] {
        let (k, e) = complete_elliptic_integrals(modulus).unwrap();
        let (kq, eq) = quadrature_k_e(modulus, 4000);
        assert!(rel(k, kq) < 1e-13 && rel(e, eq) < 1e-13, "e = {modulus}");
    }
    assert!(complete_elliptic_integrals(1.0).is_err());
    assert!(complete_elliptic_integrals(f64::NAN).is_err());
}

/// Sphere of radius r₁ on a body of radius r₂ (∞: flat) against Johnson's
/// closed form: 1/R_J = 1/r₁ + 1/r₂, a = (3QR_J/(4E*))^{1/3}, δ = a²/R_J,
/// p₀ = 3Q/(2πa²), with 1/E* = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂.
fn check_circular(r1: f64, r2: f64, m1: &Elastic, m2: &Elastic, load: f64) {
    let body_2 = if r2.is_infinite() {
        Curvatures::flat()
    } else {
        Curvatures::sphere(r2)
    };
    let c = PointContact::new(Curvatures::sphere(r1), body_2, m1, m2).unwrap();
    assert_eq!(c.ellipticity(), 1.0);
    let e_star = 1.0 / (m1.compliance() + m2.compliance());
    let r_j = 1.0 / (1.0 / r1 + 1.0 / r2);
    let a = (3.0 * load * r_j / (4.0 * e_star)).cbrt();
    let delta = a * a / r_j;
    let p0 = 3.0 * load / (2.0 * PI * a * a);
    let s = c.solve(load).unwrap();
    assert!(rel(s.semi_major, a) < 1e-12, "a {} vs {a}", s.semi_major);
    assert!(rel(s.semi_minor, a) < 1e-12, "b {} vs {a}", s.semi_minor);
    assert!(
        rel(s.approach, delta) < 1e-12,
        "δ {} vs {delta}",
        s.approach
    );
    assert!(
        rel(s.max_pressure, p0) < 1e-12,
        "p0 {} vs {p0}",
        s.max_pressure
    );
    // Q = K δ^{3/2} with Johnson's K = (4/3) E* √R_J.
    let k = 4.0 / 3.0 * e_star * r_j.sqrt();
    assert!(rel(c.stiffness(), k) < 1e-12);
}

#[test]
fn circular_contacts_match_closed_form() {
    let aluminium = Elastic::new(7.0e10, 0.33).unwrap();
    check_circular(0.005, f64::INFINITY, &steel(), &steel(), 1000.0);
    check_circular(0.01, 0.01, &steel(), &steel(), 250.0);
    check_circular(0.004, f64::INFINITY, &steel(), &aluminium, 50.0);
    check_circular(0.004, -0.01, &steel(), &steel(), 500.0); // ball in a spherical seat
}

#[test]
fn ellipticity_tends_to_one_with_curvature_difference() {
    assert_eq!(ellipticity(0.0).unwrap(), 1.0);
    // Series near κ = 1 (m = e²): the AGM sums give S = m/2 + m²/16 + O(m³) and
    // T/m = m/8 + m²/16 + O(m³), so F = (S − T/m)/(1 − S) = 3m/8 + 3m²/16 + O(m³).
    // Inverting, m = 8F/3 − 32F²/9, and κ = (1 − m)^{−1/2} = 1 + m/2 + 3m²/8 gives
    // κ − 1 = (4F/3)(1 + 2F/3 + O(F²)).
    let mut previous = f64::INFINITY;
    for f in [1e-2, 1e-3, 1e-4, 1e-6, 1e-8] {
        let kappa = ellipticity(f).unwrap();
        let ratio = (kappa - 1.0) / (4.0 * f / 3.0);
        let expected = 1.0 + 2.0 * f / 3.0;
        assert!(
            (ratio - expected).abs() < f * f + 2e-8,
            "F = {f}: ratio {ratio}"
        );
        assert!(kappa > 1.0 && kappa < previous);
        previous = kappa;
    }
}

#[test]
fn ellipticity_satisfies_hertz_relation() {
    for f in [0.05, 0.3, 0.6, 0.9, 0.95, 0.99, 0.999] {
        let kappa = ellipticity(f).unwrap();
        // K, E by independent quadrature, relation in Harris's literal form.
        let modulus = (1.0 - 1.0 / (kappa * kappa)).sqrt();
        let (k, e) = quadrature_k_e(modulus, 20_000);
        let k2 = kappa * kappa;
        let residual = ((k2 + 1.0) * e - 2.0 * k) / ((k2 - 1.0) * e) - f;
        assert!(
            residual.abs() < 1e-12,
            "F = {f}: κ = {kappa}, residual {residual:e}"
        );
        // Within the range of its fit (1 ≤ κ ≤ 10) the Hamrock–Brewe start is within
        // a few percent; beyond it the bracket grows, the solve does not care.
        if kappa <= 10.5 {
            assert!(rel(hamrock_brewe_ellipticity(f), kappa) < 0.04, "F = {f}");
        }
    }
    assert!(ellipticity(1.0).is_err());
    assert!(ellipticity(-0.1).is_err());
    assert!(ellipticity(f64::NAN).is_err());
}

/// Ball contacts of a deep-groove bearing with the geometry of Harris's 209
/// example (D = 12.7 mm, d_m = 65 mm, f_i = f_o = 0.52, contact angle 0).
fn bearing_209() -> (BallContacts, f64, f64) {
    let (d, dm, f) = (0.0127, 0.065, 0.52);
    let contacts =
        BallContacts::new(d, f, f, 0.5 * (dm - d), 0.5 * (dm + d), &steel(), &steel()).unwrap();
    (contacts, d / dm, d)
}

#[test]
fn ball_in_groove_curvatures_match_harris_closed_forms() {
    // Harris & Kotzalas, "Rolling bearing macrogeometry", γ = D cos α / d_m:
    // Σρ_i = (1/D)(4 − 1/f_i + 2γ/(1 − γ)),  F_i = (1/f_i + 2γ/(1 − γ))/(D Σρ_i),
    // Σρ_o = (1/D)(4 − 1/f_o − 2γ/(1 + γ)),  F_o = (1/f_o − 2γ/(1 + γ))/(D Σρ_o).
    let (c, gamma, d) = bearing_209();
    let f = 0.52;
    let sum_i = (4.0 - 1.0 / f + 2.0 * gamma / (1.0 - gamma)) / d;
    let sum_o = (4.0 - 1.0 / f - 2.0 * gamma / (1.0 + gamma)) / d;
    let diff_i = (1.0 / f + 2.0 * gamma / (1.0 - gamma)) / (d * sum_i);
    let diff_o = (1.0 / f - 2.0 * gamma / (1.0 + gamma)) / (d * sum_o);
    assert!(rel(c.inner.curvature_sum(), sum_i) < 1e-14);
    assert!(rel(c.outer.curvature_sum(), sum_o) < 1e-14);
    assert!(rel(c.inner.curvature_difference(), diff_i) < 1e-14);
    assert!(rel(c.outer.curvature_difference(), diff_o) < 1e-14);
    assert_eq!(c.inner.major_axis_plane(), Plane::Second);
    assert_eq!(c.outer.major_axis_plane(), Plane::Second);
    assert!(c.inner.ellipticity() > c.outer.ellipticity());
}

/// Gauss–Legendre nodes and weights on [0, 1] (Newton on P_n).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let kf = k as f64;
                    let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            let w = 2.0 / ((1.0 - x * x) * dp * dp);
            (0.5 * (1.0 + x), 0.5 * w)
        })
        .collect()
}

/// ∫∫ p(P + r u_θ) r^power dr dθ over the ellipse x²/ax² + y²/ay² ≤ 1 in polar
/// coordinates about an interior point P, with p = p₀ √(1 − x²/ax² − y²/ay²).
/// Along a ray 1 − q(r) = q₂ (r_max − r)(r − r_min); r = r_max (1 − s²) removes
/// the square-root end, leaving a smooth integrand for Gauss–Legendre in s and
/// the periodic trapezoid rule in θ. power = 0 gives ∫∫ p/ρ dA (displacement),
/// power = 1 gives ∫∫ p dA (load).
fn pressure_integral(ax: f64, ay: f64, p0: f64, point: (f64, f64), power: i32) -> f64 {
    let gl = gauss_legendre(40);
    let n_theta = 8192;
    let (x0, y0) = point;
    let q0 = x0 * x0 / (ax * ax) + y0 * y0 / (ay * ay);
    let mut total = 0.0;
    for j in 0..n_theta {
        let theta = 2.0 * PI * j as f64 / n_theta as f64;
        let (s, c) = theta.sin_cos();
        let q1 = x0 * c / (ax * ax) + y0 * s / (ay * ay);
        let q2 = c * c / (ax * ax) + s * s / (ay * ay);
        let root = (q1 * q1 + q2 * (1.0 - q0)).sqrt();
        let (r_max, r_min) = ((-q1 + root) / q2, (-q1 - root) / q2);
        let ray: f64 = gl
            .iter()
            .map(|&(u, w)| {
                let r = r_max * (1.0 - u * u);
                let p = (q2 * r_max * (r - r_min)).sqrt() * u;
                w * p * 2.0 * r_max * u * r.powi(power)
            })
            .sum();
        total += ray;
    }
    p0 * total * 2.0 * PI / n_theta as f64
}

/// Independent check of a, b, p₀ and δ from potential theory (Boussinesq; Johnson
/// "Contact Mechanics" §3.4): the Hertz pressure must carry Q, and the summed
/// surface displacement u = (2/(πE')) ∫∫ p/ρ dA must equal δ − A x² − B y²
/// inside the ellipse, where A, B are half the curvature sums of the two planes.
fn check_potential_theory(contact: &PointContact, sum_1: f64, sum_2: f64, load: f64) {
    let s = contact.solve(load).unwrap();
    // Plane 2 holds the major axis for a ball in a groove: x across the groove.
    assert_eq!(contact.major_axis_plane(), Plane::Second);
    let (ax, ay) = (s.semi_major, s.semi_minor);
    let (a_x, a_y) = (0.5 * sum_2, 0.5 * sum_1);
    let carried = pressure_integral(ax, ay, s.max_pressure, (0.0, 0.0), 1);
    assert!(rel(carried, load) < 1e-12, "∫p = {carried} vs {load}");
    let scale = 2.0 / (PI * contact.effective_modulus());
    for (fx, fy) in [(0.0, 0.0), (0.5, 0.0), (0.0, 0.6), (0.4, -0.5), (-0.7, 0.3)] {
        let (x, y) = (fx * ax, fy * ay);
        let u = scale * pressure_integral(ax, ay, s.max_pressure, (x, y), 0);
        let expected = s.approach - a_x * x * x - a_y * y * y;
        assert!(
            ((u - expected) / s.approach).abs() < 1e-11,
            "at ({fx}, {fy}): u = {u:e}, δ − Ax² − By² = {expected:e}"
        );
    }
}

#[test]
fn bearing_contacts_satisfy_potential_theory() {
    let (c, gamma, d) = bearing_209();
    let f = 0.52;
    let rolling_i = 2.0 / d + 2.0 * gamma / ((1.0 - gamma) * d);
    let rolling_o = 2.0 / d - 2.0 * gamma / ((1.0 + gamma) * d);
    let across = 2.0 / d - 1.0 / (f * d);
    check_potential_theory(&c.inner, rolling_i, across, 4000.0);
    check_potential_theory(&c.outer, rolling_o, across, 4000.0);
    // A flexible-bearing-like geometry: D_w = 11.112 mm, pitch 135 mm.
    let (dw, pitch, fi, fo) = (0.011112, 0.135, 0.515, 0.525);
    let (ri, ro) = (0.5 * (pitch - dw), 0.5 * (pitch + dw));
    let inner = PointContact::ball_on_race(dw, fi, ri, Race::Inner, &steel(), &steel());
    let outer = PointContact::ball_on_race(dw, fo, ro, Race::Outer, &steel(), &steel());
    check_potential_theory(
        &inner.unwrap(),
        2.0 / dw + 1.0 / ri,
        2.0 / dw - 1.0 / (fi * dw),
        1500.0,
    );
    check_potential_theory(
        &outer.unwrap(),
        2.0 / dw - 1.0 / ro,
        2.0 / dw - 1.0 / (fo * dw),
        1500.0,
    );
}

#[test]
fn hamrock_brewe_formulas_agree_within_their_stated_accuracy() {
    // Hamrock & Brewe (1983): k ≈ 1.0339 (R_y/R_x)^0.636, Ɛ ≈ 1.0003 + 0.5968 R_x/R_y,
    // ℱ ≈ 1.5277 + 0.6023 ln(R_y/R_x); a few percent at most.
    let (c, _, _) = bearing_209();
    for contact in [c.inner, c.outer] {
        let f = contact.curvature_difference();
        let ratio = (1.0 + f) / (1.0 - f);
        assert!(rel(hamrock_brewe_ellipticity(f), contact.ellipticity()) < 0.03);
        assert!(rel(1.0003 + 0.5968 / ratio, contact.elliptic_e()) < 0.01);
        assert!(rel(1.5277 + 0.6023 * ratio.ln(), contact.elliptic_k()) < 0.01);
    }
}

#[test]
fn load_deflection_law_inverts_the_approach() {
    let (c, _, _) = bearing_209();
    for q in [10.0, 1000.0, 8000.0] {
        let delta = c.inner.approach(q).unwrap();
        assert!(rel(c.inner.load_at_approach(delta), q) < 1e-12);
        let s = c.inner.solve(q).unwrap();
        assert!(rel(s.semi_major / s.semi_minor, c.inner.ellipticity()) < 1e-12);
        assert!(
            rel(
                s.max_pressure,
                3.0 * q / (2.0 * PI * s.semi_major * s.semi_minor)
            ) < 1e-14
        );
    }
    assert_eq!(c.inner.load_at_approach(-1e-6), 0.0);
    assert_eq!(c.inner.solve(0.0).unwrap().approach, 0.0);
    assert!(c.inner.solve(-1.0).is_err());
    assert!(c.inner.solve(f64::INFINITY).is_err());
}

#[test]
fn series_stiffness_adds_approaches() {
    let (c, _, _) = bearing_209();
    let k = c.stiffness();
    for q in [100.0, 3000.0] {
        let delta = c.approach(q).unwrap();
        let expected = c.inner.approach(q).unwrap() + c.outer.approach(q).unwrap();
        assert_eq!(delta, expected);
        assert!(rel(k * delta.powf(1.5), q) < 1e-12);
        assert!(rel(c.load_at_approach(delta), q) < 1e-12);
    }
    // Two equal contacts: K/2^{3/2}.
    assert!(rel(series_stiffness(2.0e9, 2.0e9), 2.0e9 / 8f64.sqrt()) < 1e-14);
    assert!(k < c.inner.stiffness() && k < c.outer.stiffness());
}

#[test]
fn bad_input_names_the_parameter() {
    let key = |r: Result<PointContact>| r.unwrap_err().key().map(str::to_string);
    let s = steel();
    let ball = |d, f, r, race| PointContact::ball_on_race(d, f, r, race, &s, &s);
    assert_eq!(
        key(ball(0.01, 0.5, 0.03, Race::Inner)).as_deref(),
        Some("groove_ratio")
    );
    assert_eq!(
        key(ball(-0.01, 0.52, 0.03, Race::Inner)).as_deref(),
        Some("ball_diameter")
    );
    assert_eq!(
        key(ball(0.01, 0.52, f64::NAN, Race::Inner)).as_deref(),
        Some("race_radius")
    );
    assert_eq!(
        key(ball(0.01, 0.52, 0.004, Race::Outer)).as_deref(),
        Some("race_radius")
    );
    let conformal = PointContact::new(Curvatures::sphere(0.01), Curvatures::sphere(-0.009), &s, &s);
    assert_eq!(key(conformal).as_deref(), Some("curvature"));
    assert!(Elastic::new(2e11, 0.6).is_err());
    assert!(Elastic::new(0.0, 0.3).is_err());
    let e = BallContacts::new(0.01, 0.52, 0.49, 0.02, 0.03, &s, &s).unwrap_err();
    assert_eq!(e.key(), Some("groove_ratio_outer"));
}
