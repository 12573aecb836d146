//! The involute function and its inverse.

/// inv α = tan α − α.
pub fn inv(alpha: f64) -> f64 {
    alpha.tan() - alpha
}

/// Pressure angle of an involute of base radius `rb` at radius `r ≥ rb`: cos α = rb/r.
pub fn pressure_angle_at(rb: f64, r: f64) -> f64 {
    (rb / r).clamp(-1.0, 1.0).acos()
}

/// inv α at radius `r` of an involute of base radius `rb`, without trigonometry:
/// inv α = √(r²/rb² − 1) − arccos(rb/r). Zero at and below the base circle.
pub fn inv_at(rb: f64, r: f64) -> f64 {
    if r <= rb {
        return 0.0;
    }
    let t = ((r / rb).powi(2) - 1.0).sqrt();
    t - (rb / r).acos()
}

/// The point at radius `r` of the involute of base radius `rb` that, unwound to side
/// `s` (±1), has polar angle `b` − s·inv α (cos α = rb/r; inv α = 0 inside the base
/// circle): r (cos, sin)(b − s inv α), as the rotation by b − s tan α of
/// r e^{isα} = rb + i s √(r² − rb²). One sin/cos and a square root, no arccos.
pub fn involute_point(rb: f64, r: f64, b: f64, s: f64) -> [f64; 2] {
    let (along, across) = if r > rb {
        let t = (r * r - rb * rb).sqrt();
        (rb, s * t)
    } else {
        (r, 0.0)
    };
    let (sn, cs) = (b - across / rb).sin_cos();
    [along * cs - across * sn, along * sn + across * cs]
}

/// The inverse of [`involute_point`] in the angle: for a point `p` of radius ρ and polar
/// angle θ, θ + s·inv α (cos α = rb/ρ; inv α = 0 inside the base circle), the angle b
/// of the side-`s` involute of base radius `rb` through `p`. As θ − sα + s tan α, with
/// θ − sα the polar angle of p (rb − i s √(ρ² − rb²)): one arctangent and a square
/// root, no arccos and no hypot. Two flanks' angles b differ by their normal distance
/// over rb (the base-tangent property).
pub fn involute_angle_of(rb: f64, p: [f64; 2], s: f64) -> f64 {
    let [x, y] = p;
    let t = (x * x + y * y - rb * rb).max(0.0).sqrt();
    let st = s * t;
    (y * rb - st * x).atan2(x * rb + st * y) + st / rb
}

/// Inverse of the involute function: α with tan α − α = `value` (0 ≤ value),
/// by Newton's method from Cheng's start value. Accurate to machine precision.
pub fn inv_inverse(value: f64) -> f64 {
    if value <= 0.0 {
        return 0.0;
    }
    // Start: α ≈ (3v)^{1/3} for small v, which Newton improves monotonically.
    let mut a = (3.0 * value).cbrt().min(1.5);
    for _ in 0..50 {
        let f = inv(a) - value;
        let df = a.tan().powi(2);
        if df == 0.0 {
            break;
        }
        let step = f / df;
        a -= step;
        if a <= 0.0 {
            a = 1e-6;
        }
        if step.abs() < 1e-15 {
            break;
        }
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{PI, TAU};

    #[test]
    fn inv_of_20_degrees_is_the_table_value() {
        // Involute tables: inv 20° = 0.014904383867336446.
        assert!((inv(20f64.to_radians()) - 0.014_904_383_867_336_4).abs() < 1e-15);
    }

    #[test]
    fn inverse_round_trips() {
        for deg in [0.5, 5.0, 14.5, 20.0, 25.0, 30.0, 45.0, 60.0, 80.0] {
            let a = f64::to_radians(deg);
            assert!((inv_inverse(inv(a)) - a).abs() < 1e-12, "{deg}");
        }
    }

    /// The closed forms against polar coordinates and `inv_at`, on both sides, inside
    /// and outside the base circle, and their round trip.
    #[test]
    fn involute_points_and_angles_match_polar_form() {
        let rb = 73.67e-3;
        for s in [1.0, -1.0] {
            for r in [70.0e-3, 73.67e-3, 73.7e-3, 78.4e-3, 82.0e-3] {
                for b in [-3.0, -0.4, 0.0, 0.41, 2.9] {
                    let theta = b - s * inv_at(rb, r);
                    let p = involute_point(rb, r, b, s);
                    let want = [r * theta.cos(), r * theta.sin()];
                    assert!(
                        (p[0] - want[0]).abs() < 1e-16 && (p[1] - want[1]).abs() < 1e-16,
                        "point, s {s}, r {r}, b {b}"
                    );
                    let back = involute_angle_of(rb, p, s);
                    let d = (back - b + PI).rem_euclid(TAU) - PI;
                    assert!(d.abs() < 1e-14, "angle, s {s}, r {r}, b {b}: {d:e}");
                    // Against polar coordinates of a point off the involute.
                    let q = [1.01 * p[0] - 1e-4 * p[1], 1.01 * p[1] + 1e-4 * p[0]];
                    let rho = q[0].hypot(q[1]);
                    let want = q[1].atan2(q[0]) + s * inv_at(rb, rho);
                    let d = (involute_angle_of(rb, q, s) - want + PI).rem_euclid(TAU) - PI;
                    assert!(
                        d.abs() < 1e-14,
                        "off-involute angle, s {s}, r {r}, b {b}: {d:e}"
                    );
                }
            }
        }
    }

    #[test]
    fn inv_at_matches_inv_of_pressure_angle() {
        let rb = 73.67e-3;
        for r in [73.7e-3, 78.4e-3, 82.0e-3] {
            let a = pressure_angle_at(rb, r);
            assert!((inv_at(rb, r) - inv(a)).abs() < 1e-14);
        }
    }
}
