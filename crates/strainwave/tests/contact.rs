//! The contact problem's solver (docs/model.md §5) on cases with a closed form.

use faer::Mat;
use strainwave::analysis::complementarity::{Law, Options, Problem};

/// The active nodes' block is factorised by Cholesky, by LU where Cholesky refuses it.
/// Two rigid nodes whose block is indefinite (C = [[1, 3], [3, 1]] µm/N, eigenvalues 4
/// and −2: not a compliance of an elastic body, but a block that Cholesky refuses),
/// both overlapping (g₀ = −1 and −2 µm): both stay active and C f = −g₀ gives
/// f = (0.625, 0.125) N, which only the LU branch can reach.
#[test]
fn an_active_block_that_cholesky_refuses_is_solved_by_lu() {
    let um = 1e-6;
    let problem = Problem {
        gap0: vec![-um, -2.0 * um],
        compliance: Mat::from_fn(2, 2, |i, j| if i == j { um } else { 3.0 * um }),
        coupling: Mat::zeros(2, 0),
        load: Vec::new(),
        laws: vec![Law::Rigid; 2],
    };
    let s = problem.solve(&Options::default()).unwrap();
    for (f, want) in s.forces.iter().zip([0.625, 0.125]) {
        assert!((f - want).abs() < 1e-12, "{:?}", s.forces);
    }
    assert!(s.gaps.iter().all(|g| g.abs() < 1e-18), "{:?}", s.gaps);
}
