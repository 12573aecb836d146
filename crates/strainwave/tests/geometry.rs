//! Geometry and interference checks of issue 2 on the paper's drives.

use strainwave::drive::{self, DriveSpec};
use strainwave::geometry::DriveGeometry;
use strainwave::mesh::{calibrate_circular_shift, interference};
use strainwave::presets;

fn preset(name: &str, sets: &[&str]) -> DriveSpec {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    presets::find(name).unwrap().load(&sets).unwrap().drive
}

#[test]
fn paper_drives_have_the_155_mm_bore() {
    for name in ["paper-1", "paper-2"] {
        let g = DriveGeometry::new(&preset(name, &[]));
        let bore_mm = 2e3 * g.bore_radius;
        assert!((bore_mm - 155.0).abs() < 0.01, "{name}: bore {bore_mm}");
    }
}

#[test]
fn gear_ratios_of_the_presets() {
    use strainwave::kinematics::gear_ratio;
    assert_eq!(gear_ratio(&preset("paper-1", &[])), -98.0);
    // Figure 6 quotes u = Z_b/(Z_b − Z_g) (flexspline fixed).
    for (name, u) in [("ratio-69", 69.0), ("ratio-99", 99.0), ("ratio-129", 129.0)] {
        assert_eq!(
            gear_ratio(&preset(name, &["kinematics.fixed=flexspline"])),
            u,
            "{name}"
        );
    }
}

#[test]
fn interference_difference_follows_from_shift_geometry() {
    // Each flank of the circular-spline space moves by ΔX_b m sin α along its normal,
    // so the two-flank interference on the major axis changes by 2 ΔX_b m sin α.
    let a = interference(&preset("paper-1", &["gears.shift_circular=3.95"])).unwrap();
    let b = interference(&preset("paper-1", &["gears.shift_circular=3.99"])).unwrap();
    let want = 2.0 * 0.04 * 0.8e-3 * 20f64.to_radians().sin();
    let got = a.value - b.value;
    assert!(
        (got - want).abs() < 1e-7,
        "got {} mm, want {} mm",
        got * 1e3,
        want * 1e3
    );
    assert!((got * 1e3 - 0.022).abs() < 0.0005, "paper: 0.022 mm");
}

#[test]
fn calibration_round_trips() {
    let d = preset("paper-1", &[]);
    for target in [-0.02e-3, 0.0, 0.01e-3] {
        let x = calibrate_circular_shift(&d, target, 3.0, 5.0).unwrap();
        let mut e = d.clone();
        e.gears.shift_circular = x;
        let got = interference(&e).unwrap().value;
        assert!(
            (got - target).abs() < 1e-9,
            "target {target}: X_b {x} gives {got}"
        );
    }
}

#[test]
fn calibration_without_a_root_says_so() {
    let d = preset("paper-1", &[]);
    let e = calibrate_circular_shift(&d, 5e-3, 3.9, 4.0).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("no circular-spline shift in [3.9, 4]"),
        "{msg}"
    );
}

#[test]
fn gaps_repeat_every_half_turn_and_mirror_about_the_major_axis() {
    let d = preset("paper-1", &[]);
    let t = interference(&d).unwrap().table;
    let z = t.teeth.len();
    for k in 0..z {
        let half = &t.teeth[(k + z / 2) % z];
        let mirror = &t.teeth[(z - k) % z];
        for s in 0..t.stations.len() {
            let g = t.teeth[k].stations[s];
            let close = |a: Option<f64>, b: Option<f64>| match (a, b) {
                (Some(a), Some(b)) => (a - b).abs() < 1e-9,
                (None, None) => true,
                _ => false,
            };
            assert!(
                close(g[0], half.stations[s][0]) && close(g[1], half.stations[s][1]),
                "half turn, tooth {k}"
            );
            assert!(
                close(g[0], mirror.stations[s][1]) && close(g[1], mirror.stations[s][0]),
                "mirror, tooth {k}"
            );
        }
    }
}

#[test]
fn too_small_a_wave_gives_no_engagement_error() {
    // w0 too small: no flexspline tip reaches the circular spline's tips (tip circle
    // 165.2 mm against the flexspline's 164.912 + 2 w0).
    let text = presets::find("paper-1").unwrap().text;
    let sets = [
        "cam.deformation_ratio=0.05".into(),
        "gears.tip_diameter_circular_mm=165.2".into(),
    ];
    let e = drive::load(text, &sets).unwrap_err();
    assert_eq!(e.key(), Some("cam.deformation_ratio"), "{e}");
    assert!(e.to_string().contains("no tooth contact"), "{e}");
}

#[test]
fn every_cam_shape_gives_an_interference() {
    for shape in ["four-force", "cos2", "ellipse"] {
        let d = preset("paper-1", &[&format!("cam.shape={shape}")]);
        let i = interference(&d).unwrap();
        assert!(i.value.is_finite(), "{shape}");
    }
    let d = preset(
        "paper-1",
        &["cam.shape=fourier", "cam.fourier=[{ n = 2, cos = 1.0 }]"],
    );
    let cos2 = preset("paper-1", &["cam.shape=cos2"]);
    let (a, b) = (
        interference(&d).unwrap().value,
        interference(&cos2).unwrap().value,
    );
    assert!((a - b).abs() < 1e-12, "fourier n=2 is cos2: {a} {b}");
}

#[test]
fn drive_file_reference_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/drive-file.md");
    let want = strainwave::drive::schema::reference_markdown();
    if std::env::var_os("UPDATE_DOCS").is_some() {
        std::fs::write(path, &want).unwrap();
    }
    let have = std::fs::read_to_string(path).unwrap_or_default();
    assert!(have == want, "docs/drive-file.md is stale: run `UPDATE_DOCS=1 cargo test -p strainwave --test geometry drive_file_reference_is_current`");
}

#[test]
fn shell_interference_reproduces_the_paper() {
    // Calibrated: the cup length is the least-squares fit to the paper's five
    // interferences (strainwave::fit::cup, examples/calibrate_cup.rs), with residuals
    // +0.0017 / +0.0018 mm for drive 1 at X_b = 3.95 / 3.99 and -0.0079 / -0.0062 /
    // +0.0219 mm for the ratio drives (which the paper says have "about the same").
    use strainwave::fit::cup;
    let at = |l: f64| {
        let r = cup::interferences(l, 15.0, &[]).unwrap();
        let cost: f64 = r
            .iter()
            .zip(&cup::TARGETS)
            .map(|(i, t)| (i - t.interference_mm).powi(2))
            .sum();
        (r, cost)
    };
    let default_length = strainwave::drive::DriveSpec::default().flexspline.length_mm;
    let (r, cost) = at(default_length);
    assert!((r[0] - 0.213).abs() < 0.002, "{r:?}");
    assert!((r[1] - 0.191).abs() < 0.002, "{r:?}");
    for i in &r[2..] {
        assert!((0.15..0.25).contains(i), "{r:?}");
    }
    // The default is the fit's minimum (to its rounding to 0.1 mm).
    assert!(cost < at(default_length - 0.3).1 && cost < at(default_length + 0.3).1);
}
