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
    /// Row i's band, A[i][i − d] for d = 0..=b, at `a[i (b + 1) + d]`.
    a: Vec<f64>,
}

impl BandMatrix {
    /// An n × n zero matrix of half-bandwidth `band`.
    pub fn zeros(n: usize, band: usize) -> Self {
        BandMatrix {
            band,
            a: vec![0.0; n * (band + 1)],
        }
    }

    /// Order n.
    pub fn order(&self) -> usize {
        self.a.len() / (self.band + 1)
    }

    /// The stored entry A[i][i − d].
    fn at(&mut self, i: usize, d: usize) -> &mut f64 {
        &mut self.a[i * (self.band + 1) + d]
    }

    /// Adds `v` to `A[i][j]` (and, by symmetry, `A[j][i]`); |i − j| must be within the band.
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        let (hi, lo) = if i >= j { (i, j) } else { (j, i) };
        debug_assert!(hi - lo <= self.band, "entry outside the band");
        *self.at(hi, hi - lo) += v;
    }

    /// `A[i][j]`.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (hi, lo) = if i >= j { (i, j) } else { (j, i) };
        if hi - lo > self.band {
            0.0
        } else {
            self.a[hi * (self.band + 1) + hi - lo]
        }
    }

    /// y = A x.
    pub fn mul(&self, x: &[f64]) -> Vec<f64> {
        let n = self.order();
        let mut y = vec![0.0; n];
        for i in 0..n {
            for d in 0..=self.band.min(i) {
                let a = self.get(i, i - d);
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
        let a = self.at(i, 0).abs();
        let diag = if a > 0.0 { a } else { 1.0 };
        for d in 1..=self.band.min(i) {
            *self.at(i, d) = 0.0;
        }
        for d in 1..=self.band {
            if i + d < self.order() {
                *self.at(i + d, d) = 0.0;
            }
        }
        *self.at(i, 0) = diag;
    }

    /// Cholesky factor A = L Lᵀ; `Err(i)` at the first pivot that is not clearly
    /// positive (a singular or indefinite matrix).
    pub fn cholesky(&self) -> Result<BandCholesky, usize> {
        let (n, b) = (self.order(), self.band);
        let w = b + 1;
        let mut l = vec![0.0; n * w];
        for i in 0..n {
            for d in (0..=b.min(i)).rev() {
                let j = i - d;
                let mut s = self.a[i * w + d];
                for k in i.saturating_sub(b)..j {
                    s -= l[i * w + i - k] * l[j * w + j - k];
                }
                if d == 0 {
                    if s.is_nan() || s <= 1e-13 * self.a[i * w].abs() {
                        return Err(i);
                    }
                    l[i * w] = s.sqrt();
                } else {
                    l[i * w + d] = s / l[j * w];
                }
            }
        }
        Ok(BandCholesky { band: b, l })
    }
}

/// The Cholesky factor of a [`BandMatrix`], stored like it.
#[derive(Debug, Clone, PartialEq)]
pub struct BandCholesky {
    band: usize,
    l: Vec<f64>,
}

impl BandCholesky {
    /// Solves A X = B in place for `count` right-hand sides stored by rows (entry i of
    /// right-hand side c at `x[i count + c]`): one pass over the factor for all of
    /// them, each solved with the same operations whatever their number (bit for bit).
    pub fn solve_many(&self, x: &mut [f64], count: usize) {
        let w = self.band + 1;
        let n = self.l.len() / w;
        assert_eq!(x.len(), n * count, "right-hand sides of the wrong length");
        if count == 0 {
            return;
        }
        let mut s = vec![0.0; count];
        for i in 0..n {
            let row = &self.l[i * w..(i + 1) * w];
            s.copy_from_slice(&x[i * count..(i + 1) * count]);
            for d in 1..=self.band.min(i) {
                let a = row[d];
                for (si, xv) in s.iter_mut().zip(&x[(i - d) * count..(i - d + 1) * count]) {
                    *si -= a * xv;
                }
            }
            for (xv, si) in x[i * count..(i + 1) * count].iter_mut().zip(&s) {
                *xv = si / row[0];
            }
        }
        for i in (0..n).rev() {
            s.copy_from_slice(&x[i * count..(i + 1) * count]);
            for d in 1..=self.band.min(n - 1 - i) {
                let a = self.l[(i + d) * w + d];
                for (si, xv) in s.iter_mut().zip(&x[(i + d) * count..(i + d + 1) * count]) {
                    *si -= a * xv;
                }
            }
            let diag = self.l[i * w];
            for (xv, si) in x[i * count..(i + 1) * count].iter_mut().zip(&s) {
                *xv = si / diag;
            }
        }
    }

    /// Solves A x = b in place ([`Self::solve_many`] with one right-hand side).
    pub fn solve(&self, x: &mut [f64]) {
        self.solve_many(x, 1);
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
    fn many_right_hand_sides_solve_as_each_alone() {
        let n = 30;
        let mut a = BandMatrix::zeros(n, 4);
        for i in 0..n {
            a.add(i, i, 8.0 + (i as f64 * 0.3).cos());
            for d in 1..=4.min(i) {
                a.add(i, i - d, 0.5 / d as f64 * (i as f64 + d as f64).sin());
            }
        }
        let f = a.cholesky().unwrap();
        let count = 3;
        let rhs: Vec<Vec<f64>> = (0..count)
            .map(|c| {
                (0..n)
                    .map(|i| ((i * (c + 2)) as f64 * 0.37).sin())
                    .collect()
            })
            .collect();
        let mut many: Vec<f64> = (0..n * count).map(|k| rhs[k % count][k / count]).collect();
        f.solve_many(&mut many, count);
        for (c, b) in rhs.iter().enumerate() {
            let mut one = b.clone();
            f.solve(&mut one);
            for (i, v) in one.iter().enumerate() {
                assert_eq!(
                    v.to_bits(),
                    many[i * count + c].to_bits(),
                    "rhs {c}, row {i}"
                );
            }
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
