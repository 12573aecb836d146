//! Tests of the loaded solve: the flank and node screens, the threads, far nodes
//! waiting outside, the contact compliance, warm starts, load steps and the half turn.

use super::*;

/// The flank screen only skips searches whose answer it knows: with and without it
/// a cold solve, a warm step to the next angle and a load step there (800 → 1000 N·m,
/// which starts from the step's screen) give the same states, bit for bit (paper-1 at
/// X_b = 4.34, reduced harmonics; and a quarter of the interference, where more flanks
/// come and go between rounds, and where a carried screen that cleared the candidate
/// scan's 20 µm by g₀ − 2δ as the overlap scan does missed two flanks).
#[test]
fn the_flank_screen_changes_nothing() {
    for shift in ["gears.shift_circular=4.34", "gears.shift_circular=4.2"] {
        let mut model = paper_1_with(&[shift, "numerics.harmonics=64"]);
        let run = |model: &LoadedModel| {
            let [a, b] = cold_then_step(model);
            let c = model.solve(b.psi, 1000.0, Some(&b)).unwrap();
            [a, b, c].map(|s| {
                (
                    s.nodes,
                    s.node_forces,
                    s.ball_loads,
                    s.windup,
                    s.stats.rounds,
                )
            })
        };
        let screened = run(&model);
        model.set_options(SolveOptions {
            screen_flanks: false,
            ..model.options()
        });
        assert_eq!(screened, run(&model), "{shift}");
    }
}

/// The flank screen's drift bound is above how far every tooth (at every face node)
/// moved, over two changes of the field and a turn of the teeth alone: paper-1 at
/// X_b = 4.34 at 400, 800 and 1200 N·m at one generator angle (fields far more apart
/// than two rounds of a solve), then the last field with the rim wound up by another
/// 3 mrad, with the bound within 40 times the largest movement (it is to skip the
/// flanks far from contact, not to be tight).
#[test]
fn the_flank_screens_drift_bounds_the_teeths_movement() {
    use super::screen::{mark, moved, FlankScreen};
    let model = paper_1_with(&[
        "gears.shift_circular=4.34",
        "numerics.harmonics=32",
        "numerics.bore_hats=32",
    ]);
    let psi = 0.3f64.to_radians();
    let mut states = Vec::new();
    for torque in [400.0, 800.0, 1200.0] {
        let s = model.solve(psi, torque, states.last()).unwrap();
        states.push(s);
    }
    let fields: Vec<(Cached, f64)> = states
        .iter()
        .map(|s| {
            let (f, rim) = model.state_field(s).unwrap();
            (Cached::new(f), rim)
        })
        .collect();
    let mut screen = FlankScreen::new(
        &model.geometry,
        &model.face_nodes,
        model.options().contact_smoothing,
    );
    let z = model.geometry.flexspline.z as usize;
    let nz = model.face_nodes.len();
    let slot = |k: usize, f: usize, m: usize| (k * 2 + f) * nz + m;
    let (first, rim) = &fields[0];
    let setup = model.setup(psi, *rim);
    screen.follow(first, &setup);
    let mut marks = Vec::new();
    for k in 0..z {
        for f in 0..2 {
            for (m, &at) in model.face_nodes.iter().enumerate() {
                let pose = setup.pose(k, at, first).0;
                screen.record(slot(k, f, m), &pose, 1.0, f64::NEG_INFINITY);
                marks.push((slot(k, f, m), mark(&pose)));
            }
        }
    }
    let (mut worst_ratio, mut most) = (f64::INFINITY, 0.0f64);
    let mut loosest = 0.0f64;
    let (last, last_rim) = &fields[2];
    let turned = [
        (&fields[1].0, fields[1].1),
        (last, *last_rim),
        (last, last_rim + 3e-3),
    ];
    for (field, rim) in turned {
        let setup = model.setup(psi, rim);
        screen.follow(field, &setup);
        for &(sl, ref from) in &marks {
            let (k, m) = (sl / (2 * nz), sl % nz);
            let pose = setup.pose(k, model.face_nodes[m], field).0;
            let actual = moved(&pose, from, super::screen::reach(&model.geometry));
            let (_, bound) = screen.movement_bound(sl, pose.center_angle).unwrap();
            worst_ratio = worst_ratio.min(bound / actual);
            most = most.max(actual);
            loosest = loosest.max(bound);
        }
    }
    assert!(
        worst_ratio >= 1.0,
        "bound below the movement by {worst_ratio}"
    );
    assert!(most > 1e-6, "the teeth moved by {most} m only");
    assert!(loosest < 40.0 * most, "bound {loosest} m against {most} m");
}

/// Paper drive 1's loaded model with `sets`.
fn paper_1_with(sets: &[&str]) -> LoadedModel {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let d = crate::presets::find("paper-1")
        .unwrap()
        .load(&sets)
        .unwrap()
        .drive;
    LoadedModel::new(&d).unwrap()
}

/// A cold solve at ψ = 0.3° and a warm step to 0.9°, at 800 N·m.
fn cold_then_step(model: &LoadedModel) -> [LoadedState; 2] {
    let a = model.solve(0.3f64.to_radians(), 800.0, None).unwrap();
    let b = model.solve(0.9f64.to_radians(), 800.0, Some(&a)).unwrap();
    [a, b]
}

/// The node screen spares only checks whose answer it knows (the node is still clear
/// by more than FAR_GAP), and the linear gap that stands in for a spared one is read
/// only to keep the node open: with and without the screen a cold solve and a warm
/// step give the same node sets and rounds, forces within a tenth of what the
/// linearisation tolerance resolves (1 nm of gap at the softest node, 0.03 N; the
/// largest difference is 1.1·10⁻³ N, 1.1·10⁻⁶ of the largest force), and windup and
/// cam torque within 10⁻⁶ (paper-1 at the printed X_b, the wedge, and at 4.34; reduced
/// resolution), and the screen did spare checks. Not bit for bit: the complementarity
/// solve's tolerance scales with the largest gap of any node, a spared one's too.
#[test]
fn the_node_screen_keeps_the_states() {
    for shift in ["gears.shift_circular=3.95", "gears.shift_circular=4.34"] {
        let mut model = paper_1_with(&[shift, "numerics.harmonics=32", "numerics.bore_hats=32"]);
        let screened = cold_then_step(&model);
        model.set_options(SolveOptions {
            screen_nodes: false,
            ..model.options()
        });
        let searched = cold_then_step(&model);
        // A tenth of the force that the linearisation tolerance resolves at the softest
        // node (LINEAR_TOL of gap: 0.03 N here).
        let resolved = 0.1 * resolved_force(&model);
        let spared: usize = screened.iter().map(|s| s.stats.screened_checks).sum();
        assert!(spared > 100, "{shift}: only {spared} checks spared");
        assert!(searched.iter().all(|s| s.stats.screened_checks == 0));
        for (s, t) in screened.iter().zip(&searched) {
            assert_eq!(s.nodes, t.nodes, "{shift}");
            assert_eq!(s.stats.rounds, t.stats.rounds, "{shift}");
            assert_same_state(s, t, resolved, 1e-6, shift);
        }
    }
}

/// A round's per-node work runs on the pool and its results are taken in order, and
/// the field's memos hold values that depend on their keys alone: a cold solve and a
/// warm step give the same bits on one thread and on three (paper-1 at X_b = 4.34 and
/// at the printed interference, reduced resolution).
#[test]
fn a_solve_is_the_same_bits_on_one_thread_and_on_three() {
    for shift in ["gears.shift_circular=4.34", "gears.shift_circular=3.95"] {
        let model = paper_1_with(&[shift, "numerics.harmonics=32", "numerics.bore_hats=32"]);
        let on = |threads: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| cold_then_step(&model))
        };
        let (one, three) = (on(1), on(3));
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        for (s, t) in one.iter().zip(&three) {
            assert_eq!(s.nodes, t.nodes, "{shift}");
            assert_eq!(s.stats.rounds, t.stats.rounds, "{shift}");
            assert_eq!(bits(&s.node_forces), bits(&t.node_forces), "{shift}");
            assert_eq!(bits(&s.ball_loads), bits(&t.ball_loads), "{shift}");
            assert_eq!(bits(&s.hat_forces), bits(&t.hat_forces), "{shift}");
            let scalars =
                |x: &LoadedState| [x.windup, x.driving_torque, x.energy].map(f64::to_bits);
            assert_eq!(scalars(s), scalars(t), "{shift}");
        }
    }
}

/// The force that the linearisation tolerance resolves at the softest node: LINEAR_TOL
/// of gap at its stiffness, N.
fn resolved_force(model: &LoadedModel) -> f64 {
    let softest = model
        .face_weights
        .iter()
        .fold(f64::INFINITY, |m, w| m.min(*w));
    LINEAR_TOL * model.layer * softest
}

/// Asserts that two solves of one problem reached the same state: every tooth node's
/// force (matched by node; one missing from a list carries nothing) and every ball
/// load within `force` N, windup and cam torque within `relative`.
fn assert_same_state(s: &LoadedState, t: &LoadedState, force: f64, relative: f64, case: &str) {
    let at = |st: &LoadedState, node: &ToothNode| {
        st.nodes
            .iter()
            .position(|n| n == node)
            .map_or(0.0, |i| st.node_forces[i])
    };
    for node in s.nodes.iter().chain(&t.nodes) {
        let (f, g) = (at(s, node), at(t, node));
        assert!((f - g).abs() <= force, "{case}, {node:?}: {f} against {g}");
    }
    for (f, g) in s.ball_loads.iter().zip(&t.ball_loads) {
        assert!((f - g).abs() <= force, "{case}: ball {f} against {g}");
    }
    let windup = (s.windup, t.windup);
    assert!(
        (windup.0 - windup.1).abs() <= relative * windup.1.abs(),
        "{case}: windup {windup:?}"
    );
    let torque = (s.driving_torque, t.driving_torque);
    assert!(
        (torque.0 - torque.1).abs() <= relative * torque.1.abs(),
        "{case}: M_d {torque:?}"
    );
}

/// An unloaded node farther off than WAIT_GAP waits outside the contact problem once
/// teeth carry the torque, and joins when the exact check finds it closer: with and
/// without the waiting, a cold solve and a warm step reach the same states to the
/// solve's own tolerances, and nodes did wait (paper-1 at the printed X_b, the wedge,
/// and at 4.34; reduced resolution). The rounds solve other problems, so they may take
/// other paths, and the bounds are the tolerances', not the complementarity solve's:
/// every node's force within what 1 nm of gap is at the softest node (0.03 N; the
/// largest difference is 1.7·10⁻³ N), and windup and cam torque within 2·10⁻⁵, the
/// change the default direction limit itself makes at a position against a limit
/// three times finer (docs/performance.md; here 7.9·10⁻⁷ and 9.7·10⁻⁷). The node
/// lists may differ by unloaded nodes that joined on the way.
#[test]
fn far_nodes_waiting_outside_keep_the_states() {
    for shift in ["gears.shift_circular=3.95", "gears.shift_circular=4.34"] {
        let mut model = paper_1_with(&[shift, "numerics.harmonics=32", "numerics.bore_hats=32"]);
        let waiting = cold_then_step(&model);
        model.set_options(SolveOptions {
            far_nodes_wait: false,
            ..model.options()
        });
        let inside = cold_then_step(&model);
        let resolved = resolved_force(&model);
        let waited: usize = waiting.iter().map(|s| s.stats.waited).sum();
        assert!(waited > 100, "{shift}: only {waited} node-rounds waited");
        assert!(inside.iter().all(|s| s.stats.waited == 0));
        for (s, t) in waiting.iter().zip(&inside) {
            assert_same_state(s, t, resolved, 2e-5, shift);
        }
    }
}

/// A cold start with every tooth farther off than WAIT_GAP at no load (paper-1 at the
/// interference figures 5, 7 and 8 hold, w_0/m = 1.0, the smoke run's resolution):
/// no node may wait in the first round, or no tooth takes the torque and the windup is
/// undetermined (a singular system, which `reproduce --quick` met when every far node
/// waited). It solves, to the state the solve reaches with no node waiting (the
/// bounds of `far_nodes_waiting_outside_keep_the_states`).
#[test]
fn a_cold_start_with_every_tooth_clear_solves() {
    let mut model = paper_1_with(&[
        "gears.shift_circular=4.4814",
        "cam.deformation_ratio=1.0",
        "numerics.harmonics=32",
        "numerics.bore_hats=32",
        "numerics.face_hats=4",
    ]);
    let waiting = model.solve(0.0, 800.0, None).unwrap();
    model.set_options(SolveOptions {
        far_nodes_wait: false,
        ..model.options()
    });
    let inside = model.solve(0.0, 800.0, None).unwrap();
    assert_same_state(&waiting, &inside, resolved_force(&model), 2e-5, "clear");
}

/// Paper drive 1's loaded model at reduced resolution (32 harmonics, 32 bore hats).
pub(crate) fn reduced_paper_1() -> LoadedModel {
    paper_1_with(&["numerics.harmonics=32", "numerics.bore_hats=32"])
}

/// A model at reduced resolution (both load channels) and five tooth nodes on the
/// same and on different face hats, with made-up force directions. The first four
/// teeth sit on the lattice of one pose (their angles a whole number of pitches apart,
/// as in a solve); the fifth keeps an angle 1 mrad off it (a gradient kept from
/// another pose).
fn compliance_fixture() -> (LoadedModel, Vec<ToothNode>, Vec<Linear>) {
    let model = reduced_paper_1();
    assert_eq!(
        model.channels, 2,
        "the shell of revolution has both channels"
    );
    let nz = model.face_nodes.len();
    let pitch = model.geometry.flexspline.angular_pitch();
    let nodes: Vec<ToothNode> = [(3, 0), (3, nz - 1), (40, 2), (77, 2), (120, nz / 2)]
        .iter()
        .enumerate()
        .map(|(i, &(tooth, hat))| ToothNode {
            tooth,
            flank: Flank::BOTH[i % 2],
            hat,
        })
        .collect();
    let lin: Vec<Linear> = nodes
        .iter()
        .enumerate()
        .map(|(i, n)| {
            Linear::fresh(
                0.0,
                [0.9 - 0.1 * i as f64, 0.3 + 0.05 * i as f64, 1e-3 * i as f64],
                0.07 + 0.01 * i as f64,
                wrap(0.0123 + n.tooth as f64 * pitch + if i == 4 { 1e-3 } else { 0.0 }),
            )
        })
        .collect();
    (model, nodes, lin)
}

/// The node–node compliance from the lattice's influence table is the pairwise sum
/// C_ab = Σ_k κ_k Σ_{c,c'} (q^c_a,k · q^c'_b,k) G_k[c,c'](m_a, m_b) + c_θ ∂_θg_a ∂_θg_b
/// at the nodes' own angles, on both load channels, for nodes on the same and on
/// different face hats, for teeth on either side of each other (d and z − d pitches
/// apart) and for a node off the lattice; and it is symmetric.
#[test]
fn node_node_compliance_is_the_pairwise_sum() {
    let (model, nodes, lin) = compliance_fixture();
    let r = model.geometry.mid_radius;
    let nz = model.face_nodes.len();
    let ch = model.channels;
    let q = model.node_harmonic_loads(&lin);
    let mut c = faer::Mat::<f64>::zeros(nodes.len(), nodes.len());
    model.node_node_compliance(&mut c, 0, &nodes, &lin, &q);
    for a in 0..nodes.len() {
        for b in 0..nodes.len() {
            let (ma, mb) = (nodes[a].hat, nodes[b].hat);
            let mut sum = model.torsion * lin[a].windup * lin[b].windup;
            for (k, (qa, qb)) in q[a].iter().zip(&q[b]).enumerate() {
                let g = &model.face_influence[k];
                for ca in 0..ch {
                    for cb in 0..ch {
                        let (x, y) = (qa[ca], qb[cb]);
                        sum +=
                            (x.0 * y.0 + x.1 * y.1) * g[ca * ch + cb][ma * nz + mb] * kappa(k, r);
                    }
                }
            }
            let err = (c[(a, b)] - sum).abs();
            assert!(
                err <= 1e-12 * sum.abs().max(c[(0, 0)].abs()),
                "({a}, {b}): {} vs {sum}",
                c[(a, b)]
            );
            assert_eq!(c[(a, b)], c[(b, a)], "({a}, {b}) against its mirror");
        }
    }
}

/// The matrix-product assembly of the tooth–bore block of the contact compliance is
/// the harmonic sum C_ah = Σ_n κ_n Σ_c B_n[c](l, m_a) (q^c_{a,n} · (cos, sin)_{k,n})
/// for bore node h = k · rows + l, on both sides of the diagonal; the balls' and
/// hats' block is the generator's; and a reused storage gives the same matrix.
#[test]
fn tooth_bore_compliance_is_the_harmonic_sum() {
    let (model, nodes, lin) = compliance_fixture();
    let g = &model.generator;
    let (nb, nh, rows) = (g.balls, g.hat_nodes(), g.rows);
    let base = g
        .problem_with_hats(model.cam_amplitude, 0.0, 0.0)
        .compliance;
    let trig = model.hat_trig_at(0.0);
    let mut pad = CompliancePad::default();
    let c = model.contact_compliance(&base, &nodes, &lin, &trig, None, &mut pad);
    let q = model.node_harmonic_loads(&lin);
    let scale = c[(nb + nh, nb + nh)].abs();
    for (a, node) in nodes.iter().enumerate() {
        for h in 0..nh {
            let (k, l) = (h / rows, h % rows);
            let mut sum = 0.0;
            for (n, qn) in q[a].iter().enumerate() {
                for (cc, qc) in qn[..model.channels].iter().enumerate() {
                    let w = model.band_weights(node.hat, l)[n * model.channels + cc];
                    sum += w * (qc.0 * trig[k][n].0 + qc.1 * trig[k][n].1);
                }
            }
            for v in [c[(nb + nh + a, nb + h)], c[(nb + h, nb + nh + a)]] {
                assert!(
                    (v - sum).abs() <= 1e-12 * scale,
                    "node {a}, bore node {h}: {v} vs {sum}"
                );
            }
        }
    }
    for i in 0..nb + nh {
        for j in 0..nb + nh {
            assert_eq!(c[(i, j)], base[(i, j)]);
        }
    }
    let filled = faer::Mat::<f64>::from_fn(c.nrows(), c.ncols(), |_, _| f64::NAN);
    // A used pad and a reused storage filled with NaN give the same matrix.
    let again = model.contact_compliance(&base, &nodes, &lin, &trig, Some(filled), &mut pad);
    for i in 0..c.nrows() {
        for j in 0..c.ncols() {
            assert!(
                again[(i, j)] == c[(i, j)],
                "({i}, {j}) of a reused storage: {} vs {}",
                again[(i, j)],
                c[(i, j)]
            );
        }
    }
}

/// A warm start takes the node set a cold start would, plus the start's loaded nodes:
/// along a chain of positions 5° apart the set does not grow (it did, from 612 to 995
/// nodes on paper-2 at the study resolution, when every inherited node stayed). Paper-1
/// at the printed X_b (the wedge), reduced resolution: after three warm steps the chain
/// holds no more nodes than a cold start there and the start's loaded nodes together,
/// but for 2 % that may join in the rounds (864 against 866; with every inherited node
/// kept, 1178).
#[test]
fn warm_starts_do_not_accumulate_nodes() {
    let model = paper_1_with(&["numerics.harmonics=32", "numerics.bore_hats=32"]);
    let at = |deg: f64| deg.to_radians();
    let mut state = model.solve(at(0.3), 800.0, None).unwrap();
    let mut before = state.clone();
    for deg in [5.3, 10.3, 15.3] {
        before = state;
        state = model.solve(at(deg), 800.0, Some(&before)).unwrap();
    }
    let cold = model.solve(at(15.3), 800.0, None).unwrap();
    // The cold start's nodes and the start's loaded ones: what the warm set may hold,
    // but for flanks that join in either solve's rounds (a few).
    let union = before
        .nodes
        .iter()
        .zip(&before.node_forces)
        .filter(|(n, &f)| f > 0.0 && !cold.nodes.contains(n))
        .count()
        + cold.nodes.len();
    assert!(
        state.nodes.len() <= union + union / 50,
        "{} nodes warm against {union} of the cold start and the start's loaded ones",
        state.nodes.len()
    );
}

/// Each round's complementarity solve starts from the last round's solution, the
/// flanks that joined after its check entering unloaded, and a warm start's first
/// round from the start's solution, the fresh candidates likewise: a load step of
/// paper-1 at X_b = 4.34 from 720 to 800 N·m takes at most three active-set
/// iterations a round (two in its one round). When a round with joining flanks
/// restarted from the active set of g₀ < 0, the same step took 13.
#[test]
fn a_load_step_keeps_the_active_set_across_rounds() {
    let model = paper_1_with(&["gears.shift_circular=4.34"]);
    let before = model.solve(0.0, 720.0, None).unwrap();
    let step = model.solve(0.0, 800.0, Some(&before)).unwrap();
    assert!(
        step.stats.contact_set_iterations <= 3 * step.stats.rounds,
        "{} active-set iterations in {} rounds",
        step.stats.contact_set_iterations,
        step.stats.rounds
    );
}

/// What the flank screen needs of the contact gap: a tooth moved by δ changes it by at
/// most 2δ, or the gap is the out-of-mesh shortcut, the tip corner's radial clearance
/// of at least ten rounding widths (`contact_gap_search`). So a flank recorded at g₀
/// and moved by δ has a gap of at least min(g₀ − 2δ, 10 widths): the screen is sound
/// for limits up to ten widths (the overlap scan after each check), not above (a
/// carried screen's 20 µm candidate scan, tried in the sixth stop, missed flanks).
/// Tooth 31's opposite flank (paper-1 at X_b = 4.2, ψ = 0.9°, 800 N·m, face hat 6)
/// sits on the switch: 11.9 µm radially clear, and 0.98 mm by the flank search 3 µm
/// further out.
#[test]
fn the_contact_gap_moves_with_the_tooth_or_is_the_radial_clearance() {
    use crate::mesh::gap::CONTACT_SMOOTHING;
    let model = paper_1_with(&["gears.shift_circular=4.2", "numerics.harmonics=64"]);
    let [_, b] = cold_then_step(&model);
    let field = model.deformation(&b).unwrap();
    let setup = model.setup(b.psi, b.rim_windup);
    let (center, from_major) = setup.tooth_angles(31);
    let d0 = field.at(from_major, model.face_nodes[6]);
    let gap = |dw: f64| {
        let d = crate::mesh::field::MidSurface { w: d0.w + dw, ..d0 };
        let pose = ToothPose::new(center, model.geometry.mid_radius, &d);
        model.screened_gap(&setup, &pose, Flank::Opposite).0
    };
    let floor = 10.0 * CONTACT_SMOOTHING;
    let (mut jumps, step) = (0, 1e-6);
    for k in -6..6 {
        let (g0, g1) = (gap(k as f64 * step), gap((k + 1) as f64 * step));
        if (g1 - g0).abs() > 2.0 * step + 1e-12 {
            jumps += 1;
            assert!(
                g0.min(g1) >= floor - 1e-12,
                "at {k} µm the gap went from {g0:e} to {g1:e} m, below {floor:e} m"
            );
        }
    }
    assert_eq!(jumps, 1, "the pose is on the switch");
}

/// The half turn ([`crate::analysis::half_turn`]): paper-1 (156 and 158 teeth, 24
/// balls, 32 bore hats) is carried onto itself by a turn of π, and every round of a
/// cold solve and a warm step is solved on half its nodes, with tooth k + 78's gaps
/// taken from tooth k's and the field's odd harmonics left out. The full solve is
/// symmetric only to its rounding (the partner teeth's flank searches end on minima
/// 10⁻¹³ m apart, which the gradients' differences enlarge), so the two solves meet
/// problems that differ at that level, and their states agree to the solve's own
/// tolerances, as the screens' tests bound them: the same node sets and rounds, every
/// force within a tenth of what 1 nm of gap is at the softest node (3·10⁻³ N; the
/// largest difference is 1.1·10⁻³ N, 10⁻⁶ of the largest force), windup and cam
/// torque within 10⁻⁶ (here 2.9·10⁻⁷ at most); paper-1 at the printed X_b, the wedge,
/// and at 4.34, reduced resolution.
#[test]
fn the_half_turn_keeps_the_states() {
    for shift in ["gears.shift_circular=3.95", "gears.shift_circular=4.34"] {
        let mut model = paper_1_with(&[shift, "numerics.harmonics=32", "numerics.bore_hats=32"]);
        let halved = cold_then_step(&model);
        model.generator.half_turn = false;
        let full = cold_then_step(&model);
        for (h, f) in halved.iter().zip(&full) {
            assert_eq!(
                h.stats.halved_rounds, h.stats.rounds,
                "{shift}: every round halved"
            );
            assert_eq!(f.stats.halved_rounds, 0, "{shift}: none halved when off");
            assert_eq!(h.stats.rounds, f.stats.rounds, "{shift}");
            let sorted = |st: &LoadedState| {
                let mut nodes = st.nodes.clone();
                nodes.sort_by_key(|n| (n.tooth, n.flank != Flank::BOTH[0], n.hat));
                nodes
            };
            assert_eq!(sorted(h), sorted(f), "{shift}");
            assert_same_state(h, f, 0.1 * resolved_force(&model), 1e-6, shift);
        }
    }
}

/// A drive that the half turn does not carry onto itself is solved in full, every
/// round: with 23 balls (no partners), and with a cam of period 2π (a third harmonic
/// of 2 % beside the second: the partners exist, but the ball gaps differ, and the
/// numbers' check refuses the half).
#[test]
fn a_drive_without_the_half_turn_is_solved_in_full() {
    for odd in [
        "bearing.ball_count=23",
        "cam.fourier=[{n = 2, cos = 1.0, sin = 0.0}, {n = 3, cos = 0.02, sin = 0.0}]",
    ] {
        let mut sets = vec![
            "gears.shift_circular=4.34",
            "numerics.harmonics=32",
            "numerics.bore_hats=32",
            odd,
        ];
        if odd.starts_with("cam") {
            sets.push("cam.shape=fourier");
        }
        let model = paper_1_with(&sets);
        // Modelled on every harmonic: for 23 balls by the counts, for the cam because
        // its sizing could not be halved on the even harmonics.
        assert_eq!(model.parity(), Parity::All, "{odd}");
        let st = model.solve(0.0, 800.0, None).unwrap();
        assert_eq!(st.stats.halved_rounds, 0, "{odd}");
        assert!(st.node_forces.iter().any(|&f| f > 0.0), "{odd}");
    }
}

/// The model of the even harmonics ([`Parity::Even`], paper-1's counts) against the
/// one of every harmonic, built on its own: the cam sizing agrees to rounding
/// (10⁻¹²), and a cold solve and a warm step reach the same node sets in as many
/// rounds, their states within the solve's tolerances (as in
/// `the_half_turn_keeps_the_states`), at the wedge and at 4.34.
#[test]
fn the_even_harmonics_answer_as_all_of_them() {
    for shift in ["gears.shift_circular=3.95", "gears.shift_circular=4.34"] {
        let even = paper_1_with(&[shift, "numerics.harmonics=32", "numerics.bore_hats=32"]);
        assert_eq!(even.parity(), Parity::Even, "{shift}");
        let all = LoadedModel::with_parity(&even.drive, even.geometry, Parity::All)
            .unwrap()
            .unwrap();
        assert_eq!(all.parity(), Parity::All);
        let rel = (even.cam_amplitude - all.cam_amplitude).abs() / all.cam_amplitude;
        assert!(rel < 1e-12, "{shift}: cam amplitude {rel:e} apart");
        for (e, a) in cold_then_step(&even).iter().zip(&cold_then_step(&all)) {
            assert_eq!(e.stats.halved_rounds, e.stats.rounds, "{shift}");
            assert_eq!(e.stats.rounds, a.stats.rounds, "{shift}");
            let mut nodes = [e.nodes.clone(), a.nodes.clone()];
            for n in &mut nodes {
                n.sort_by_key(|n| (n.tooth, n.flank != Flank::BOTH[0], n.hat));
            }
            assert_eq!(nodes[0], nodes[1], "{shift}");
            assert_same_state(e, a, 0.1 * resolved_force(&even), 1e-6, shift);
        }
    }
}

/// A state without the half turn is answered by the model of every harmonic: the
/// even model's field of a state with one tooth force changed is, bit for bit, that
/// of its twin ([`LoadedModel::full`]), which differs from the even harmonics' answer
/// for the same loads; and a solve from that state matches the twin's.
#[test]
fn a_state_without_the_half_turn_goes_to_every_harmonic() {
    let model = paper_1_with(&[
        "gears.shift_circular=4.34",
        "numerics.harmonics=32",
        "numerics.bore_hats=32",
    ]);
    let st = model.solve(0.0, 800.0, None).unwrap();
    let mut broken = st.clone();
    let i = broken
        .node_forces
        .iter()
        .position(|&f| f > 0.0)
        .expect("a loaded tooth node");
    broken.node_forces[i] *= 1.5;
    let twin = model.full().unwrap();
    assert_eq!(twin.parity(), Parity::All);
    let (f, t) = (
        model.deformation(&broken).unwrap(),
        twin.deformation(&broken).unwrap(),
    );
    let z = model.face_nodes[3];
    let mut odd = 0.0f64;
    for k in 0..36 {
        let phi = k as f64 * 10f64.to_radians();
        let (a, b) = (f.at(phi, z), t.at(phi, z));
        assert_eq!(
            (a.w.to_bits(), a.v.to_bits()),
            (b.w.to_bits(), b.v.to_bits())
        );
        // The odd harmonics' share: half the difference across the half turn.
        odd = odd.max((b.w - t.at(phi + PI, z).w).abs() / 2.0);
    }
    assert!(odd > 1e-9, "the broken state has odd harmonics ({odd} m)");
    let (from_even, from_twin) = (
        model.solve(0.0, 900.0, Some(&broken)).unwrap(),
        twin.solve(0.0, 900.0, Some(&broken)).unwrap(),
    );
    assert_eq!(from_even.driving_torque, from_twin.driving_torque);
    assert_eq!(from_even.node_forces, from_twin.node_forces);
}

/// The half turn's reduced compliance built directly from the canonical nodes (a
/// model of the even harmonics, [`LoadedModel::reduced_compliance`]) is the full
/// matrix reduced, C_ab + C_a,P(b), to rounding (10⁻¹² of its largest entry): the
/// nodes of a solved state of paper-1 at X_b = 4.34, every ball, bore hat and tooth.
#[test]
fn the_reduced_compliance_is_the_full_one_reduced() {
    let model = paper_1_with(&[
        "gears.shift_circular=4.34",
        "numerics.harmonics=32",
        "numerics.bore_hats=32",
    ]);
    let st = model.solve(0.0, 800.0, None).unwrap();
    let g = &model.generator;
    let offset = st.hat_offset();
    let base = g.problem_with_hats(model.cam_amplitude, st.cage_angle, offset);
    let trig = model.hat_trig_at(offset);
    let partners = model.problem_partners(&st.nodes).expect("paired nodes");
    assert!(model.paired_linearisations(&partners, &st.warm.linear));
    let pad = &mut CompliancePad::default();
    let full = model.contact_compliance(
        &base.compliance,
        &st.nodes,
        &st.warm.linear,
        &trig,
        None,
        pad,
    );
    let head = g.balls + g.hat_nodes();
    let teeth: Vec<usize> = (0..st.nodes.len())
        .filter(|&a| head + a < partners[head + a])
        .collect();
    let direct = model.reduced_compliance(
        &model.canonical_base(&base.compliance),
        &teeth.iter().map(|&a| st.nodes[a]).collect::<Vec<_>>(),
        &teeth.iter().map(|&a| st.warm.linear[a]).collect::<Vec<_>>(),
        &trig,
        None,
        pad,
    );
    let canonical: Vec<usize> = (0..partners.len()).filter(|&i| i < partners[i]).collect();
    assert_eq!(
        (direct.nrows(), direct.ncols()),
        (canonical.len(), canonical.len())
    );
    let scale = (0..full.ncols())
        .flat_map(|j| full.col_as_slice(j).to_vec())
        .fold(0.0f64, |m, x| m.max(x.abs()));
    for (a, &i) in canonical.iter().enumerate() {
        for (b, &j) in canonical.iter().enumerate() {
            let reduced = full[(i, j)] + full[(i, partners[j])];
            assert!(
                (direct[(a, b)] - reduced).abs() <= 1e-12 * scale,
                "({i}, {j}): {} against {reduced}",
                direct[(a, b)]
            );
        }
    }
}
