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
    pub(crate) fn cholesky(&self) -> Result<BandCholesky, usize> {
        let (n, b) = (self.order(), self.band);
        let w = b + 1;
        let mut l = vec![0.0; n * w];
        // Lᵀ by rows as well, for the backward substitution: U[j][j + d] = L[j + d][j].
        let mut upper = vec![0.0; n * w];
        for i in 0..n {
            // L[i][j] = (A[i][j] − Σ_k L[i][k] L[j][k]) / L[j][j] for k from i − b up to
            // j − 1, the rows of L ahead of row i, which is filled from its left end.
            let (before, row) = l.split_at_mut(i * w);
            let row = &mut row[..w];
            let first = i.saturating_sub(b);
            for d in (0..=b.min(i)).rev() {
                let j = i - d;
                let terms = j - first;
                // L[i][k] and L[j][k] for k = j − 1 down to `first`, taken from k = first up.
                let lj = if d == 0 {
                    &row[1..=terms]
                } else {
                    &before[j * w + 1..=j * w + terms]
                };
                let li = &row[d + 1..=d + terms];
                let mut s = self.a[i * w + d];
                for t in (0..terms).rev() {
                    s -= li[t] * lj[t];
                }
                if d == 0 {
                    if s.is_nan() || s <= 1e-13 * self.a[i * w].abs() {
                        return Err(i);
                    }
                    row[0] = s.sqrt();
                } else {
                    row[d] = s / before[j * w];
                }
                upper[j * w + d] = row[d];
            }
        }
        Ok(BandCholesky { band: b, l, upper })
    }
}

/// Right-hand sides that [`BandCholesky::solve_many`] takes side by side: each pass
/// over the factor does the same operation on all of them (vector instructions).
pub const LANES: usize = 8;

/// The Cholesky factor of a [`BandMatrix`], stored like it.
#[derive(Debug, Clone, PartialEq)]
pub struct BandCholesky {
    band: usize,
    /// L by rows of its band, `l[i (b + 1) + d]` = L[i][i − d].
    l: Vec<f64>,
    /// Lᵀ by rows of its band, `upper[i (b + 1) + d]` = L[i + d][i].
    upper: Vec<f64>,
}

impl BandCholesky {
    /// Solves A X = B in place for `count` right-hand sides stored by rows (entry i of
    /// right-hand side c at `x[i count + c]`): one pass over the factor for each
    /// [`LANES`] of them side by side, each solved with the same operations whatever
    /// their number (bit for bit).
    pub fn solve_many(&self, x: &mut [f64], count: usize) {
        let n = self.order();
        assert_eq!(x.len(), n * count, "right-hand sides of the wrong length");
        let mut lanes = vec![[0.0; LANES]; n];
        for start in (0..count).step_by(LANES) {
            let width = LANES.min(count - start);
            for (i, lane) in lanes.iter_mut().enumerate() {
                *lane = [0.0; LANES];
                lane[..width].copy_from_slice(&x[i * count + start..i * count + start + width]);
            }
            self.forward(&mut lanes);
            self.backward(&mut lanes);
            for (i, lane) in lanes.iter().enumerate() {
                x[i * count + start..i * count + start + width].copy_from_slice(&lane[..width]);
            }
        }
    }

    /// Order n.
    fn order(&self) -> usize {
        self.l.len() / (self.band + 1)
    }

    /// L y = b in place, row by row: y_i = (b_i − Σ_{d=1..b} L[i][i − d] y_{i−d}) / L[i][i].
    fn forward(&self, y: &mut [[f64; LANES]]) {
        let w = self.band + 1;
        for i in 0..y.len() {
            let row = &self.l[i * w..(i + 1) * w];
            let reach = self.band.min(i);
            let (done, rest) = y.split_at_mut(i);
            let mut s = rest[0];
            for (a, yd) in row[1..=reach].iter().zip(done.iter().rev()) {
                for (sk, yk) in s.iter_mut().zip(yd) {
                    *sk -= a * yk;
                }
            }
            for sk in &mut s {
                *sk /= row[0];
            }
            rest[0] = s;
        }
    }

    /// Lᵀ x = y in place, from the last row: x_i = (y_i − Σ_{d=1..b} L[i + d][i] x_{i+d}) / L[i][i].
    fn backward(&self, y: &mut [[f64; LANES]]) {
        let w = self.band + 1;
        let n = y.len();
        for i in (0..n).rev() {
            let row = &self.upper[i * w..(i + 1) * w];
            let reach = self.band.min(n - 1 - i);
            let (head, after) = y.split_at_mut(i + 1);
            let mut s = head[i];
            for (a, xd) in row[1..=reach].iter().zip(after.iter()) {
                for (sk, xk) in s.iter_mut().zip(xd) {
                    *sk -= a * xk;
                }
            }
            for sk in &mut s {
                *sk /= row[0];
            }
            head[i] = s;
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

    /// The factorisation and the substitutions as the textbook writes them, one entry
    /// at a time: the reference for the sliced and lane-wise forms above.
    fn textbook(a: &BandMatrix, x: &mut [f64], count: usize) -> Vec<f64> {
        let (n, b) = (a.order(), a.band);
        let w = b + 1;
        let mut l = vec![0.0; n * w];
        for i in 0..n {
            for d in (0..=b.min(i)).rev() {
                let j = i - d;
                let mut s = a.a[i * w + d];
                for k in i.saturating_sub(b)..j {
                    s -= l[i * w + i - k] * l[j * w + j - k];
                }
                l[i * w + d] = if d == 0 { s.sqrt() } else { s / l[j * w] };
            }
        }
        for c in 0..count {
            for i in 0..n {
                let mut s = x[i * count + c];
                for d in 1..=b.min(i) {
                    s -= l[i * w + d] * x[(i - d) * count + c];
                }
                x[i * count + c] = s / l[i * w];
            }
            for i in (0..n).rev() {
                let mut s = x[i * count + c];
                for d in 1..=b.min(n - 1 - i) {
                    s -= l[(i + d) * w + d] * x[(i + d) * count + c];
                }
                x[i * count + c] = s / l[i * w];
            }
        }
        l
    }

    #[test]
    fn the_factor_and_the_solves_are_the_textbook_loops_bit_for_bit() {
        for (n, b) in [(1, 0), (5, 1), (12, 3), (40, 11), (9, 11)] {
            let mut a = BandMatrix::zeros(n, b);
            for i in 0..n {
                a.add(i, i, 4.0 * b as f64 + 2.0 + (i as f64 * 0.41).sin());
                for d in 1..=b.min(i) {
                    a.add(i, i - d, (1.3 * (i * 7 + d) as f64).cos() / d as f64);
                }
            }
            let factor = a.cholesky().unwrap();
            for count in [1, 2, 3, 4, 5, 7, 8, 9, 16, 21] {
                let rhs: Vec<f64> = (0..n * count).map(|k| (k as f64 * 0.73).sin()).collect();
                let mut want = rhs.clone();
                let l = textbook(&a, &mut want, count);
                assert_eq!(factor.l, l, "factor of n = {n}, b = {b}");
                let mut got = rhs;
                factor.solve_many(&mut got, count);
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(
                    bits(&got),
                    bits(&want),
                    "n = {n}, b = {b}, {count} right-hand sides"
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
