//! Banded symmetric positive definite systems: assembly storage and a Cholesky
//! factorisation in O(n b²) for half-bandwidth b, solves in O(n b).
//!
//! The one-dimensional shell elements along the meridian couple only neighbouring
//! degrees of freedom, so every harmonic's stiffness matrix is banded
//! ([`super::revolution`]). Storage is by rows of the lower band: `a[i][d]` is
//! A[i][i − d], d = 0..=b.

/// A symmetric matrix stored by its lower band.
#[derive(Debug, Clone, PartialEq)]
pub struct BandMatrix {
    band: usize,
    rows: Vec<Vec<f64>>,
}

impl BandMatrix {
    /// An n × n zero matrix of half-bandwidth `band`.
    pub fn zeros(n: usize, band: usize) -> Self {
        BandMatrix {
            band,
            rows: vec![vec![0.0; band + 1]; n],
        }
    }

    /// Order n.
    pub fn order(&self) -> usize {
        self.rows.len()
    }

    /// Adds `v` to A[i][j] (and, by symmetry, A[j][i]); |i − j| must be within the band.
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        let (hi, lo) = if i >= j { (i, j) } else { (j, i) };
        debug_assert!(hi - lo <= self.band, "entry outside the band");
        self.rows[hi][hi - lo] += v;
    }

    /// A[i][j].
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (hi, lo) = if i >= j { (i, j) } else { (j, i) };
        if hi - lo > self.band {
            0.0
        } else {
            self.rows[hi][hi - lo]
        }
    }

    /// y = A x.
    pub fn mul(&self, x: &[f64]) -> Vec<f64> {
        let n = self.order();
        let mut y = vec![0.0; n];
        for i in 0..n {
            for d in 0..=self.band.min(i) {
                let a = self.rows[i][d];
                y[i] += a * x[i - d];
                if d > 0 {
                    y[i - d] += a * x[i];
                }
            }
        }
        y
    }

    /// Holds DOF i at zero: its row and column are cleared and its diagonal kept
    /// (made positive), so the DOF decouples and solves as zero for a zero right-hand
    /// side.
    pub fn hold(&mut self, i: usize) {
        let a = self.rows[i][0].abs();
        let diag = if a > 0.0 { a } else { 1.0 };
        for d in 1..=self.band.min(i) {
            self.rows[i][d] = 0.0;
        }
        for d in 1..=self.band {
            if i + d < self.order() {
                self.rows[i + d][d] = 0.0;
            }
        }
        self.rows[i][0] = diag;
    }

    /// Cholesky factor A = L Lᵀ; `Err(i)` at the first pivot that is not clearly
    /// positive (a singular or indefinite matrix).
    pub fn cholesky(&self) -> Result<BandCholesky, usize> {
        let (n, b) = (self.order(), self.band);
        let mut l = vec![vec![0.0; b + 1]; n];
        for i in 0..n {
            for d in (0..=b.min(i)).rev() {
                let j = i - d;
                let mut s = self.rows[i][d];
                for k in i.saturating_sub(b)..j {
                    s -= l[i][i - k] * l[j][j - k];
                }
                if d == 0 {
                    if s.is_nan() || s <= 1e-13 * self.rows[i][0].abs() {
                        return Err(i);
                    }
                    l[i][0] = s.sqrt();
                } else {
                    l[i][d] = s / l[j][0];
                }
            }
        }
        Ok(BandCholesky { band: b, l })
    }
}

/// The Cholesky factor of a [`BandMatrix`].
#[derive(Debug, Clone, PartialEq)]
pub struct BandCholesky {
    band: usize,
    l: Vec<Vec<f64>>,
}

impl BandCholesky {
    /// Solves A x = b in place.
    pub fn solve(&self, x: &mut [f64]) {
        let (n, b) = (self.l.len(), self.band);
        for i in 0..n {
            let mut s = x[i];
            for d in 1..=b.min(i) {
                s -= self.l[i][d] * x[i - d];
            }
            x[i] = s / self.l[i][0];
        }
        for i in (0..n).rev() {
            let mut s = x[i];
            for d in 1..=b {
                if i + d < n {
                    s -= self.l[i + d][d] * x[i + d];
                }
            }
            x[i] = s / self.l[i][0];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_banded_system_to_rounding() {
        // A diagonally dominant matrix of half-bandwidth 3.
        let n = 40;
        let mut a = BandMatrix::zeros(n, 3);
        for i in 0..n {
            a.add(i, i, 10.0 + i as f64 * 0.1);
            for d in 1..=3 {
                if i >= d {
                    a.add(
                        i,
                        i - d,
                        1.0 / (d as f64 + 0.5) * if i % 2 == 0 { 1.0 } else { -1.0 },
                    );
                }
            }
        }
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin()).collect();
        let mut y = a.mul(&x);
        a.cholesky().unwrap().solve(&mut y);
        for (p, q) in x.iter().zip(&y) {
            assert!((p - q).abs() < 1e-13, "{p} {q}");
        }
    }

    #[test]
    fn a_singular_matrix_is_refused() {
        let mut a = BandMatrix::zeros(3, 1);
        for (i, j, v) in [
            (0, 0, 1.0),
            (1, 0, -1.0),
            (1, 1, 2.0),
            (2, 1, -1.0),
            (2, 2, 1.0),
        ] {
            a.add(i, j, v);
        }
        assert!(a.cholesky().is_err());
        a.hold(0);
        assert!(a.cholesky().is_ok());
    }
}
