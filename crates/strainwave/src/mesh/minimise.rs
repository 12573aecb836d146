//! Brent's one-dimensional minimiser, for the flank search of the gap function
//! (`mesh::gap`): the golden section with parabolic steps, and its run beside a known
//! value at an end of the bracket, which stops where that value must win.

/// Brent's minimiser (golden section with parabolic steps; R. P. Brent, *Algorithms
/// for Minimization without Derivatives*, 1973, ch. 5) of `f` on [a, b], stopped when
/// the bracket is within 4 `xtol` of the minimiser: the smallest value found, where,
/// and the final bracket. A parabola through non-finite values (points outside the
/// circular spline's annulus) is rejected, which leaves the golden step.
pub(super) fn brent_argmin(
    f: &dyn Fn(f64) -> f64,
    a: f64,
    b: f64,
    xtol: f64,
) -> (f64, f64, [f64; 2]) {
    brent_argmin_beside(f, a, b, xtol, None)
}

/// A run of [`brent_argmin`] from a local minimum of the flank's samples at an end of
/// the flank may stop once its bracket has shrunk to this fraction of the start while
/// still touching that end (see [`brent_argmin_beside`]).
const END_RUN_FRACTION: f64 = 0.01;

/// [`brent_argmin`] beside a known value: with `end` = (x_e, f(x_e)) for x_e = a or b,
/// the run stops early, returning its best point so far, once (i) the bracket is
/// within [`END_RUN_FRACTION`] of its start and still ends at x_e, (ii) every value
/// found is above f(x_e), and (iii) so is f one tolerance inside x_e. The full run
/// would then go on towards x_e — 71 % of the flank search's runs (113 784 of 155 574
/// on paper-2's wedge efficiency) are such runs onto an end of the flank, about 30
/// evaluations each — and its result would lose to f(x_e), so the caller, who takes
/// the smaller of the two, gets the same. Where (iii) fails (a minimum just inside
/// x_e) the run goes on unchanged. It differs from the full run only where f, rising
/// from x_e, dips below f(x_e) within the last hundredth of the bracket: on paper-2's
/// wedge efficiency in none of those runs (at a fraction of 0.03, in 3, by 4·10⁻¹⁵ m).
pub(super) fn brent_argmin_beside(
    f: &dyn Fn(f64) -> f64,
    mut a: f64,
    mut b: f64,
    xtol: f64,
    end: Option<(f64, f64)>,
) -> (f64, f64, [f64; 2]) {
    const CGOLD: f64 = 0.381_966_011_250_105_1;
    if a == b {
        return (f(a), a, [a, b]);
    }
    let (a0, b0) = (a, b);
    let mut end = end;
    let mut x = a + CGOLD * (b - a);
    let mut fx = f(x);
    let (mut w, mut v) = (x, x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..100 {
        let xm = 0.5 * (a + b);
        let tol1 = xtol + f64::EPSILON * x.abs();
        let tol2 = 2.0 * tol1;
        if (x - xm).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        if let Some((xe, fe)) = end {
            let low = xe == a0;
            let touching = if low { a == a0 } else { b == b0 };
            if touching && b - a <= END_RUN_FRACTION * (b0 - a0) && fx > fe {
                let inside = if low { a0 + tol1 } else { b0 - tol1 };
                let fi = f(inside);
                if fi > fe {
                    return (fx.min(fi), x, [a, b]);
                }
                // A minimum just inside the end: the full run.
                end = None;
            }
        }
        let mut golden = true;
        if e.abs() > tol1 {
            // The parabola through (v, w, x).
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            let last = e;
            e = d;
            if p.is_finite()
                && q.is_finite()
                && p.abs() < (0.5 * q * last).abs()
                && p > q * (a - x)
                && p < q * (b - x)
            {
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = tol1.copysign(xm - x);
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= xm { a - x } else { b - x };
            d = CGOLD * e;
        }
        let u = if d.abs() >= tol1 {
            x + d
        } else {
            x + tol1.copysign(d)
        };
        let fu = f(u);
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    (fx, x, [a, b])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::gap::SEARCH_XTOL;
    use std::cell::Cell;

    /// Brent's minimiser on closed forms: the minimiser to within its stopping bracket
    /// (a smooth minimum, a kink, a minimum next to an infinite part, one at the
    /// bracket's end), and a smooth minimum in fewer evaluations than the 30 of the
    /// golden-section search it replaced.
    #[test]
    fn brent_finds_the_minima_of_closed_forms() {
        let tol = SEARCH_XTOL;
        let calls = Cell::new(0);
        let quadratic = |x: f64| {
            calls.set(calls.get() + 1);
            (x - 0.3).powi(2) + 1.0
        };
        let (f, x, [a, b]) = brent_argmin(&quadratic, 0.0, 1.0, tol);
        assert!((x - 0.3).abs() < 4.0 * tol, "x = {x}");
        assert!((f - 1.0).abs() < 1e-12 && a <= x && x <= b);
        assert!(calls.get() < 15, "{} evaluations", calls.get());
        // (function, bracket, minimiser)
        type Case<'a> = (&'a dyn Fn(f64) -> f64, f64, f64, f64);
        let cases: [Case; 3] = [
            (&|x: f64| (x - 0.7).abs(), 0.0, 1.0, 0.7),
            (
                &|x: f64| {
                    if x > 0.8 {
                        f64::INFINITY
                    } else {
                        (x - 0.75).powi(2)
                    }
                },
                0.0,
                1.0,
                0.75,
            ),
            (&|x: f64| x, 0.2, 1.0, 0.2),
        ];
        for (i, (g, lo, hi, at)) in cases.into_iter().enumerate() {
            let (_, x, _) = brent_argmin(g, lo, hi, tol);
            assert!((x - at).abs() < 4.0 * tol * (hi - lo), "case {i}: x = {x}");
        }
    }

    /// A run beside an end's value gives what the full run gives once the caller has
    /// taken the smaller of its result and the end's value — for a minimum at the end
    /// (in under half the evaluations), one just inside it (within the last hundredth
    /// of the bracket, which the probe inside the end sees) and a dip farther in —, at
    /// either end of the bracket.
    #[test]
    fn runs_beside_an_end_give_the_full_runs_result() {
        let tol = SEARCH_XTOL;
        type Case<'a> = (&'a dyn Fn(f64) -> f64, &'a str);
        let cases: [Case; 3] = [
            (&|x: f64| x + x * x, "rising from the end"),
            (&|x: f64| (x - 0.002).abs().sqrt(), "a minimum just inside"),
            (
                &|x: f64| x - 0.2 * (-((x - 0.1) / 0.02).powi(2)).exp(),
                "a dip farther in",
            ),
        ];
        for (g, what) in cases {
            for low in [true, false] {
                // On [0, 1] from the end at 0, or mirrored onto the end at 1.
                let calls = Cell::new(0);
                let f = |x: f64| {
                    calls.set(calls.get() + 1);
                    g(if low { x } else { 1.0 - x })
                };
                let xe = if low { 0.0 } else { 1.0 };
                let fe = f(xe);
                calls.set(0);
                let full = brent_argmin(&f, 0.0, 1.0, tol);
                let full_calls = calls.replace(0);
                let beside = brent_argmin_beside(&f, 0.0, 1.0, tol, Some((xe, fe)));
                let beside_calls = calls.get();
                let case = format!("{what}, end at {xe}");
                assert_eq!(full.0.min(fe), beside.0.min(fe), "{case}");
                if full.0 < fe {
                    assert_eq!(full.1, beside.1, "{case}");
                } else {
                    assert!(
                        2 * beside_calls < full_calls,
                        "{case}: {beside_calls} against {full_calls} evaluations"
                    );
                }
            }
        }
    }
}
