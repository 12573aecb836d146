//! The loaded drive (issue 4): virtual work, two-wave symmetry, equilibrium of the
//! flexspline and the outer ring, load monotonicity, solver agreement and the typed
//! non-convergence error.
//!
//! The circular spline's shift is raised to X_b = 4.34, where paper-1 has almost no
//! interference, so a solve takes a fraction of a second; with the preset's 0.21 mm of
//! interference some 800 flank nodes are in contact and a solve takes seconds — those
//! checks are `#[ignore]`d here and run with `--ignored` (docs/loaded.md).

use strainwave::analysis::loaded::{LoadedModel, LoadedState, SolveOptions};
use strainwave::analysis::summary::Summary;
use strainwave::drive::DriveSpec;
use strainwave::efficiency;
use strainwave::presets;
use strainwave::Error;

const REDUCED: [&str; 3] = [
    "numerics.harmonics=64",
    "numerics.bore_hats=64",
    "gears.shift_circular=4.34",
];

fn drive(extra: &[&str]) -> DriveSpec {
    let sets: Vec<String> = REDUCED.iter().chain(extra).map(|s| s.to_string()).collect();
    presets::find("paper-1").unwrap().load(&sets).unwrap().drive
}

fn solve(model: &LoadedModel, psi_deg: f64, torque: f64) -> LoadedState {
    model.solve(psi_deg.to_radians(), torque, None).unwrap()
}

/// paper-1 at the default resolution (X_b = 4.34).
fn default_resolution() -> DriveSpec {
    let sets = vec!["gears.shift_circular=4.34".to_string()];
    presets::find("paper-1").unwrap().load(&sets).unwrap().drive
}

/// Relative virtual-work error of the period-mean cam torque of `efficiency::evaluate`
/// (the drive's `numerics.branch_steps` rule), 800 N·m, at reduced resolution (32
/// harmonics, 32 bore hats, 4 face hats) and `positions` generator positions.
fn virtual_work_error(preset: &str, extra: &[&str], positions: usize) -> f64 {
    let sets: Vec<String> = [
        "numerics.harmonics=32",
        "numerics.bore_hats=32",
        "numerics.face_hats=4",
    ]
    .iter()
    .chain(extra)
    .map(|s| s.to_string())
    .chain([format!("numerics.generator_positions={positions}")])
    .collect();
    let d = presets::find(preset).unwrap().load(&sets).unwrap().drive;
    let model = LoadedModel::new(&d).unwrap();
    let (e, _) = efficiency::evaluate(&model, 800.0, None, |_| {}).unwrap();
    e.driving_torque / e.virtual_work_torque - 1.0
}

/// Virtual work on the period means (issue "The wedge, decided (2 of 2)"): with the
/// least-potential rule (`numerics.branch_steps` = 4, the default) the mean M_d meets
/// M_c/|U| within 2 % on paper-1 (the tested drive's X_b = 4.306) and on paper-2 (X_b
/// raised to −0.295 for the same 0.020 mm of interference: fast solves), measured
/// +0.12 % and −0.27 % at 12 positions. The warm chain (0 steps) gave +0.75 % and
/// −0.27 % there, +3.02 % and −1.82 % at 6: it takes whichever branch its start leads
/// to (docs/loaded.md, "Virtual work over the period", with the refinement table).
#[test]
fn virtual_work_holds_on_average_over_the_generator_angle() {
    for (preset, shift) in [
        ("paper-1", effective_shift()),
        ("paper-2", "gears.shift_circular=-0.295".to_string()),
    ] {
        let err = virtual_work_error(preset, &[&shift], 12);
        assert!(err.abs() < 0.02, "{preset}: {err:+.4}");
    }
}

/// The override of the tested drive's effective X_b (4.306, a calibration).
fn effective_shift() -> String {
    format!(
        "gears.shift_circular={}",
        strainwave::study::figures::EFFECTIVE_SHIFT_CIRCULAR
    )
}

/// paper-1 at the tested drive's effective X_b = 4.306 (the calibration of
/// `study::figures::EFFECTIVE_SHIFT_CIRCULAR`), study resolution.
fn tested_drive() -> DriveSpec {
    let sets = [
        "numerics.harmonics=64".to_string(),
        "numerics.bore_hats=64".to_string(),
        "numerics.face_hats=6".to_string(),
        effective_shift(),
    ];
    presets::find("paper-1").unwrap().load(&sets).unwrap().drive
}

/// Why the period mean misses M_c/|U|: the contact snaps. On paper-1 at the tested
/// drive's effective X_b = 4.306 (800 N·m, study resolution) two equilibria coexist
/// for ψ in about 9.85 … 10.2° (docs/loaded.md, "Virtual work over the period"):
/// coming forward (the drive's sense of rotation) the solve holds the branch of high
/// M_d, coming back the branch of low M_d. Neither is lower in total potential
/// throughout: the forward branch is lower at 9.85°, the backward one at 10.15°, so
/// the forward path holds on past the point of equal potential and, at its fold,
/// drops onto the other branch and releases energy that no loss term books.
#[test]
fn the_contact_snaps_with_hysteresis_over_a_tooth_period() {
    let d = tested_drive();
    let model = LoadedModel::new(&d).unwrap();
    let path = |degs: &[f64]| -> Vec<LoadedState> {
        let mut prev: Option<LoadedState> = None;
        degs.iter()
            .map(|a| {
                let s = model.solve(a.to_radians(), 800.0, prev.as_ref()).unwrap();
                prev = Some(s.clone());
                s
            })
            .collect()
    };
    let fwd = path(&[9.8, 9.85, 10.0, 10.15, 10.3]);
    let bwd = path(&[10.2, 10.15, 10.0, 9.85]);
    let (f85, f15, b15, b85) = (&fwd[1], &fwd[3], &bwd[1], &bwd[3]);
    for (f, b) in [(f85, b85), (f15, b15)] {
        assert!(
            f.driving_torque - b.driving_torque > 1.0,
            "two branches at {:.2}°: forward {} backward {}",
            f.psi.to_degrees(),
            f.driving_torque,
            b.driving_torque
        );
    }
    assert!(f85.potential() < b85.potential(), "forward lower at 9.85°");
    assert!(
        b15.potential() < f15.potential(),
        "backward lower at 10.15°"
    );
    // Past the fold the forward path is on the backward branch, below where it was.
    let past = &fwd[4];
    assert!(
        past.driving_torque < b15.driving_torque + 0.5,
        "{}",
        past.driving_torque
    );
    assert!(f15.potential() - past.potential() > 1e-3);
}

/// The work balance closes once the snap is booked: along the forward path through the
/// fold of `the_contact_snaps_with_hysteresis_over_a_tooth_period` (ψ from 9.8° to
/// 10.4° in 0.02° steps, from a cold start on the branch of high M_d), the cam's work
/// ∫M_d dψ (trapezoids; a step where M_d jumps is split at its start ψ_k, where the
/// new branch exists too) equals the output's work M_c Δψ/|U|, the change of the total
/// potential Π = E − M_c θ, and the energy the jumps release, Σ R_k with
/// R_k = Π_old(ψ_k) − Π_new(ψ_k), which no loss term books. Per tooth period that is
/// what the period mean of M_d exceeds M_c/|U| by (docs/loaded.md).
#[test]
fn the_work_balance_closes_with_the_energy_released_at_the_snap() {
    let d = tested_drive();
    let model = LoadedModel::new(&d).unwrap();
    let torque = 800.0;
    let out = torque / strainwave::kinematics::gear_ratio(&d).abs();
    let h = 0.02f64.to_radians();
    let psis: Vec<f64> = (0..=30)
        .map(|i| 9.8f64.to_radians() + h * i as f64)
        .collect();
    let mut path: Vec<LoadedState> = Vec::new();
    for &p in &psis {
        let s = model.solve(p, torque, path.last()).unwrap();
        path.push(s);
    }
    let jumps: Vec<usize> = (0..path.len() - 1)
        .filter(|&k| (path[k + 1].driving_torque - path[k].driving_torque).abs() > 0.15)
        .collect();
    assert!(!jumps.is_empty(), "the forward path snaps");
    // At each jump step k, the branch the path jumped to, at ψ_k (warm from ψ_{k+1}):
    // the path is split there, and the jump releases R_k = Π(ψ_k) − Π_new(ψ_k).
    let mut release = 0.0;
    let mut work = 0.0;
    let trap = |a: &LoadedState, b: &LoadedState| {
        0.5 * (a.driving_torque + b.driving_torque) * (b.psi - a.psi)
    };
    for j in 0..path.len() - 1 {
        if jumps.contains(&j) {
            let new = model.solve(psis[j], torque, Some(&path[j + 1])).unwrap();
            assert!(
                (new.driving_torque - path[j + 1].driving_torque).abs() < 0.5,
                "the new branch exists at {:.2}°",
                psis[j].to_degrees()
            );
            release += path[j].potential() - new.potential();
            work += trap(&new, &path[j + 1]);
        } else {
            work += trap(&path[j], &path[j + 1]);
        }
    }
    assert!(release > 1e-3, "released {release} J");
    let (first, last) = (&path[0], &path[path.len() - 1]);
    let booked = out * (last.psi - first.psi) + last.potential() - first.potential() + release;
    // The cam's work over the 0.6° is 0.096 J; the release 0.0063 J of it. Each step's
    // own balance holds to the local energy balance of this resolution, 0.4–0.8 % here
    // (M_d a little above the energy rate throughout), so the sum closes to 1 %.
    assert!(
        (work - booked).abs() < 0.01 * work,
        "work {work} J against {booked} J (release {release} J)"
    );
    // Without the release it misses by more than 5 %.
    assert!((work - (booked - release)).abs() > 0.05 * work);
}

/// The local energy balance at ψ = 1.5° (central differences over ±0.01°): the
/// relative error of M_d.
fn local_energy_error(d: &DriveSpec) -> f64 {
    let model = LoadedModel::new(d).unwrap();
    let lb = model
        .local_balance(1.5f64.to_radians(), 800.0, 0.01f64.to_radians())
        .unwrap();
    lb.mid.driving_torque / lb.balance - 1.0
}

/// The same on the shell of revolution, whose tooth loads act through two channels
/// (normal and circumferential) instead of the folded generalised load: at ψ = 0.7°,
/// where its neighbours stay on one branch (measured +0.08 %; at 1.5° they do not,
/// docs/loaded.md, "On the new structure").
#[test]
fn local_energy_balance_holds_on_the_shell_of_revolution() {
    let mut d = default_resolution();
    d.flexspline.model = strainwave::drive::FlexsplineModel::Revolution;
    let model = LoadedModel::new(&d).unwrap();
    let lb = model
        .local_balance(0.7f64.to_radians(), 800.0, 0.01f64.to_radians())
        .unwrap();
    let err = lb.mid.driving_torque / lb.balance - 1.0;
    assert!(err.abs() < 0.005, "revolution at 0.7°: {err:+.5}");
}

#[test]
fn local_energy_balance_holds() {
    // The cam's work goes into the output and the stored energy (−0.05 % at 6 face
    // hats, +0.10 % at 8, +0.02 % at 16: docs/loaded.md, Refinement).
    let fine = local_energy_error(&default_resolution());
    assert!(fine.abs() < 0.005, "default resolution: {fine:+.5}");
}

/// What the local balance misses, M_d − [M_c (2/Z_g − dθ/dψ) + dE/dψ], less the work
/// that the hat-mean force directions of the tooth nodes miss
/// (`LoadedModel::jacobian_defect`), relative to M_d (neighbours ±0.002°).
fn budget_rest(model: &LoadedModel, psi_deg: f64) -> f64 {
    let h = 0.002f64.to_radians();
    let lb = model.local_balance(psi_deg.to_radians(), 800.0, h).unwrap();
    let defect = model
        .jacobian_defect(&lb.mid, &lb.before, &lb.after, h)
        .unwrap();
    (lb.mid.driving_torque - lb.balance - defect) / lb.mid.driving_torque
}

/// The energy budget closes (docs/loaded.md, "The energy budget"): with the cam's
/// share of the balls' rolling traction in M_d and the bore hats riding on the
/// flexspline's material, the local balance misses only the hat-mean Jacobian defect
/// of the tooth nodes: measured 2.1·10⁻⁵ of M_d with three rows of bore hats across
/// the bearing width (0.6·10⁻⁴ with the pressure uniform across it). With the hats on
/// the wave the bore's own Galerkin defect adds to it (their hat-mean gap is closed,
/// the pointwise gap is not, and the material flows through it): 7.4·10⁻⁴ with the
/// uniform row, which the check must see; 5.6·10⁻⁵ with three rows, whose edges keep
/// the pointwise gap closer.
#[test]
fn the_energy_budget_closes() {
    let model = LoadedModel::new(&default_resolution())
        .unwrap()
        .with_options(SolveOptions {
            material_hats: true,
            ..Default::default()
        });
    let material = budget_rest(&model, 1.5);
    let mut uniform = default_resolution();
    uniform.numerics.bore_width_hats = 1;
    let wave = budget_rest(&LoadedModel::new(&uniform).unwrap(), 1.5);
    assert!(
        material.abs() < 3e-4 && wave.abs() > 3e-4,
        "material hats {material:+.2e}, wave hats (one row) {wave:+.2e}"
    );
}

/// The same at the papers' interference, where the cage's work is up to 1 % of M_d
/// (slow; `--ignored`): paper-1 at ψ = 0 and 3°, measured 0.5·10⁻⁴ and 1.5·10⁻⁴ with
/// the hats on the material.
#[test]
#[ignore]
fn the_energy_budget_closes_at_the_wedge() {
    let d = presets::find("paper-1").unwrap().load(&[]).unwrap().drive;
    let model = LoadedModel::new(&d).unwrap().with_options(SolveOptions {
        material_hats: true,
        ..Default::default()
    });
    for psi in [0.0, 3.0] {
        let rest = budget_rest(&model, psi);
        assert!(rest.abs() < 5e-4, "ψ = {psi}°: {rest:+.2e}");
    }
}

/// The cam's traction torque is −Y R_i/(R_i + R_o), with Y the slope of the balls'
/// placement energy along the races (`GeneratorModel::cage_slope`): against central
/// differences of `Problem::placement_energy` with every ball moved on by ±10⁻⁵ rad
/// at frozen forces.
#[test]
fn traction_torque_is_the_slope_of_the_balls_placement_energy() {
    let model = LoadedModel::new(&drive(&[])).unwrap();
    let st = solve(&model, 1.5, 800.0);
    let g = &model.generator;
    let offset = st.hat_offset();
    let forces: Vec<f64> = st
        .ball_loads
        .iter()
        .chain(&st.hat_forces)
        .copied()
        .collect();
    let t = st.ring_translation;
    let energy = |cage: f64| {
        g.problem_with_hats(model.cam_amplitude, cage, offset)
            .placement_energy(&forces, &t)
    };
    let e = 1e-5;
    let fd = (energy(st.cage_angle + e) - energy(st.cage_angle - e)) / (2.0 * e);
    let y = g.cage_slope(
        model.cam_amplitude,
        st.cage_angle,
        offset,
        (&st.ball_loads, &st.hat_forces),
        t,
    );
    assert!(
        (y - fd).abs() < 1e-4 * fd.abs() + 1e-9,
        "Y {y:.6e}, differences {fd:.6e}"
    );
    let ro = g.outer_race_radius;
    let ri = ro - g.ball_diameter;
    let traction = -y * ri / (ri + ro);
    assert!(
        (st.traction_torque - traction).abs() < 1e-12,
        "{} {traction}",
        st.traction_torque
    );
}

/// The cam torque at one angle converges with the face hats (docs/loaded.md: 7.61,
/// 6.88 and 6.76 N·m at 6, 8 and 16 hats at the default harmonics): the default 8 is
/// within 2.5 % of 16, and closer than 6.
#[test]
fn driving_torque_converges_with_the_face_hats() {
    let md = |hats: &str| {
        let model = LoadedModel::new(&drive(&[hats])).unwrap();
        solve(&model, 1.5, 800.0).driving_torque
    };
    let (m6, m8, m16) = (
        md("numerics.face_hats=6"),
        md("numerics.face_hats=8"),
        md("numerics.face_hats=16"),
    );
    let (e6, e8) = ((m6 / m16 - 1.0).abs(), (m8 / m16 - 1.0).abs());
    assert!(
        e8 < 0.025 && e8 < e6,
        "M_d {m6:.4} / {m8:.4} / {m16:.4} N·m"
    );
}

/// The discrete model is conservative: the stored energy's derivatives are the work
/// of the loads that are held fixed. With the output torque M_c varied,
/// dE/dM_c = M_c dθ/dM_c; with the cam amplitude A varied at fixed M_c,
/// dE/dA = Σ_j P_j f(θ_j) + M_c dθ/dA (the race under ball j sits at A f(θ_j)). Both
/// need the tooth forces to act along the gradient of the gap they close and the
/// ball forces along the cam's displacement. At 6 face hats both hold to 3·10⁻⁶; at 8
/// the cam identity is off by 1–2·10⁻⁴ (docs/loaded.md: the hat-mean direction is
/// exact only for a gradient uniform over the hat). The steps must not cross a change
/// of contact state: ±5 N·m already does, and ±10⁻⁴ A does with the bore hats riding
/// on the material (`SolveOptions::material_hats`: the cam identity is then 2.7·10⁻⁴
/// off, and 2·10⁻⁶ at ±10⁻⁵ A), so the steps are ±1 N·m and ±10⁻⁵ A.
#[test]
fn stored_energy_is_conjugate_to_the_torque_and_the_cam() {
    let model = LoadedModel::new(&drive(&["numerics.face_hats=6"])).unwrap();
    let (psi, torque) = (1.5f64.to_radians(), 800.0);
    let mid = model.solve(psi, torque, None).unwrap();
    let h = 1.0;
    let a = model.solve(psi, torque - h, Some(&mid)).unwrap();
    let b = model.solve(psi, torque + h, Some(&mid)).unwrap();
    let de = (b.energy - a.energy) / (2.0 * h);
    let work = torque * (b.windup - a.windup) / (2.0 * h);
    assert!(
        (de / work - 1.0).abs() < 1e-4,
        "torque: {de:.6e} against {work:.6e}"
    );

    let mut cam = model.clone();
    let amp = model.cam_amplitude;
    let ha = 1e-5 * amp;
    cam.cam_amplitude = amp - ha;
    let a = cam.solve(psi, torque, Some(&mid)).unwrap();
    cam.cam_amplitude = amp + ha;
    let b = cam.solve(psi, torque, Some(&mid)).unwrap();
    let de = (b.energy - a.energy) / (2.0 * ha);
    let output = torque * (b.windup - a.windup) / (2.0 * ha);
    let balls: f64 = mid
        .ball_angles
        .iter()
        .zip(&mid.ball_loads)
        .map(|(t, p)| p * model.generator.cam.value(*t))
        .sum();
    assert!(
        ((de - output) / balls - 1.0).abs() < 1e-4,
        "cam: dE/dA − M_c dθ/dA = {:.6e} against Σ P f = {balls:.6e}",
        de - output
    );
}

/// The paper presets with their own interference at the default resolution: slow
/// (seconds per solve), so behind `cargo test --release -- --ignored`.
#[test]
#[ignore]
fn paper_presets_solve_at_the_nominal_load() {
    // At ψ = 0 and 800 N·m the wedge's contact settles slowly: paper-1 once stopped
    // after 60 rounds 5 nm short of the 1 nm limit. The bound keeps half of
    // `max_rounds` in hand.
    for name in ["paper-1", "paper-2"] {
        let d = presets::find(name).unwrap().load(&[]).unwrap().drive;
        let model = LoadedModel::new(&d).unwrap();
        let st = model.solve(0.0, 800.0, None).unwrap();
        assert!(
            st.stats.rounds <= model.options().max_rounds / 2,
            "{name}: {} rounds",
            st.stats.rounds
        );
    }
}

/// The paper presets' virtual work at their printed interference, the wedge (slow,
/// minutes; `--ignored`): the numbers are in docs/loaded.md.
#[test]
#[ignore]
fn virtual_work_holds_on_the_paper_presets() {
    for name in ["paper-1", "paper-2"] {
        let d = presets::find(name).unwrap().load(&[]).unwrap().drive;
        let model = LoadedModel::new(&d).unwrap();
        let (e, _) = efficiency::evaluate(&model, 800.0, None, |_| {}).unwrap();
        let err = e.driving_torque / e.virtual_work_torque - 1.0;
        assert!(err.abs() < 0.02, "{name}: {err:+.4}");
    }
}

#[test]
fn loads_repeat_every_half_turn() {
    // Z_g = 196 and 24 balls are both even: at ψ = 0 the drive is symmetric under a
    // half turn, so ball j and ball j + 12, tooth k and tooth k + 98 carry the same.
    let model = LoadedModel::new(&drive(&[])).unwrap();
    let st = solve(&model, 0.0, 800.0);
    let nb = st.ball_loads.len();
    let pmax = st.ball_loads.iter().fold(0.0f64, |m, &p| m.max(p));
    for j in 0..nb / 2 {
        let (a, b) = (st.ball_loads[j], st.ball_loads[j + nb / 2]);
        assert!((a - b).abs() < 1e-6 * pmax, "ball {j}: {a} {b}");
    }
    let sm = Summary::new(&model, &st);
    let half = model.geometry.flexspline.z as usize / 2;
    let fmax = sm.teeth.iter().fold(0.0f64, |m, t| m.max(t.force));
    for t in &sm.teeth {
        let twin = sm
            .teeth
            .iter()
            .find(|o| o.tooth == (t.tooth + half) % (2 * half) && o.flank == t.flank);
        let other = twin.map_or(0.0, |o| o.force);
        assert!(
            (t.force - other).abs() < 1e-5 * fmax,
            "tooth {}: {} {other}",
            t.tooth,
            t.force
        );
    }
}

#[test]
fn flexspline_and_outer_ring_are_in_equilibrium() {
    let model = LoadedModel::new(&drive(&[])).unwrap();
    for psi in [0.0, 2.0] {
        let st = solve(&model, psi, 800.0);
        let sm = Summary::new(&model, &st);
        // Torque: the tooth forces carry exactly the output torque.
        assert!(
            (sm.tooth_torque + 800.0).abs() < 1e-6 * 800.0,
            "ψ = {psi}: tooth torque {}",
            sm.tooth_torque
        );
        // The outer ring is free: balls and bore balance.
        let ring = sm.outer_ring_net_force;
        assert!(
            ring[0].hypot(ring[1]) < 1e-6 * sm.force_scale,
            "ψ = {psi}: ring {ring:?}"
        );
        // The flexspline: with two waves the net force of teeth and bore, which the
        // diaphragm would take, cancels to the discreteness of teeth and balls.
        let fs = sm.flexspline_net_force;
        assert!(
            fs[0].hypot(fs[1]) < 1e-3 * (sm.force_scale + sm.total_tooth_force),
            "ψ = {psi}: flexspline {fs:?}"
        );
    }
}

#[test]
fn more_torque_loads_more_teeth_harder() {
    let model = LoadedModel::new(&drive(&[])).unwrap();
    let mut prev: Option<(f64, usize, f64)> = None;
    let mut start: Option<LoadedState> = None;
    for torque in [100.0, 400.0, 800.0, 1600.0] {
        let st = model.solve(0.0, torque, start.as_ref()).unwrap();
        let sm = Summary::new(&model, &st);
        let flanks = sm.teeth.len();
        if let Some((f, n, w)) = prev {
            assert!(
                sm.total_tooth_force > f,
                "M_c {torque}: {} ≤ {f}",
                sm.total_tooth_force
            );
            assert!(flanks >= n, "M_c {torque}: {flanks} flanks < {n}");
            assert!(st.windup > w, "M_c {torque}: windup {} ≤ {w}", st.windup);
        }
        prev = Some((sm.total_tooth_force, flanks, st.windup));
        start = Some(st);
    }
}

#[test]
fn restoring_forces_and_active_set_agree() {
    let a = LoadedModel::new(&drive(&[])).unwrap();
    let b = LoadedModel::new(&drive(&["numerics.solver=restoring-forces"])).unwrap();
    let (sa, sb) = (solve(&a, 1.0, 800.0), solve(&b, 1.0, 800.0));
    let pmax = sa.ball_loads.iter().fold(0.0f64, |m, &p| m.max(p));
    for (x, y) in sa.ball_loads.iter().zip(&sb.ball_loads) {
        assert!((x - y).abs() < 1e-6 * pmax, "balls {x} {y}");
    }
    assert!((sa.driving_torque - sb.driving_torque).abs() < 1e-6 * sa.driving_torque.abs());
    assert!((sa.windup - sb.windup).abs() < 1e-6 * sa.windup.abs());
}

#[test]
fn non_convergence_is_a_typed_error() {
    let model = LoadedModel::new(&drive(&[]))
        .unwrap()
        .with_options(SolveOptions {
            max_rounds: 1,
            ..Default::default()
        });
    match model.solve(0.0, 800.0, None) {
        Err(Error::LinearisationNoConvergence {
            rounds,
            gap_error_um,
            psi_deg,
            torque_nm,
            ..
        }) => {
            assert_eq!((rounds, psi_deg, torque_nm), (1, 0.0, 800.0));
            assert!(gap_error_um > 0.0 && gap_error_um.is_finite());
        }
        other => panic!("expected LinearisationNoConvergence, got {other:?}"),
    }
}

/// A drive that cannot converge by extreme but valid numerics: a contact tolerance of
/// 10⁻¹⁵ holds for the unloaded drive (its Newton residual reaches 3·10⁻¹⁶) but not for
/// the loaded one (stalls at ≈ 2·10⁻¹⁵). The solve is an answer: a typed error with the
/// generator angle, the torque and the solver's last residual; and a study over it
/// marks that point failed and solves the next. With the bore pressure uniform across
/// the bearing width on the semi-momentless shell: with three rows, or on the shell of
/// revolution, the unloaded drive stalls at 2–4·10⁻¹⁵ too.
#[test]
fn a_drive_that_cannot_converge_is_an_answer() {
    let model = LoadedModel::new(&drive(&[
        "numerics.tolerance=1e-15",
        "numerics.bore_width_hats=1",
        "flexspline.model=semi-momentless",
    ]))
    .unwrap();
    let e = model.solve(2f64.to_radians(), 800.0, None).unwrap_err();
    let Error::SolveFailed {
        stage,
        psi_deg,
        torque_nm,
        source,
        ..
    } = &e
    else {
        panic!("expected SolveFailed, got {e:?}");
    };
    assert_eq!(stage, "loaded drive");
    assert!((psi_deg - 2.0).abs() < 1e-12 && *torque_nm == 800.0, "{e}");
    assert_eq!(e.generator_angle_deg(), Some(*psi_deg));
    match **source {
        Error::NoConvergence { residual, .. } => {
            assert!(residual.is_finite() && residual > 1e-15, "{residual}")
        }
        ref other => panic!("expected NoConvergence inside, got {other:?}"),
    }
    assert!(e.to_string().contains("generator angle 2.0000°"), "{e}");
    let study = strainwave::study::Study {
        base: presets::find("paper-1").unwrap().text.to_string(),
        fixed: REDUCED
            .iter()
            .chain(&[
                "numerics.generator_positions=2",
                "numerics.bore_width_hats=1",
                "flexspline.model=semi-momentless",
            ])
            .map(|s| s.to_string())
            .collect(),
        vary: vec![strainwave::study::Vary::one(
            "numerics.tolerance",
            &["1e-15", "1e-10"],
        )],
        hold_interference: None,
    };
    let rows: Vec<_> = study.points().iter().map(|p| study.evaluate(p)).collect();
    let why = rows[0].result.as_ref().unwrap_err();
    assert!(why.contains("did not solve at generator angle"), "{why}");
    assert!(
        rows[0].interference.is_finite(),
        "the unloaded drive did solve"
    );
    let eff = rows[1].result.as_ref().expect("the next point solves");
    assert!(eff.eta_generator > 0.0 && eff.eta_generator < 1.0);
}

/// A solved state is a fixed point of the solve: started from itself, the solve
/// returns it. With 11 face hats and 192 bore hats, paper-1's cold solve at X_b = 4.34,
/// ψ = 3° cycles; when cycling rounds ended as a chord iteration (directions frozen),
/// that state left one node's force 91 % off its gap's gradient, M_d 4 % low, and the
/// solve started from it found another state.
#[test]
fn a_solved_state_is_a_fixed_point() {
    let d = drive(&[
        "numerics.face_hats=11",
        "numerics.bore_hats=192",
        "numerics.harmonics=128",
    ]);
    let model = LoadedModel::new(&d).unwrap();
    let psi = 3f64.to_radians();
    let cold = model.solve(psi, 800.0, None).unwrap();
    let again = model.solve(psi, 800.0, Some(&cold)).unwrap();
    let rel = again.driving_torque / cold.driving_torque - 1.0;
    assert!(
        rel.abs() < 1e-4,
        "M_d {:.5} from cold, {:.5} restarted ({} and {} rounds)",
        cold.driving_torque,
        again.driving_torque,
        cold.stats.rounds,
        again.stats.rounds
    );
    assert!(
        again.stats.rounds <= 2,
        "{} rounds from a solved state",
        again.stats.rounds
    );
}

/// On the shell of revolution, paper-1 at ψ = 1.51° has a tooth node whose gradient
/// creeps towards one branch of its gap: with the polishing weight only ever halved
/// the cold solve crept at 1/1024 a round and stopped after 100 rounds 2.2 nm off;
/// with the weight doubled while the pull keeps its side it converges (15 rounds).
#[test]
fn a_creeping_node_converges_on_the_shell_of_revolution() {
    let mut d = default_resolution();
    d.flexspline.model = strainwave::drive::FlexsplineModel::Revolution;
    let model = LoadedModel::new(&d).unwrap();
    let st = model.solve(1.51f64.to_radians(), 800.0, None).unwrap();
    assert!(st.stats.rounds < 40, "{} rounds", st.stats.rounds);
}

/// A bistable contact is found and told apart: paper-1 at X_b = 4.34, ψ = 1.5°, with
/// three bore rows and the schema's default grooves (0.515 / 0.525, where this point
/// was found; the presets' calibrated 0.51 / 0.51 move it), has two equilibria — cold
/// M_d 6.05 N·m, warm from 1.49° 6.66 N·m — and the warm one has the lower total
/// potential E − M_c θ (measured 0.97878 against 0.98117 J); with five rows (the
/// default) the two starts agree there.
#[test]
fn a_bistable_contact_is_reported_with_the_lower_potential() {
    const GROOVES: [&str; 2] = [
        "bearing.groove_ratio_inner=0.515",
        "bearing.groove_ratio_outer=0.525",
    ];
    let three = LoadedModel::new(&default_resolution_with(&[
        "numerics.bore_width_hats=3",
        GROOVES[0],
        GROOVES[1],
    ]))
    .unwrap();
    let b = three
        .branches(1.5f64.to_radians(), 800.0, 0.01f64.to_radians())
        .unwrap();
    assert!(
        b.differ(),
        "{} {}",
        b.cold.driving_torque,
        b.warm.driving_torque
    );
    assert!(std::ptr::eq(b.lower(), &b.warm));
    assert!(b.warm.potential() < b.cold.potential());
    let five = LoadedModel::new(&default_resolution_with(&GROOVES)).unwrap();
    let b = five
        .branches(1.5f64.to_radians(), 800.0, 0.01f64.to_radians())
        .unwrap();
    assert!(
        !b.differ(),
        "{} {}",
        b.cold.driving_torque,
        b.warm.driving_torque
    );
}

/// paper-1 at the default resolution (X_b = 4.34) with more overrides.
fn default_resolution_with(extra: &[&str]) -> DriveSpec {
    let sets: Vec<String> = ["gears.shift_circular=4.34"]
        .iter()
        .chain(extra)
        .map(|s| s.to_string())
        .collect();
    presets::find("paper-1").unwrap().load(&sets).unwrap().drive
}
