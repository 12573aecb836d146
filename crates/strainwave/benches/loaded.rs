//! Cost of one loaded-drive analysis (issue 4) and of a load sweep that reuses the
//! load-independent model, on paper drive 1 at X_b = 4.34 (see docs/loaded.md for why
//! not the preset's X_b), how one analysis grows with the resolution, and one solve at
//! the wedge (the preset's X_b), a further load step, and one period-mean efficiency
//! at the study resolution.
//!
//! Run: `cargo bench -p strainwave --bench loaded`. Numbers are in docs/performance.md.

use divan::Bencher;
use strainwave::analysis::loaded::{LoadedModel, LoadedState};
use strainwave::drive::DriveSpec;

fn main() {
    divan::main();
}

fn drive(extra: &[&str]) -> DriveSpec {
    let sets: Vec<String> = ["gears.shift_circular=4.34"]
        .iter()
        .chain(extra)
        .map(|s| s.to_string())
        .collect();
    strainwave::presets::find("paper-1")
        .and_then(|p| p.load(&sets))
        .expect("paper-1 loads")
        .drive
}

/// What `strainwave analyze` computes: the model (shell responses, generator, cam
/// sizing) and one solve at 800 N·m.
#[divan::bench(sample_count = 10, sample_size = 1)]
fn analyze(bencher: Bencher) {
    let d = drive(&[]);
    bencher.bench(|| {
        let model = LoadedModel::new(divan::black_box(&d)).unwrap();
        model.solve(0.0, 800.0, None).unwrap().driving_torque
    });
}

/// One analysis on the semi-momentless shell (the former default), with three bore rows
/// instead of five, and with the bore pressure uniform across the bearing width (the
/// structure before the rows).
#[divan::bench(args = ["flexspline.model=semi-momentless", "numerics.bore_width_hats=3", "numerics.bore_width_hats=1"], sample_count = 5, sample_size = 1)]
fn analyze_structure(bencher: Bencher, set: &str) {
    let d = drive(&[set]);
    bencher.bench(|| {
        let model = LoadedModel::new(divan::black_box(&d)).unwrap();
        model.solve(0.0, 800.0, None).unwrap().driving_torque
    });
}

/// The load-independent model alone.
#[divan::bench(sample_count = 10, sample_size = 1)]
fn model_only(bencher: Bencher) {
    let d = drive(&[]);
    bencher.bench(|| LoadedModel::new(divan::black_box(&d)).unwrap().torsion);
}

/// A sweep of 20 torques (80 to 1600 N·m) on one model, each solve warm-started from
/// the previous one.
#[divan::bench(sample_count = 5, sample_size = 1)]
fn sweep_20_torques(bencher: Bencher) {
    let d = drive(&[]);
    let model = LoadedModel::new(&d).unwrap();
    bencher.bench(|| {
        let mut prev: Option<LoadedState> = None;
        let mut sum = 0.0;
        for i in 1..=20 {
            let st = model.solve(0.0, 80.0 * i as f64, prev.as_ref()).unwrap();
            sum += st.driving_torque;
            prev = Some(st);
        }
        sum
    });
}

/// One analysis against the resolution knobs.
#[divan::bench(args = ["numerics.harmonics=64", "numerics.harmonics=128", "numerics.face_hats=4", "numerics.face_hats=11", "numerics.flank_samples=48"], sample_count = 5, sample_size = 1)]
fn analyze_resolution(bencher: Bencher, set: &str) {
    let d = drive(&[set, "numerics.bore_hats=64"]);
    bencher.bench(|| {
        let model = LoadedModel::new(divan::black_box(&d)).unwrap();
        model.solve(0.0, 800.0, None).unwrap().driving_torque
    });
}

/// One cold solve at the wedge: paper-1 at its printed interference, where hundreds of
/// tooth nodes are in contact, at 800 N·m and the resolution of the profiled
/// `efficiency` run in docs/performance.md (64 harmonics, 64 bore hats, 6 face hats);
/// the model is built outside the timing.
#[divan::bench(sample_count = 5, sample_size = 1)]
fn solve_wedge(bencher: Bencher) {
    let sets = [
        "numerics.harmonics=64",
        "numerics.bore_hats=64",
        "numerics.face_hats=6",
    ]
    .map(String::from);
    let d = strainwave::presets::find("paper-1")
        .and_then(|p| p.load(&sets))
        .expect("paper-1 loads")
        .drive;
    let model = LoadedModel::new(&d).unwrap();
    bencher.bench(|| model.solve(0.0, 800.0, None).unwrap().driving_torque);
}

/// A further load step on the same drive: 800 N·m warm-started from the state at
/// 720 N·m (solved outside the timing), as a load curve takes it.
#[divan::bench(sample_count = 10, sample_size = 1)]
fn load_step(bencher: Bencher) {
    let model = LoadedModel::new(&drive(&[])).unwrap();
    let before = model.solve(0.0, 720.0, None).unwrap();
    bencher.bench(|| {
        model
            .solve(0.0, 800.0, Some(divan::black_box(&before)))
            .unwrap()
            .driving_torque
    });
}

/// One period-mean efficiency (eqs. 1–9 over the lattice of generator positions) as
/// `reproduce` takes it for figure 2's calibrated curve: drive 1 at the effective
/// X_b = 4.306, 800 N·m, the study resolution (six positions, each warm from the
/// last); the model is built outside the timing. The friction states run on the
/// global rayon pool (one thread per core).
#[divan::bench(sample_count = 5, sample_size = 1)]
fn period_mean_efficiency(bencher: Bencher) {
    use strainwave::study::figures::{Resolution, EFFECTIVE_SHIFT_CIRCULAR};
    let mut sets = Resolution::Study.overrides();
    sets.push(format!("gears.shift_circular={EFFECTIVE_SHIFT_CIRCULAR}"));
    let d = strainwave::presets::find("paper-1")
        .and_then(|p| p.load(&sets))
        .expect("paper-1 loads")
        .drive;
    let model = LoadedModel::new(&d).unwrap();
    bencher.bench(|| {
        strainwave::efficiency::evaluate(&model, 800.0, None, |_| {})
            .unwrap()
            .0
            .eta_generator
    });
}
