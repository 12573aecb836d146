//! Tests of the Hermite beam elements: closed-form beams, patch tests, refinement.

use super::*;

fn uniform(len: f64, ei: f64, k: f64, ne: usize) -> BeamMesh {
    BeamMesh::from_pieces(&[BeamPiece {
        length: len,
        stiffness: ei,
        foundation: k,
        elements: ne,
    }])
    .unwrap()
}

#[test]
fn cantilever_tip_load_is_exact() {
    // Cubic solution: W(0) = P L³/(3 EI), nodal values exact for Hermite cubics.
    let sys = BeamSystem::new(
        uniform(2.0, 3.0, 0.0, 5),
        EndCondition::Free,
        EndCondition::Clamped,
    )
    .unwrap();
    let d = sys.solve(&AxialLoad::unit_point(0.0)).unwrap();
    let expect = 8.0 / 9.0;
    assert!((d.value(0.0).unwrap() - expect).abs() < 1e-12);
    // Mid-span: W = P/(6EI) (2L³ − 3L² z + z³) at z = 1.
    let mid = (16.0 - 12.0 + 1.0) / 18.0;
    assert!((d.value(1.0).unwrap() - mid).abs() < 1e-12);
}

#[test]
fn uniform_load_element_vector() {
    let f = linear_load_vector(2.0, 3.0, 3.0);
    let expect = [3.0, 1.0, 3.0, -1.0];
    for (a, b) in f.iter().zip(expect) {
        assert!((a - b).abs() < 1e-14);
    }
    // Gauss integration of piecewise-linear loads matches the closed form.
    let m = uniform(2.0, 1.0, 1.0, 1);
    let g = m
        .load_vector(&AxialLoad::PiecewiseLinear(vec![(0.0, 1.0), (2.0, 4.0)]))
        .unwrap();
    let c = linear_load_vector(2.0, 1.0, 4.0);
    for (a, b) in g.iter().zip(c) {
        assert!((a - b).abs() < 1e-13);
    }
}

#[test]
fn free_free_beam_without_foundation_is_refused() {
    let err = BeamSystem::new(
        uniform(1.0, 1.0, 0.0, 4),
        EndCondition::Free,
        EndCondition::Free,
    )
    .unwrap_err();
    assert_eq!(err.key(), Some("ends"));
}

#[test]
fn banded_cholesky_matches_dense_product() {
    // K x = f is checked by forming K x element by element.
    let mesh = BeamMesh::from_pieces(&[
        BeamPiece {
            length: 0.3,
            stiffness: 2.0,
            foundation: 5.0,
            elements: 3,
        },
        BeamPiece {
            length: 0.7,
            stiffness: 0.5,
            foundation: 1.0,
            elements: 4,
        },
    ])
    .unwrap();
    let sys = BeamSystem::new(mesh.clone(), EndCondition::Free, EndCondition::Free).unwrap();
    let f = mesh
        .load_vector(&AxialLoad::unit_hat(0.1, 0.45, 0.8))
        .unwrap();
    let d = sys.solve_vector(&f).unwrap();
    let x = d.dofs();
    let mut kx = vec![0.0; mesh.dof_count()];
    let mut scale = vec![0.0; mesh.dof_count()];
    for e in 0..mesh.element_count() {
        let l = mesh.element_length(e);
        let (ei, k) = mesh.coefficients(e);
        let (kb, kf) = (bending_matrix(ei, l), foundation_matrix(k, l));
        for r in 0..4 {
            for c in 0..4 {
                let t = (kb[r][c] + kf[r][c]) * x[2 * e + c];
                kx[2 * e + r] += t;
                scale[2 * e + r] += t.abs();
            }
        }
    }
    for ((a, b), s) in kx.iter().zip(&f).zip(&scale) {
        assert!((a - b).abs() < 1e-13 * s, "{a} vs {b}");
    }
}
