//! The shell of revolution against closed forms and conservation laws.

use std::f64::consts::PI;
use std::sync::Arc;

use super::element::Section;
use super::*;

const E: f64 = 2.1e11;
const NU: f64 = 0.3;
const R: f64 = 0.07908;
const H: f64 = 3.16e-3;

fn pipe(length: f64, elements: usize) -> Arc<Meridian> {
    pipe_of(H, length, elements)
}

fn pipe_of(h: f64, length: f64, elements: usize) -> Arc<Meridian> {
    Arc::new(
        Meridian::new(
            (R, 0.0),
            &[Segment {
                to: (R, length),
                section: Section::isotropic(E, NU, h, 0.0),
                elements,
            }],
        )
        .unwrap(),
    )
}

/// Flügge's equations of a circular cylinder ("Stresses in Shells", §5.4; x axial,
/// ( )′ = a ∂/∂x, (˙) = ∂/∂φ, k = h²/(12a²), D = Eh/(1 − ν²), w outward) solved by
/// Navier's series for shear-diaphragm ends at x = 0 and L (w = v = N_x = M_x = 0):
/// u = Σ U_m cos λx cos nφ, v = Σ V_m sin λx sin nφ, w = Σ W_m sin λx cos nφ,
/// λ = mπ/L, under a band pressure p cos nφ on x1 < x < x2. Returns w(x) at `xs`.
fn flugge_navier(n: usize, h: f64, length: f64, band: (f64, f64), xs: &[f64]) -> Vec<f64> {
    let (a, nf) = (R, n as f64);
    let k = h * h / (12.0 * a * a);
    let d = E * h / (1.0 - NU * NU);
    let mut w = vec![0.0; xs.len()];
    for m in 1..=4000 {
        let lam = m as f64 * PI / length;
        let l = lam * a;
        let pm = 2.0 / (length * lam) * ((lam * band.0).cos() - (lam * band.1).cos());
        let (n2, l2) = (nf * nf, l * l);
        let c = 0.5 * (1.0 - NU);
        // Rows: the x-, φ- and radial equations; columns U, V, W.
        let mat = [
            [
                -l2 - c * n2 * (1.0 + k),
                0.5 * (1.0 + NU) * nf * l,
                NU * l + k * (l2 * l - c * n2 * l),
            ],
            [
                0.5 * (1.0 + NU) * l * nf,
                -n2 - c * l2 - k * 3.0 * c * l2,
                -nf - k * 0.5 * (3.0 - NU) * l2 * nf,
            ],
            [
                -NU * l + k * (c * l * n2 - l2 * l),
                nf + k * 0.5 * (3.0 - NU) * l2 * nf,
                1.0 + k * ((l2 + n2).powi(2) - 2.0 * n2 + 1.0),
            ],
        ];
        let rhs = [0.0, 0.0, pm * a * a / d];
        let sol = solve3(mat, rhs);
        for (wi, &x) in w.iter_mut().zip(xs) {
            *wi += sol[2] * (lam * x).sin();
        }
    }
    w
}

fn solve3(m: [[f64; 3]; 3], b: [f64; 3]) -> [f64; 3] {
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(m);
    let mut x = [0.0; 3];
    for (j, xj) in x.iter_mut().enumerate() {
        let mut mj = m;
        for i in 0..3 {
            mj[i][j] = b[i];
        }
        *xj = det(mj) / d;
    }
    x
}

/// The shear-diaphragm pipe: w = v = 0 at both ends; u held at one end for n = 0.
fn diaphragm_holds(mer: &Meridian, n: usize) -> Vec<(usize, Dof)> {
    let last = mer.nodes().len() - 1;
    let mut holds = vec![
        (0, Dof::Radial),
        (0, Dof::Circumferential),
        (last, Dof::Radial),
        (last, Dof::Circumferential),
    ];
    if n == 0 {
        holds.push((0, Dof::Axial));
    }
    holds
}

#[test]
fn a_long_pipe_under_a_band_load_matches_fluegges_closed_form() {
    // Pipe L = 5R, band load of 20 mm in the middle; w along the middle half. The FE
    // is converged (docs/elasticity.md); what is left is Sanders against Flügge, terms
    // of relative order h/R or (h/R)²: at h = 3.16 mm the worst misses are 1.6e-3
    // (n = 0), 2.3e-3 (2), 5.2e-4 (8), 1.8e-4 (32); at h/10 they fall to 1.1e-4,
    // 2.9e-5, 1.5e-4 and 2.6e-5.
    let length = 0.4;
    let band = (0.19, 0.21);
    let xs: Vec<f64> = (0..=20).map(|i| 0.1 + 0.01 * i as f64).collect();
    for (h, tol) in [(H, 3e-3), (H / 10.0, 3e-4)] {
        for (n, elements) in [(0, 80), (2, 160), (8, 160), (32, 320)] {
            let mer = pipe_of(h, length, elements);
            let holds = diaphragm_holds(&mer, n);
            let d = RevolutionHarmonic::new(n, mer, &holds)
                .unwrap()
                .solve(
                    &AxialLoad::Uniform {
                        from: band.0,
                        to: band.1,
                        intensity: 1.0,
                    },
                    Channel::Normal,
                )
                .unwrap();
            let exact = flugge_navier(n, h, length, band, &xs);
            let peak = exact.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let worst = xs
                .iter()
                .zip(&exact)
                .map(|(&x, e)| (d.at(x).w - e).abs())
                .fold(0.0, f64::max);
            assert!(
                worst < tol * peak,
                "h = {h}, n = {n}: worst |Δw| {worst:.3e} of peak {peak:.3e}"
            );
        }
    }
}

#[test]
fn a_free_pipe_loaded_along_its_length_is_the_ring() {
    // A slice of an infinite pipe: its ends are planes of symmetry (u = 0, χ = 0),
    // so the uniform load leaves it in the plane ring state.
    let length = 0.1;
    let mer = pipe(length, 10);
    let last = mer.nodes().len() - 1;
    let holds: Vec<(usize, Dof)> = [0, last]
        .into_iter()
        .flat_map(|i| [(i, Dof::Axial), (i, Dof::Rotation)])
        .collect();
    let load = AxialLoad::Uniform {
        from: 0.0,
        to: length,
        intensity: 1.0,
    };
    let db = E * H.powi(3) / (12.0 * (1.0 - NU * NU));
    for n in [0usize, 2, 3, 8] {
        let d = RevolutionHarmonic::new(n, Arc::clone(&mer), &holds)
            .unwrap()
            .solve(&load, Channel::Normal)
            .unwrap();
        let ring = if n == 0 {
            // Plane strain: the slice cannot stretch axially.
            R * R * (1.0 - NU * NU) / (E * H)
        } else {
            R.powi(4) / (db * ((n * n) as f64 - 1.0).powi(2))
        };
        for z in [0.0, 0.04, length] {
            let w = d.at(z).w;
            // Sanders' ring keeps a hoop stretch of relative size h²/(12R²).
            assert!(
                (w / ring - 1.0).abs() < 1e-3,
                "n = {n}, z = {z}: {w} vs {ring}"
            );
        }
    }
}

#[test]
fn a_long_shell_at_n_2_is_semi_momentless() {
    use crate::flexspline::harmonic::{ShellEnds, ShellGeometry, ShellHarmonic, ShellSegment};
    // A free pipe 3 m long under a broad hat load (1 m either side of the middle,
    // against the n = 2 decay length 1/β ≈ 0.4 m): away from the free ends the n = 2
    // response is the semi-momentless beam on an elastic foundation (with A = E h).
    // Under a narrow band the full shell adds a local bending response there that the
    // semi-momentless theory does not have (3 % at the centre of a 20 mm band).
    let length = 3.0;
    let load = AxialLoad::Hat {
        left: 0.5,
        peak: 1.5,
        right: 2.5,
        intensity: 1.0,
    };
    let full = RevolutionHarmonic::new(2, pipe(length, 100), &[])
        .unwrap()
        .solve(&load, Channel::Normal)
        .unwrap();
    let sm = ShellHarmonic::new(
        2,
        &ShellGeometry {
            radius: R,
            segments: vec![ShellSegment {
                length,
                membrane_stiffness: E * H,
                bending_stiffness: E * H.powi(3) / (12.0 * (1.0 - NU * NU)),
                elements: 100,
            }],
            ends: ShellEnds::Pipe,
        },
    )
    .unwrap()
    .solve(&load)
    .unwrap();
    for z in [1.0, 1.25, 1.5] {
        let (a, b) = (full.at(z).w, sm.beam().value(z).unwrap());
        assert!((a / b - 1.0).abs() < 0.01, "z = {z}: {a} vs {b}");
    }
}

/// A cup: rim, wall and an annular plate clamped at a hub.
fn cup() -> Arc<Meridian> {
    Arc::new(
        Meridian::new(
            (R, 0.0),
            &[
                Segment {
                    to: (R, 0.03),
                    section: Section::isotropic(E, NU, H, 2e8),
                    elements: 12,
                },
                Segment {
                    to: (R, 0.058),
                    section: Section::isotropic(E, NU, 1.6e-3, 0.0),
                    elements: 10,
                },
                Segment {
                    to: (0.025, 0.058),
                    section: Section::isotropic(E, NU, 3.0e-3, 0.0),
                    elements: 10,
                },
            ],
        )
        .unwrap(),
    )
}

fn clamped_hub(mer: &Meridian) -> Vec<(usize, Dof)> {
    let last = mer.nodes().len() - 1;
    [Dof::Radial, Dof::Axial, Dof::Circumferential, Dof::Rotation]
        .into_iter()
        .map(|d| (last, d))
        .collect()
}

#[test]
fn the_influence_operator_is_symmetric_maxwell_betti() {
    let mer = cup();
    for n in [0usize, 1, 2, 5, 20] {
        let h = RevolutionHarmonic::new(n, Arc::clone(&mer), &clamped_hub(&mer)).unwrap();
        let at = |z: f64, ch: Channel| h.solve(&AxialLoad::unit_point(z), ch).unwrap();
        let (za, zb) = (0.004, 0.041);
        let (na, nb) = (at(za, Channel::Normal), at(zb, Channel::Normal));
        let scale = na.at(za).w.abs();
        assert!(
            (na.at(zb).w - nb.at(za).w).abs() < 1e-9 * scale,
            "n = {n}: w–w"
        );
        if n > 0 {
            let ta = at(za, Channel::Circumferential);
            assert!(
                (nb.at(za).v - ta.at(zb).w).abs() < 1e-9 * scale,
                "n = {n}: v–w"
            );
        }
    }
}

#[test]
fn strain_energy_is_half_the_work_of_the_loads() {
    let mer = cup();
    for n in [0usize, 1, 2, 7, 40] {
        let h = RevolutionHarmonic::new(n, Arc::clone(&mer), &clamped_hub(&mer)).unwrap();
        let load = AxialLoad::Hat {
            left: 0.0,
            peak: 0.004,
            right: 0.009,
            intensity: 1e5,
        };
        let channels: &[Channel] = if n == 0 {
            &[Channel::Normal]
        } else {
            &[Channel::Normal, Channel::Circumferential]
        };
        for &ch in channels {
            let f = h.load_vector(&load, ch).unwrap();
            let d = h.solve_vector(&f);
            let (u, w) = (d.strain_energy(), 0.5 * d.work(&f));
            // The energy of a nearly inextensional harmonic is a small difference of
            // membrane terms; measured to 2.4e-10 (n = 2).
            assert!((u / w - 1.0).abs() < 1e-8, "n = {n} {ch:?}: {u} vs {w}");
        }
    }
}

#[test]
fn an_unsupported_harmonic_is_an_error() {
    // n = 1 of a free pipe can translate.
    assert!(RevolutionHarmonic::new(1, pipe(0.1, 4), &[]).is_err());
}
