//! A contact problem that a half turn maps onto itself, solved on half its nodes.
//!
//! A two-wave drive whose flexspline and circular spline have even tooth numbers, with
//! an even number of balls and of bore hats, is carried onto itself by a turn of π
//! about its axis: tooth k onto tooth k + z/2, ball j onto ball j + N/2, bore hat h
//! onto hat h + H/2, the cam (of period π) onto itself. Its discrete contact problem
//! ([`Problem`], docs/model.md §5) then has a permutation P of the nodes with P g₀ = g₀,
//! P C Pᵀ = C and equal laws at partners, and each free unknown's coupling column is
//! either even (the windup: B P = B) or odd (the ring's translation and tilt, the
//! n = 1 modes: P B = −B, with no load on them). The problem is the optimality system
//! of a strictly convex energy, so its solution is unique and carries the symmetry:
//! f_P(i) = f_i, the odd free unknowns zero. Putting f_P(i) = f_i leaves, for the
//! canonical node i of each pair (i < P(i)),
//!
//!   s_i = g₀_i + Σ_b (C_{i,b} + C_{i,P(b)}) f_b + Σ_even B_{ik} t_k + h_i(f_i),
//!   Σ_b B_{bk} f_b = r_k / 2 for the even unknowns,
//!
//! a problem of the same kind on half the nodes (the reduced compliance is symmetric:
//! C_{b,P(a)} = C_{P(b),a} = C_{a,P(b)}), whose solution, copied to the partners, is
//! the full one. The dense factorisations of the active set then cost an eighth and
//! the gap updates a quarter.
//!
//! Whether a problem has the symmetry is checked on its numbers, to [`SYMMETRY_TOL`]
//! relative: a drive without it (odd tooth numbers, a cam with odd harmonics, a state
//! that broke it) fails the check and is solved in full.

use faer::Mat;
use rayon::prelude::*;

use super::complementarity::{Options, Problem, Solution};
use crate::error::Result;

/// Relative tolerance of the symmetry check: entries of partners may differ by this
/// much of the largest entry (of g₀, C, or a coupling column). The half turn of a
/// symmetric drive reproduces them to rounding (at most 2.7·10⁻¹⁵ of g₀ and 1.5·10⁻¹⁵
/// of C over the rounds of `analyze` on paper-1 at X_b = 4.34 and paper-2); a drive
/// without the symmetry differs at order one.
pub const SYMMETRY_TOL: f64 = 1e-10;

/// Whether a and b, entries of partners, agree to [`SYMMETRY_TOL`] of `scale` (the
/// largest entry of their kind).
pub(crate) fn partners_agree(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= SYMMETRY_TOL * scale
}

/// The largest |x| of `values` (0 if none).
pub(crate) fn largest(values: impl IntoIterator<Item = f64>) -> f64 {
    values.into_iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// A [`Problem`] reduced by its half turn: the canonical nodes, the reduced problem,
/// and how to copy its solution back.
#[derive(Debug, Clone)]
pub struct HalfTurn {
    /// The canonical node of each pair (i < P(i)), in order: the reduced problem's
    /// nodes.
    canonical: Vec<usize>,
    /// P(i) for every node of the full problem.
    partner: Vec<usize>,
    /// Per free unknown of the full problem: its index in the reduced problem if its
    /// coupling is even, `None` if odd (zero at the solution).
    free: Vec<Option<usize>>,
    /// The problem on the canonical nodes.
    reduced: Problem,
}

impl HalfTurn {
    /// The reduction of `problem` by the node permutation `partner` (an involution
    /// without fixed points), or `None` if the problem is not invariant under it (to
    /// [`SYMMETRY_TOL`]) or `partner` is not such a permutation.
    pub fn of(problem: &Problem, partner: &[usize]) -> Option<Self> {
        let n = problem.len();
        // Sizes that do not fit are the full solve's error to report.
        if problem.compliance.nrows() != n || problem.compliance.ncols() != n {
            return None;
        }
        let canonical = Self::layout(problem, partner)?;
        let c = &problem.compliance;
        let c_scale = largest((0..n).map(|i| c[(i, i)]));
        let c_tol = SYMMETRY_TOL * c_scale;
        let turned_rows: Vec<usize> = canonical.iter().map(|&i| partner[i]).collect();
        // One pass over the columns, the canonical columns j in parallel, each read
        // with its partner P j once: every pair (i, j) against (P i, P j) — the
        // canonical rows against all columns cover them, as (P i, j) is (i, P j)
        // mirrored — for column j (C_ij against C_Pi,Pj) and column P j (C_i,Pj
        // against C_Pi,j), and the reduced column C_ij + C_i,Pj. Without a branch per
        // entry.
        let h = canonical.len();
        let mut reduced_c = Mat::<f64>::zeros(h, h);
        let symmetric = reduced_c
            .col_iter_mut()
            .zip(&canonical)
            .par_bridge()
            .map(|(mut out, &j)| {
                let (col, turned) = (c.col_as_slice(j), c.col_as_slice(partner[j]));
                let mut same = true;
                for (a, (&i, &pi)) in canonical.iter().zip(&turned_rows).enumerate() {
                    same &= (col[i] - turned[pi]).abs() <= c_tol;
                    same &= (turned[i] - col[pi]).abs() <= c_tol;
                    out[a] = col[i] + turned[i];
                }
                same
            })
            .reduce(|| true, |a, b| a && b);
        if !symmetric {
            return None;
        }
        Self::assemble(problem, partner, canonical, reduced_c)
    }

    /// The reduction of a problem whose reduced compliance C_ab + C_a,P(b) over the
    /// canonical nodes (in order) was built directly, by a model that commutes with
    /// the half turn by construction: `problem`'s compliance is not read (it may be
    /// empty), its gaps, laws and coupling are checked as in [`HalfTurn::of`].
    pub fn with_reduced_compliance(
        problem: &Problem,
        partner: &[usize],
        reduced: Mat<f64>,
    ) -> Option<Self> {
        let canonical = Self::layout(problem, partner)?;
        let h = canonical.len();
        if reduced.nrows() != h || reduced.ncols() != h {
            return None;
        }
        Self::assemble(problem, partner, canonical, reduced)
    }

    /// The canonical nodes (i < P(i), in order) where the sizes fit, `partner` is an
    /// involution without fixed points, partners have the same law, and the gaps are
    /// carried onto themselves.
    fn layout(problem: &Problem, partner: &[usize]) -> Option<Vec<usize>> {
        let n = problem.len();
        let sized = problem.coupling.nrows() == n
            && problem.load.len() == problem.coupling.ncols()
            && problem.laws.len() == n
            && partner.len() == n;
        let fits = sized
            && (0..n).all(|i| {
                let j = partner[i];
                j < n && j != i && partner[j] == i && problem.laws[i] == problem.laws[j]
            });
        if !fits {
            return None;
        }
        let g_scale = largest(problem.gap0.iter().copied());
        if !(0..n).all(|i| partners_agree(problem.gap0[i], problem.gap0[partner[i]], g_scale)) {
            return None;
        }
        Some((0..n).filter(|&i| i < partner[i]).collect())
    }

    /// The reduced problem from the canonical nodes and their compliance: each free
    /// unknown's coupling even (kept, its load halved) or odd (zero at the solution,
    /// without load), `None` if one is neither.
    fn assemble(
        problem: &Problem,
        partner: &[usize],
        canonical: Vec<usize>,
        compliance: Mat<f64>,
    ) -> Option<Self> {
        let n = problem.len();
        let close = partners_agree;
        let b = &problem.coupling;
        let l_scale = largest(problem.load.iter().copied());
        let mut free = Vec::with_capacity(b.ncols());
        let mut even = Vec::new();
        for k in 0..b.ncols() {
            let col = b.col_as_slice(k);
            let scale = largest(col.iter().copied());
            if (0..n).all(|i| close(col[i], col[partner[i]], scale)) {
                free.push(Some(even.len()));
                even.push(k);
            } else if (0..n).all(|i| close(col[i], -col[partner[i]], scale))
                && close(problem.load[k], 0.0, l_scale.max(f64::MIN_POSITIVE))
            {
                free.push(None);
            } else {
                return None;
            }
        }
        let h = canonical.len();
        let reduced = Problem {
            gap0: canonical.iter().map(|&i| problem.gap0[i]).collect(),
            compliance,
            coupling: Mat::from_fn(h, even.len(), |a, k| b[(canonical[a], even[k])]),
            load: even.iter().map(|&k| 0.5 * problem.load[k]).collect(),
            laws: canonical.iter().map(|&i| problem.laws[i]).collect(),
        };
        Some(HalfTurn {
            canonical,
            partner: partner.to_vec(),
            free,
            reduced,
        })
    }

    /// The full problem's strain energy ([`Problem::strain_energy`]) of a force state
    /// that the half turn carries onto itself: twice the reduced problem's at the
    /// canonical nodes (½ fᵀ C f = f_cᵀ (C_ab + C_a,P(b)) f_c, and each node's own
    /// energy twice).
    pub fn strain_energy(&self, forces: &[f64]) -> f64 {
        let fc: Vec<f64> = self.canonical.iter().map(|&i| forces[i]).collect();
        2.0 * self.reduced.strain_energy(&fc)
    }

    /// The reduced problem's compliance, for its storage.
    pub fn into_compliance(self) -> Mat<f64> {
        self.reduced.compliance
    }

    /// The reduced problem.
    pub fn reduced(&self) -> &Problem {
        &self.reduced
    }

    /// The reduction of the same problem with new gaps g₀ (its compliance, coupling,
    /// load and laws unchanged), what [`HalfTurn::of`] would give for it: `false`, and
    /// the reduction unchanged, if the new gaps are not carried onto themselves (to
    /// [`SYMMETRY_TOL`]) or do not fit.
    pub fn set_gaps(&mut self, gap0: &[f64]) -> bool {
        let n = self.partner.len();
        if gap0.len() != n {
            return false;
        }
        let scale = largest(gap0.iter().copied());
        if !(0..n).all(|i| partners_agree(gap0[i], gap0[self.partner[i]], scale)) {
            return false;
        }
        for (g, &i) in self.reduced.gap0.iter_mut().zip(&self.canonical) {
            *g = gap0[i];
        }
        true
    }

    /// A full problem's solution (a warm start) on the canonical nodes and the even
    /// free unknowns; `None` if it does not fit the full problem.
    pub fn restrict(&self, s: &Solution) -> Option<Solution> {
        let n = self.partner.len();
        if s.forces.len() != n || s.gaps.len() != n || s.free.len() != self.free.len() {
            return None;
        }
        Some(Solution {
            forces: self.canonical.iter().map(|&i| s.forces[i]).collect(),
            gaps: self.canonical.iter().map(|&i| s.gaps[i]).collect(),
            free: (0..s.free.len())
                .filter(|&k| self.free[k].is_some())
                .map(|k| s.free[k])
                .collect(),
            ..s.clone()
        })
    }

    /// The reduced problem's solution copied to the partners, the odd free unknowns
    /// zero: the full problem's solution.
    pub fn expand(&self, s: Solution) -> Solution {
        let n = self.partner.len();
        let (mut forces, mut gaps) = (vec![0.0; n], vec![0.0; n]);
        for (a, &i) in self.canonical.iter().enumerate() {
            let j = self.partner[i];
            forces[i] = s.forces[a];
            forces[j] = s.forces[a];
            gaps[i] = s.gaps[a];
            gaps[j] = s.gaps[a];
        }
        let free = self
            .free
            .iter()
            .map(|k| k.map_or(0.0, |k| s.free[k]))
            .collect();
        Solution {
            forces,
            gaps,
            free,
            ..s
        }
    }

    /// Solves the full problem on its half, from the full warm start `start` if given.
    pub fn solve_from(&self, options: &Options, start: Option<&Solution>) -> Result<Solution> {
        let start = start.and_then(|s| self.restrict(s));
        let s = self.reduced.solve_from(options, start.as_ref())?;
        Ok(self.expand(s))
    }
}

/// `problem` solved from `start`: on its half where `partner` is given and the problem
/// has the half turn ([`HalfTurn::of`]), else in full. Returns whether it was halved.
pub fn solve_halved_from(
    problem: &Problem,
    partner: Option<&[usize]>,
    options: &Options,
    start: Option<&Solution>,
) -> Result<(Solution, bool)> {
    match partner.and_then(|p| HalfTurn::of(problem, p)) {
        Some(h) => Ok((h.solve_from(options, start)?, true)),
        None => Ok((problem.solve_from(options, start)?, false)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::complementarity::Law;

    /// A ring of `n` (even) nodes around a punch: node i at angle 2πi/n with gap0 =
    /// a − b cos 2φ (of period π) plus `odd_gap` cos φ, compliance from a kernel of
    /// the angle difference with an odd (n = 1) and an even part, a Hertz law on every
    /// third pair of partners and a layer on the others, one even free unknown (a
    /// uniform approach, pushed by `load`) and two odd ones (a translation, without
    /// load).
    fn ring(n: usize, load: f64, odd_gap: f64) -> Problem {
        let phi = |i: usize| std::f64::consts::TAU * i as f64 / n as f64;
        let kernel = |d: f64| 1e-6 * (3.0 + 0.8 * d.cos() + 0.5 * (2.0 * d).cos());
        Problem {
            gap0: (0..n)
                .map(|i| 1e-5 * (1.0 - 2.0 * (2.0 * phi(i)).cos()) + odd_gap * phi(i).cos())
                .collect(),
            compliance: Mat::from_fn(n, n, |i, j| kernel(phi(i) - phi(j))),
            coupling: Mat::from_fn(n, 3, |i, k| match k {
                0 => -1.0,
                1 => phi(i).cos(),
                _ => phi(i).sin(),
            }),
            load: vec![-load, 0.0, 0.0],
            laws: (0..n)
                .map(|i| {
                    if (i % (n / 2)) % 3 == 0 {
                        Law::Hertz { k: 1e9 }
                    } else {
                        Law::Linear { stiffness: 1e7 }
                    }
                })
                .collect(),
        }
    }

    fn half_turn(n: usize) -> Vec<usize> {
        (0..n).map(|i| (i + n / 2) % n).collect()
    }

    /// New gaps on the same problem: the reduction updated in place is the one built
    /// for them, bit for bit; gaps without the symmetry are refused, the reduction
    /// kept.
    #[test]
    fn new_gaps_reduce_as_a_new_problem() {
        let n = 24;
        let mut p = ring(n, 50.0, 0.0);
        let mut h = HalfTurn::of(&p, &half_turn(n)).unwrap();
        for g in p.gap0.iter_mut() {
            *g = 1.7 * *g - 3e-6;
        }
        assert!(h.set_gaps(&p.gap0));
        let built = HalfTurn::of(&p, &half_turn(n)).unwrap();
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&h.reduced().gap0), bits(&built.reduced().gap0));
        let solved = |h: &HalfTurn| h.solve_from(&Options::default(), None).unwrap().forces;
        assert_eq!(bits(&solved(&h)), bits(&solved(&built)));
        let odd = ring(n, 50.0, 1e-6);
        assert!(!h.set_gaps(&odd.gap0));
        assert!(!h.set_gaps(&p.gap0[1..]));
        assert_eq!(bits(&h.reduced().gap0), bits(&built.reduced().gap0));
    }

    #[test]
    fn the_half_gives_the_full_solution() {
        let n = 24;
        let p = ring(n, 50.0, 0.0);
        let full = p.solve(&Options::default()).unwrap();
        let h = HalfTurn::of(&p, &half_turn(n)).expect("the ring has the half turn");
        assert_eq!(h.reduced().len(), n / 2);
        assert_eq!(h.reduced().coupling.ncols(), 1, "only the approach is even");
        let half = h.solve_from(&Options::default(), None).unwrap();
        let fmax = full.forces.iter().fold(0.0f64, |a, b| a.max(*b));
        assert!(fmax > 1.0, "the punch carries the load: {fmax}");
        for i in 0..n {
            assert!(
                (half.forces[i] - full.forces[i]).abs() <= 1e-9 * fmax,
                "node {i}: {} against {}",
                half.forces[i],
                full.forces[i]
            );
            assert!(
                (half.gaps[i] - full.gaps[i]).abs() <= 1e-9 * 1e-5,
                "gap of node {i}"
            );
        }
        for k in 0..3 {
            assert!((half.free[k] - full.free[k]).abs() <= 1e-9 * full.free[0].abs().max(1e-9));
        }
        // The full problem's virtual work: the even unknown's balance holds in full.
        let sum: f64 = half.forces.iter().sum();
        assert!((sum - 50.0).abs() < 1e-9 * 50.0, "Σ f = {sum}");
    }

    #[test]
    fn a_warm_start_from_the_full_solution_is_taken() {
        let n = 24;
        let p = ring(n, 50.0, 0.0);
        let full = p.solve(&Options::default()).unwrap();
        let h = HalfTurn::of(&p, &half_turn(n)).unwrap();
        let warm = h.solve_from(&Options::default(), Some(&full)).unwrap();
        assert_eq!(
            warm.iterations, 1,
            "the start's active set is the solution's"
        );
    }

    #[test]
    fn a_problem_without_the_symmetry_is_not_halved() {
        let n = 24;
        // An n = 1 term in the gaps (a cam with an odd harmonic).
        let p = ring(n, 50.0, 1e-7);
        assert!(HalfTurn::of(&p, &half_turn(n)).is_none());
        let (s, halved) =
            solve_halved_from(&p, Some(&half_turn(n)), &Options::default(), None).unwrap();
        assert!(!halved);
        assert_eq!(s, p.solve(&Options::default()).unwrap());
        // A load on an odd unknown.
        let mut q = ring(n, 50.0, 0.0);
        q.load[1] = 1.0;
        assert!(HalfTurn::of(&q, &half_turn(n)).is_none());
        // Not an involution without fixed points.
        let p = ring(n, 50.0, 0.0);
        assert!(HalfTurn::of(&p, &(0..n).collect::<Vec<_>>()).is_none());
        let mut bad = half_turn(n);
        bad.swap(0, 1);
        assert!(HalfTurn::of(&p, &bad).is_none());
        // Sizes that do not fit are left to the full solve, which names them.
        let mut short = ring(n, 50.0, 0.0);
        short.laws.pop();
        assert!(HalfTurn::of(&short, &half_turn(n)).is_none());
        let e = solve_halved_from(&short, Some(&half_turn(n)), &Options::default(), None);
        assert!(e.is_err());
    }
}
