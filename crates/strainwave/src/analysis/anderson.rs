//! Anderson acceleration of a fixed-point iteration x ← G(x).
//!
//! The loaded solve's chord rounds (frozen force directions, exact gaps at each
//! reference) are such an iteration on the reference state: contact forces and windup
//! in, the solved state out. Near the solution it converges linearly, and at the
//! papers' interference its contraction factor can be ≈ 0.9 per round (60 rounds for
//! three decades). Anderson's method (type II; Walker & Ni, SIAM J. Numer. Anal. 49,
//! 2011) takes the next iterate as the combination of the last `depth` images that
//! minimises the linearised residual:
//!
//! γ = argmin ‖f_k − ΔF γ‖₂,  x_{k+1} = G(x_k) − ΔG γ,
//!
//! with f_i = G(x_i) − x_i and ΔF, ΔG the differences of successive residuals and
//! images. For an affine map it is a Krylov method (GMRES-equivalent), so a linear
//! contraction becomes superlinear; for a fixed linear model any combination of
//! states is itself a state of that model, which is why it suits the chord rounds.

use faer::prelude::*;

/// History of a fixed-point iteration and the mixing of its next iterate.
#[derive(Debug, Clone)]
pub struct Anderson {
    depth: usize,
    /// Scale of each component (the residual norm is taken on x/scale).
    scale: Vec<f64>,
    /// (x_i, G(x_i)), oldest first, at most `depth + 1`.
    history: Vec<(Vec<f64>, Vec<f64>)>,
}

impl Anderson {
    /// Empty history; `depth` past differences are mixed (at least 1).
    pub fn new(depth: usize) -> Self {
        Anderson {
            depth: depth.max(1),
            scale: Vec::new(),
            history: Vec::new(),
        }
    }

    /// Forgets the history (the problem's unknowns changed).
    pub fn reset(&mut self) {
        self.history.clear();
        self.scale.clear();
    }

    /// Number of stored pairs.
    pub fn len(&self) -> usize {
        self.history.len()
    }

    /// Whether there is no history.
    pub fn is_empty(&self) -> bool {
        self.history.is_empty()
    }

    /// Records the pair (x, G(x)) and returns the next iterate: G(x) itself until two
    /// pairs are known, then the Anderson mix. `scale` (one positive number per
    /// component) is fixed by the first pair after a reset. Pairs of another length
    /// than the history's restart it.
    pub fn next(&mut self, x: Vec<f64>, gx: Vec<f64>, scale: &[f64]) -> Vec<f64> {
        if self
            .history
            .first()
            .is_some_and(|(h, _)| h.len() != x.len())
            || scale.len() != x.len()
        {
            self.reset();
        }
        if self.history.is_empty() {
            self.scale = scale
                .iter()
                .map(|s| s.abs().max(f64::MIN_POSITIVE))
                .collect();
        }
        self.history.push((x, gx));
        if self.history.len() > self.depth + 1 {
            self.history.remove(0);
        }
        let k = self.history.len();
        let latest = self.history[k - 1].1.clone();
        if k < 2 {
            return latest;
        }
        let residual = |i: usize| -> Vec<f64> {
            let (x, g) = &self.history[i];
            g.iter()
                .zip(x)
                .zip(&self.scale)
                .map(|((g, x), s)| (g - x) / s)
                .collect()
        };
        let f: Vec<Vec<f64>> = (0..k).map(residual).collect();
        let m = k - 1;
        // ΔF columns and the normal equations (ΔFᵀΔF) γ = ΔFᵀ f_k, lightly
        // regularised so that nearly dependent differences do not blow γ up.
        let df: Vec<Vec<f64>> = (0..m)
            .map(|j| f[j + 1].iter().zip(&f[j]).map(|(a, b)| a - b).collect())
            .collect();
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        let mut a = faer::Mat::<f64>::zeros(m, m);
        let mut rhs = faer::Mat::<f64>::zeros(m, 1);
        for i in 0..m {
            for j in 0..m {
                a[(i, j)] = dot(&df[i], &df[j]);
            }
            rhs[(i, 0)] = dot(&df[i], &f[m]);
        }
        let trace: f64 = (0..m).map(|i| a[(i, i)]).sum();
        if !(trace > 0.0 && trace.is_finite()) {
            return latest;
        }
        for i in 0..m {
            a[(i, i)] += 1e-10 * trace;
        }
        let gamma = a.partial_piv_lu().solve(&rhs);
        let mut out = latest;
        for j in 0..m {
            let (g1, g0) = (&self.history[j + 1].1, &self.history[j].1);
            let c = gamma[(j, 0)];
            if !c.is_finite() {
                return self.history[k - 1].1.clone();
            }
            for ((o, a), b) in out.iter_mut().zip(g1).zip(g0) {
                *o -= c * (a - b);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fixed point of an affine contraction x ← A x + b in n dimensions is found in
    /// about n + 2 Anderson steps (the GMRES iterate after n differences, mapped once
    /// more by G; one more for rounding and the regularisation), where the plain
    /// iteration needs hundreds.
    #[test]
    fn an_affine_contraction_converges_in_a_few_steps() {
        let n = 4;
        // A = 0.95 · rotation-and-shear: contraction factor ≈ 0.95 per step.
        let a = [
            [0.9, 0.1, 0.0, 0.0],
            [-0.1, 0.9, 0.05, 0.0],
            [0.0, 0.0, 0.95, 0.02],
            [0.0, 0.0, 0.0, 0.93],
        ];
        let b = [1.0, -2.0, 0.5, 3.0];
        let g = |x: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|i| (0..n).map(|j| a[i][j] * x[j]).sum::<f64>() + b[i])
                .collect()
        };
        // The exact fixed point by the plain iteration run to the end.
        let mut exact = vec![0.0; n];
        for _ in 0..5000 {
            exact = g(&exact);
        }
        let err = |x: &[f64]| {
            x.iter()
                .zip(&exact)
                .map(|(p, q)| (p - q).abs())
                .fold(0.0, f64::max)
        };
        let mut acc = Anderson::new(5);
        let mut x = vec![0.0; n];
        let mut steps = 0;
        while err(&x) > 1e-10 && steps < 50 {
            let gx = g(&x);
            x = acc.next(x, gx, &[1.0; 4]);
            steps += 1;
        }
        assert!(steps <= n + 3, "{steps} steps, error {}", err(&x));
        // The plain iteration is far slower.
        let mut y = vec![0.0; n];
        for _ in 0..steps {
            y = g(&y);
        }
        assert!(err(&y) > 1e-3);
    }

    #[test]
    fn a_change_of_length_restarts_the_history() {
        let mut acc = Anderson::new(3);
        acc.next(vec![0.0, 0.0], vec![1.0, 1.0], &[1.0, 1.0]);
        acc.next(vec![1.0, 1.0], vec![1.5, 1.5], &[1.0, 1.0]);
        assert_eq!(acc.len(), 2);
        let out = acc.next(vec![0.0; 3], vec![2.0; 3], &[1.0; 3]);
        assert_eq!(out, vec![2.0; 3]);
        assert_eq!(acc.len(), 1);
    }
}
