//! Cost of the assembled-drive solve (wave generator + flexspline, no torque) of
//! paper drive 1, and how it grows with the resolution knobs of `[numerics]`.
//!
//! Run: `cargo bench -p strainwave --bench assembled`. Numbers and their reading are in
//! docs/performance.md.

use divan::Bencher;
use strainwave::analysis::generator::GeneratorModel;
use strainwave::analysis::unloaded::Unloaded;
use strainwave::cam::CamProfile;
use strainwave::drive::DriveSpec;
use strainwave::flexspline::response::FlexsplineResponse;
use strainwave::geometry::DriveGeometry;
use strainwave::mesh::DisplacementField;

fn main() {
    divan::main();
}

/// Paper drive 1 with overrides.
fn drive(sets: &[String]) -> DriveSpec {
    strainwave::presets::find("paper-1")
        .and_then(|p| p.load(sets))
        .expect("paper-1 loads")
        .drive
}

/// Sum of the ball loads: something real to return from a solve.
fn total_ball_load(u: &Unloaded) -> f64 {
    u.state.ball_loads.iter().sum()
}

/// The whole assembled solve on each structure: the flexspline model and the rows of
/// bore hats across the bearing width.
#[divan::bench(args = ["flexspline.model=semi-momentless", "flexspline.model=revolution", "numerics.bore_width_hats=3", "numerics.bore_width_hats=1"], sample_count = 30, sample_size = 1)]
fn unloaded_structure(bencher: Bencher, set: &str) {
    let d = drive(&[set.to_string()]);
    bencher.bench(|| {
        let u = Unloaded::solve(divan::black_box(&d), divan::black_box(0.0)).unwrap();
        divan::black_box(total_ball_load(&u))
    });
}

/// The whole assembled solve at the defaults: geometry, model, contact, cam sizing.
#[divan::bench(sample_count = 60, sample_size = 1)]
fn unloaded_solve(bencher: Bencher) {
    let d = drive(&[]);
    bencher.bench(|| {
        let u = Unloaded::solve(divan::black_box(&d), divan::black_box(0.0)).unwrap();
        divan::black_box(total_ball_load(&u))
    });
}

/// The same, split: the load-independent model (flexspline responses, compliance
/// coefficients, cam shape) ...
#[divan::bench(sample_count = 60, sample_size = 1)]
fn model_new(bencher: Bencher) {
    let d = drive(&[]);
    let geo = DriveGeometry::new(&d);
    bencher.bench(|| {
        let m = GeneratorModel::new(divan::black_box(&d), divan::black_box(&geo)).unwrap();
        divan::black_box(m.bore_compliance[2][0][0])
    });
}

/// Within the model: the flexspline's harmonic responses ...
#[divan::bench(sample_count = 60, sample_size = 1)]
fn flexspline_response(bencher: Bencher) {
    let d = drive(&[]);
    let geo = DriveGeometry::new(&d);
    let n = d.numerics.harmonics as usize;
    bencher.bench(|| {
        let r = FlexsplineResponse::new(divan::black_box(&d), &geo, n).unwrap();
        divan::black_box(r.bore_compliance(2)[0][0])
    });
}

/// ... and the cam shape's Fourier series.
#[divan::bench(sample_count = 60, sample_size = 1)]
fn cam_profile(bencher: Bencher) {
    let d = drive(&[]);
    let geo = DriveGeometry::new(&d);
    let n = d.numerics.harmonics as usize;
    bencher.bench(|| {
        let c = CamProfile::new(divan::black_box(&d.cam), geo.mid_radius, d.w0_m(), n).unwrap();
        divan::black_box(c.value(0.3))
    });
}

/// ... and the solve of a built model (compliance assembly, contact, cam sizing).
#[divan::bench(sample_count = 60, sample_size = 1)]
fn model_solve(bencher: Bencher) {
    let d = drive(&[]);
    let geo = DriveGeometry::new(&d);
    let m = GeneratorModel::new(&d, &geo).unwrap();
    bencher.bench(|| {
        let s = divan::black_box(&m).solve(divan::black_box(0.0)).unwrap();
        divan::black_box(s.ball_loads.iter().sum::<f64>())
    });
}

/// Within the solve: one assembly of the contact problem (the compliance matrix).
#[divan::bench(sample_count = 60, sample_size = 1)]
fn model_problem(bencher: Bencher) {
    let d = drive(&[]);
    let geo = DriveGeometry::new(&d);
    let m = GeneratorModel::new(&d, &geo).unwrap();
    let a = m.solve(0.0).unwrap().cam_amplitude;
    bencher.bench(|| {
        let p = divan::black_box(&m).problem(divan::black_box(a), 0.0);
        divan::black_box(p.compliance[(0, 0)])
    });
}

/// Within the solve: one contact solve from scratch at the final cam amplitude.
#[divan::bench(sample_count = 60, sample_size = 1)]
fn contact_cold(bencher: Bencher) {
    let d = drive(&[]);
    let geo = DriveGeometry::new(&d);
    let m = GeneratorModel::new(&d, &geo).unwrap();
    let a = m.solve(0.0).unwrap().cam_amplitude;
    let p = m.problem(a, 0.0);
    bencher.bench(|| {
        let s = divan::black_box(&p).solve(&m.options).unwrap();
        divan::black_box(s.forces.iter().sum::<f64>())
    });
}

/// Within the solve: 800 evaluations of the displacement field in the ball plane, the
/// work of one step of the cam sizing's search for the largest w (720 samples and 80
/// golden-section points; the library's own search is private, so this is a proxy).
/// The field is made afresh in each sample: it remembers the harmonic sums of the
/// stations it was asked for, and the first evaluation at z_b pays for them.
#[divan::bench(sample_count = 60, sample_size = 1)]
fn ball_plane_search(bencher: Bencher) {
    let d = drive(&[]);
    let geo = DriveGeometry::new(&d);
    let m = GeneratorModel::new(&d, &geo).unwrap();
    let s = m.solve(0.0).unwrap();
    let zb = m.flexspline.ball_plane;
    bencher.bench(|| {
        let field = m.field(&s);
        let mut best = f64::NEG_INFINITY;
        for i in 0..800 {
            let phi = std::f64::consts::TAU * i as f64 / 800.0;
            best = best.max(field.at(divan::black_box(phi), zb).w);
        }
        divan::black_box(best)
    });
}

/// `Unloaded::solve` of a drive with one `numerics` key overridden.
fn solve_with(bencher: Bencher, key: &str, value: u32) {
    let d = drive(&[format!("numerics.{key}={value}")]);
    bencher.bench(|| {
        let u = Unloaded::solve(divan::black_box(&d), 0.0).unwrap();
        divan::black_box(total_ball_load(&u))
    });
}

/// Growth with the Fourier harmonics (default 128).
#[divan::bench(args = [48, 64, 128, 256], sample_count = 30, sample_size = 1)]
fn harmonics(bencher: Bencher, n: u32) {
    solve_with(bencher, "harmonics", n);
}

/// Growth with the Hermite elements per axial segment (default 16).
#[divan::bench(args = [8, 16, 32, 64], sample_count = 30, sample_size = 1)]
fn axial_elements(bencher: Bencher, n: u32) {
    solve_with(bencher, "axial_elements", n);
}

/// Growth with the bore-pressure hats (default 96).
#[divan::bench(args = [48, 96, 192], sample_count = 30, sample_size = 1)]
fn bore_hats(bencher: Bencher, n: u32) {
    solve_with(bencher, "bore_hats", n);
}

/// Growth with the harmonics solved as a shell along the axis (default 16).
#[divan::bench(args = [8, 16, 32], sample_count = 30, sample_size = 1)]
fn shell_harmonics(bencher: Bencher, n: u32) {
    solve_with(bencher, "shell_harmonics", n);
}
