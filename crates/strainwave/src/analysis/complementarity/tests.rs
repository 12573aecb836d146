//! Tests of the contact problem's solvers against closed forms and each other.

use super::*;

/// `pr` solved by `method` with the default options.
fn solved(pr: &Problem, method: Method) -> Solution {
    pr.solve(&Options {
        method,
        ..Options::default()
    })
    .unwrap()
}

/// A rigid punch on a row of springs (a Winkler foundation): nodes i at x_i with
/// gap0 = x_i² (a parabolic punch), compliance diag(1/k), pushed by a load P
/// through one free unknown t (the punch's approach, gap −= t). Closed form: the
/// contact zone is x_i² < t and Σ k (t − x_i²) = P.
fn winkler(p: f64, law: Law) -> Problem {
    let n = 41;
    let xs: Vec<f64> = (0..n)
        .map(|i| -1.0 + 2.0 * i as f64 / (n - 1) as f64)
        .collect();
    let k = 1e3;
    let compliance = Mat::from_fn(n, n, |i, j| {
        if i == j && law == Law::Rigid {
            1.0 / k
        } else {
            0.0
        }
    });
    Problem {
        gap0: xs.iter().map(|x| x * x * 1e-3).collect(),
        compliance,
        coupling: Mat::from_fn(n, 1, |_, _| -1.0),
        load: vec![-p],
        laws: vec![law; n],
    }
}

#[test]
fn free_unknowns_the_active_nodes_cannot_tell_apart_are_held() {
    // Three free unknowns over five nodes: the second column is twice the first on
    // nodes 0–2, so with only those active it repeats the first and is held; with
    // node 3 active too it is its own. The third is seen by node 4 only.
    let coupling = Mat::from_fn(5, 3, |i, k| match (i, k) {
        (_, 0) => 1.0 + i as f64,
        (3, 1) => 7.0,
        (_, 1) => 2.0 * (1.0 + i as f64),
        (4, 2) => 1.0,
        _ => 0.0,
    });
    let pr = Problem {
        gap0: vec![0.0; 5],
        compliance: Mat::identity(5, 5),
        coupling,
        load: vec![0.0; 3],
        laws: vec![Law::Rigid; 5],
    };
    assert_eq!(pr.undetermined_free(&[0, 1, 2]), vec![false, true, false]);
    assert_eq!(
        pr.undetermined_free(&[0, 1, 2, 3]),
        vec![false, false, false]
    );
    assert_eq!(pr.undetermined_free(&[0, 4]), vec![false, true, false]);
}

#[test]
fn springs_under_a_punch_match_the_closed_form() {
    for method in [Method::ActiveSet, Method::RestoringForces] {
        let pr = winkler(0.05, Law::Rigid);
        let s = solved(&pr, method);
        let t = s.free[0];
        let total: f64 = pr.gap0.iter().map(|g| (1e3 * (t - g)).max(0.0)).sum();
        assert!((total - 0.05).abs() < 1e-12, "{method:?}: {total}");
        for (f, g) in s.forces.iter().zip(&pr.gap0) {
            assert!((f - (1e3 * (t - g)).max(0.0)).abs() < 1e-12);
        }
    }
}

#[test]
fn a_load_on_a_free_unknown_with_no_closed_node_is_carried() {
    // Four pressed springs that do not feel the punch (no coupling) and five open
    // springs under it: the active set starts from the closed nodes only, which
    // leaves the punch's displacement undetermined — the Newton system was
    // singular ("did not converge in 0 iterations"). The punch must close the gap
    // and carry the load as the springs' closed form says.
    let (k, p) = (1e3, 0.05);
    let open: Vec<f64> = (0..5)
        .map(|i| 1e-5 + 1e-3 * (i as f64 * 0.1).powi(2))
        .collect();
    let n = 4 + open.len();
    let pr = Problem {
        gap0: [vec![-1e-4; 4], open.clone()].concat(),
        compliance: Mat::from_fn(n, n, |i, j| if i == j { 1.0 / k } else { 0.0 }),
        coupling: Mat::from_fn(n, 1, |i, _| if i < 4 { 0.0 } else { -1.0 }),
        load: vec![-p],
        laws: vec![Law::Rigid; n],
    };
    for method in [Method::ActiveSet, Method::RestoringForces] {
        let s = solved(&pr, method);
        let t = s.free[0];
        for f in &s.forces[..4] {
            assert!((f - k * 1e-4).abs() < 1e-12, "{method:?}: pressed {f}");
        }
        let total: f64 = open.iter().map(|g| (k * (t - g)).max(0.0)).sum();
        assert!((total - p).abs() < 1e-12, "{method:?}: {total}");
        for (f, g) in s.forces[4..].iter().zip(&open) {
            assert!((f - (k * (t - g)).max(0.0)).abs() < 1e-12, "{method:?}");
        }
    }
}

#[test]
fn hertz_nodes_carry_the_load_by_the_three_halves_law() {
    // Independent Hertz springs under a rigid flat punch: f_i = K (t − g_i)^{3/2}.
    let k = 1e9;
    for method in [Method::ActiveSet, Method::RestoringForces] {
        let pr = winkler(10.0, Law::Hertz { k });
        let s = solved(&pr, method);
        let t = s.free[0];
        let total: f64 = s.forces.iter().sum();
        assert!((total - 10.0).abs() < 1e-8, "{total}");
        for (f, g) in s.forces.iter().zip(&pr.gap0) {
            let want = k * (t - g).max(0.0).powf(1.5);
            assert!((f - want).abs() < 1e-7 * 10.0, "{f} {want}");
        }
    }
}

#[test]
fn both_methods_agree_on_a_coupled_problem() {
    // A coupled, fully populated compliance (a discretised elastic half-plane-like
    // kernel) with mixed laws.
    let n = 30;
    let c = Mat::from_fn(n, n, |i, j| 1e-6 / (1.0 + (i as f64 - j as f64).abs()));
    let laws: Vec<Law> = (0..n)
        .map(|i| match i % 3 {
            0 => Law::Rigid,
            1 => Law::Linear { stiffness: 1e6 },
            _ => Law::Hertz { k: 1e10 },
        })
        .collect();
    let pr = Problem {
        gap0: (0..n)
            .map(|i| 1e-5 * ((i as f64 - 12.0) / 6.0).powi(2) - 2e-6)
            .collect(),
        compliance: c,
        coupling: Mat::zeros(n, 0),
        load: vec![],
        laws,
    };
    let a = pr.solve(&Options::default()).unwrap();
    let b = pr
        .solve(&Options {
            method: Method::RestoringForces,
            ..Options::default()
        })
        .unwrap();
    let fmax = a.forces.iter().fold(0.0f64, |x, &y| x.max(y));
    let gmax = pr.gap0.iter().fold(0.0f64, |x, &y| x.max(y.abs()));
    for i in 0..n {
        assert!((a.forces[i] - b.forces[i]).abs() < 1e-9 * fmax, "{i}");
        assert!(a.forces[i] >= 0.0 && a.gaps[i] >= -1e-9 * gmax);
        assert!((a.forces[i] * a.gaps[i]).abs() <= 1e-9 * fmax * gmax);
    }
    assert!(a.forces.contains(&0.0) && a.forces.iter().any(|&f| f > 0.0));
}

#[test]
fn strain_energy_is_half_the_work_of_the_contact_forces() {
    // Clapeyron: for springs pushed by a rigid punch through t, the stored energy
    // is ½ Σ f_i (t − g0_i) over the loaded springs; for Hertz nodes it is
    // Σ (2/5) f_i δ_i.
    let pr = winkler(0.05, Law::Rigid);
    let s = pr.solve(&Options::default()).unwrap();
    let t = s.free[0];
    let want: f64 = s
        .forces
        .iter()
        .zip(&pr.gap0)
        .map(|(f, g)| 0.5 * f * (t - g))
        .sum();
    assert!((pr.strain_energy(&s.forces) - want).abs() < 1e-12 * want);
    let k = 1e9;
    let pr = winkler(10.0, Law::Hertz { k });
    let s = pr.solve(&Options::default()).unwrap();
    let t = s.free[0];
    let want: f64 = pr
        .gap0
        .iter()
        .map(|g| 0.4 * k * (t - g).max(0.0).powf(2.5))
        .sum();
    assert!((pr.strain_energy(&s.forces) - want).abs() < 1e-9 * want);
}

#[test]
fn an_unbounded_problem_is_an_error_not_an_answer() {
    // Equilibrium asks for a pull (negative force) that no contact can give.
    let pr = winkler(-1.0, Law::Rigid);
    assert!(pr
        .solve(&Options {
            max_iterations: 50,
            ..Options::default()
        })
        .is_err());
}
