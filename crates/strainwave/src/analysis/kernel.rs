//! The ring's cosine-series kernels (docs/model.md §4): K(Δ) = Σ_n w_n cos nΔ and its slope
//! dK/dΔ = −Σ_n n w_n sin nΔ for weights w_n (a harmonic compliance times a power of
//! the hat factor σ_n), summed with the Chebyshev recurrence from cos Δ (and sin Δ),
//! eight angles side by side.
//!
//! Each term depends on the one before, so one angle's sum waits on its own latency;
//! eight angles in lanes keep the vector units busy. Each lane does the one-angle
//! recurrence's operations in its order (the tests' reference), so the lanes give
//! the same bits as one angle at a time.

/// Angles that [`cosines`] and [`cosine_slopes`] take side by side.
const LANES: usize = 8;

/// K(Δ) = Σ_n w_n cos nΔ at each of `deltas`, with cos(n+1)Δ = 2 cos Δ cos nΔ −
/// cos(n−1)Δ, [`LANES`] angles at a time.
pub(crate) fn cosines(weights: &[f64], deltas: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(deltas.len());
    for chunk in deltas.chunks(LANES) {
        let mut c1 = [0.0; LANES];
        for (c, d) in c1.iter_mut().zip(chunk) {
            *c = d.cos();
        }
        let (mut prev, mut cur) = ([1.0; LANES], c1);
        let mut sum = [weights.first().copied().unwrap_or(0.0); LANES];
        for w in weights.iter().skip(1) {
            for k in 0..LANES {
                sum[k] += w * cur[k];
                let next = 2.0 * c1[k] * cur[k] - prev[k];
                prev[k] = cur[k];
                cur[k] = next;
            }
        }
        out.extend_from_slice(&sum[..chunk.len()]);
    }
    out
}

/// dK/dΔ = −Σ_n n w_n sin nΔ at each of `deltas`, with sin(n+1)Δ = 2 cos Δ sin nΔ −
/// sin(n−1)Δ, [`LANES`] angles at a time.
pub(crate) fn cosine_slopes(weights: &[f64], deltas: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(deltas.len());
    for chunk in deltas.chunks(LANES) {
        let (mut c1, mut cur) = ([0.0; LANES], [0.0; LANES]);
        for ((c, s), d) in c1.iter_mut().zip(cur.iter_mut()).zip(chunk) {
            (*s, *c) = (d.sin(), d.cos());
        }
        let mut prev = [0.0; LANES];
        let mut sum = [0.0; LANES];
        for (n, w) in weights.iter().enumerate().skip(1) {
            for k in 0..LANES {
                sum[k] -= n as f64 * w * cur[k];
                let next = 2.0 * c1[k] * cur[k] - prev[k];
                prev[k] = cur[k];
                cur[k] = next;
            }
        }
        out.extend_from_slice(&sum[..chunk.len()]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// K(Δ) = Σ_n w_n cos nΔ, with cos(n+1)Δ = 2 cos Δ cos nΔ − cos(n−1)Δ.
    fn cosine(weights: &[f64], delta: f64) -> f64 {
        let c1 = delta.cos();
        let (mut prev, mut cur) = (1.0, c1);
        let mut sum = weights.first().copied().unwrap_or(0.0);
        for w in weights.iter().skip(1) {
            sum += w * cur;
            let next = 2.0 * c1 * cur - prev;
            prev = cur;
            cur = next;
        }
        sum
    }

    /// dK/dΔ = −Σ_n n w_n sin nΔ, with sin(n+1)Δ = 2 cos Δ sin nΔ − sin(n−1)Δ.
    fn cosine_slope(weights: &[f64], delta: f64) -> f64 {
        let c1 = delta.cos();
        let (mut prev, mut cur) = (0.0, delta.sin());
        let mut sum = 0.0;
        for (n, w) in weights.iter().enumerate().skip(1) {
            sum -= n as f64 * w * cur;
            let next = 2.0 * c1 * cur - prev;
            prev = cur;
            cur = next;
        }
        sum
    }

    /// The lanes give each angle's one-at-a-time sum bit for bit, for counts that fill
    /// the lanes and that leave some empty, and the sums are the series they stand for.
    #[test]
    fn the_lanes_are_each_angle_alone_and_the_series() {
        let weights: Vec<f64> = (0..40).map(|n| 1.0 / (1.0 + (n * n) as f64)).collect();
        for count in [1, 7, 8, 9, 23] {
            let deltas: Vec<f64> = (0..count).map(|i| -2.9 + 0.37 * i as f64).collect();
            let (k, s) = (cosines(&weights, &deltas), cosine_slopes(&weights, &deltas));
            for (i, &d) in deltas.iter().enumerate() {
                assert_eq!(k[i].to_bits(), cosine(&weights, d).to_bits(), "K at {d}");
                assert_eq!(
                    s[i].to_bits(),
                    cosine_slope(&weights, d).to_bits(),
                    "K' at {d}"
                );
                let series: f64 = weights
                    .iter()
                    .enumerate()
                    .map(|(n, w)| w * (n as f64 * d).cos())
                    .sum();
                let slope: f64 = weights
                    .iter()
                    .enumerate()
                    .map(|(n, w)| -(n as f64) * w * (n as f64 * d).sin())
                    .sum();
                assert!((k[i] - series).abs() < 1e-13, "K at {d}: {} {series}", k[i]);
                assert!((s[i] - slope).abs() < 1e-12, "K' at {d}: {} {slope}", s[i]);
            }
        }
    }
}
