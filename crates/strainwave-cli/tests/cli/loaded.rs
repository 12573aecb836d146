//! The loaded drive's commands: `analyze`, `efficiency`, `sweep`, `stiffness`.

use super::*;

#[test]
fn analyze_json_has_the_issue_keys_and_writes_the_plots() {
    let dir = std::env::temp_dir().join(format!("sw-analyze-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    let mut args = vec![
        "analyze",
        "--preset",
        "paper-1",
        "--torque",
        "400",
        "--angle-deg",
        "1",
        "--json",
        "--branches",
        "--plot",
        d,
    ];
    args.extend(FAST);
    let v = json(&args);
    let b = &v["branches"];
    assert!(b["bistable"].is_boolean() && b["step_deg"].as_f64() == Some(0.01));
    for start in ["cold", "warm"] {
        assert!(b[start]["driving_torque_nm"].is_number() && b[start]["potential_j"].is_number());
    }
    assert_eq!(b["cold"]["driving_torque_nm"], v["driving_torque_nm"]);
    for k in [
        "driving_torque_nm",
        "driving_torque_virtual_work_nm",
        "windup_deg",
        "bore_contact",
        "contact_zone_deg",
    ] {
        assert!(!v[k].is_null(), "{k} missing");
    }
    assert!((v["driving_torque_virtual_work_nm"].as_f64().unwrap() - 400.0 / 98.0).abs() < 1e-9);
    let ball = &v["balls"][0];
    assert!(
        ball["angle_deg"].is_number()
            && ball["load_n"].is_number()
            && ball["deflection_um"].is_number()
    );
    let tooth = &v["teeth"][0];
    for k in ["index", "angle_deg", "flank", "samples"] {
        assert!(!tooth[k].is_null(), "teeth[0].{k} missing");
    }
    assert!(
        tooth["samples"][0]["z_mm"].is_number() && tooth["samples"][0]["load_n_per_mm"].is_number()
    );
    for k in ["method", "iterations", "residual"] {
        assert!(!v["solver"][k].is_null(), "solver.{k} missing");
    }
    // Paper-1 (156 and 158 teeth, 24 balls) has the half turn: its model resolves the
    // even harmonics.
    assert_eq!(v["solver"]["harmonics_resolved"], "even");
    let overrides = v["drive"]["overrides"].as_array().unwrap();
    assert!(
        overrides.iter().any(|o| o == "load.output_torque_nm=400.0"),
        "{overrides:?}"
    );
    for f in [
        "ball-loads.svg",
        "tooth-load-map.svg",
        "deformed.svg",
        "bore-pressure.svg",
    ] {
        assert!(dir.join(f).is_file(), "{f} not written");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn efficiency_json_has_the_issue_keys() {
    let mut args = vec!["efficiency", "--preset", "paper-1", "--json"];
    args.extend(FAST);
    let v = json(&args);
    for k in [
        "eta_generator",
        "eta_mesh",
        "eta_total",
        "loss_bearing_nm",
        "loss_mesh_nm",
    ] {
        let x = v[k].as_f64().unwrap_or(f64::NAN);
        assert!(x.is_finite() && x >= 0.0, "{k} = {x}");
    }
    assert_eq!(v["eta_generator_ripple"].as_array().map(Vec::len), Some(2));
    let (h, m, t) = (
        v["eta_generator"].as_f64().unwrap(),
        v["eta_mesh"].as_f64().unwrap(),
        v["eta_total"].as_f64().unwrap(),
    );
    assert!((h * m - t).abs() < 1e-12);
}

#[test]
fn sweep_writes_tidy_csv_named_by_dotted_keys() {
    let dir = std::env::temp_dir().join(format!("sw-sweep-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    let mut args = vec![
        "sweep",
        "--preset",
        "paper-1",
        "--vary",
        "load.output_torque_nm=300,600",
        "--out",
        d,
        "--threads",
        "2",
    ];
    args.extend(FAST);
    sw().args(&args).assert().success();
    let csv = std::fs::read_to_string(dir.join("sweep.csv")).unwrap();
    let mut lines = csv.lines();
    let header = lines.next().unwrap();
    assert!(
        header.starts_with("load.output_torque_nm,shift_circular,interference_mm,eta_generator"),
        "{header}"
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 2);
    assert!(
        rows[0].starts_with("300")
            && rows[1].starts_with("600")
            && rows.iter().all(|r| r.ends_with(",ok"))
    );
    assert!(dir.join("sweep.svg").is_file());
    // One thread gives the same rows.
    let mut one = args.clone();
    let n = one.len();
    one[n - FAST.len() - 1] = "1";
    sw().args(&one).assert().success();
    assert_eq!(std::fs::read_to_string(dir.join("sweep.csv")).unwrap(), csv);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Two load curves whose drives are the same (β = 30 and 30.0) are solved once: the
/// report says so, and the second curve's rows are the first one's under its own name.
#[test]
fn a_sweep_solves_equal_curves_once() {
    let dir = std::env::temp_dir().join(format!("sw-equal-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    let mut args = vec![
        "sweep",
        "--preset",
        "paper-1",
        "--vary",
        "cam.beta_deg=30,30.0",
        "--vary",
        "load.output_torque_nm=300",
        "--out",
        d,
    ];
    args.extend(FAST);
    let out = sw().args(&args).output().unwrap();
    assert!(out.status.success());
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert!(stdout.contains("1 copied from an equal curve"), "{stdout}");
    let csv = std::fs::read_to_string(dir.join("sweep.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), 2, "{csv}");
    let rest = |r: &str| r.split_once(',').unwrap().1.to_string();
    assert!(
        rows[0].starts_with("30,") && rows[1].starts_with("30.0,"),
        "{csv}"
    );
    assert_eq!(rest(rows[0]), rest(rows[1]));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_sweep_and_load_arguments_are_named() {
    sw().args([
        "sweep",
        "--preset",
        "paper-1",
        "--vary",
        "gears.shift_circular=3:1:1",
    ])
    .assert()
    .failure()
    .stderr(predicate::str::contains("--vary"));
    sw().args([
        "sweep",
        "--preset",
        "paper-1",
        "--vary",
        "gears.no_such_key=1,2",
    ])
    .assert()
    .failure()
    .stderr(predicate::str::contains("no_such_key"));
    sw().args(["analyze", "--preset", "paper-1", "--torque", "-5"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("--torque"));
}

#[test]
fn stiffness_windup_grows_with_torque() {
    let mut args = vec![
        "stiffness",
        "--preset",
        "paper-1",
        "--max-torque",
        "800",
        "--steps",
        "2",
        "--json",
    ];
    args.extend(FAST);
    let v = json(&args);
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), 3);
    let w: Vec<f64> = pts
        .iter()
        .map(|p| p["windup_deg"].as_f64().unwrap())
        .collect();
    // No torque, no windup: the two flanks are mirror images. The solve settles the
    // gaps to 1 nm, i.e. the windup to ≈ 1 nm / R ≈ 7·10⁻⁷° — the bound is far inside.
    assert!(
        w[0].abs() < 1e-6 * w[1] && w[1] > 0.0 && w[2] > w[1],
        "{w:?}"
    );
    assert!(pts[0]["secant_stiffness_nm_per_arcmin"].is_null());
    assert!(pts[2]["secant_stiffness_nm_per_arcmin"].as_f64().unwrap() > 0.0);
}

/// A sweep with a point that cannot converge (a contact tolerance of 10⁻¹⁵ holds
/// unloaded but not loaded): the point is marked failed with the generator angle and
/// the residual, the next point is solved, every output is written and the exit code
/// is 3.
#[test]
fn a_point_that_cannot_converge_is_marked_failed_and_the_sweep_goes_on() {
    let dir = std::env::temp_dir().join(format!("sw-sweep-fail-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    let mut args = vec![
        "sweep",
        "--preset",
        "paper-1",
        "--vary",
        "numerics.tolerance=1e-15,1e-10",
        // One row across the bearing width on the semi-momentless shell: with three,
        // or on the shell of revolution, the unloaded drive stalls at 2-4e-15 as well
        // (the point must fail loaded, not before).
        "--set",
        "numerics.bore_width_hats=1",
        "--set",
        "flexspline.model=semi-momentless",
        "--out",
        d,
    ];
    args.extend(FAST);
    let out = sw().args(&args).assert().code(3);
    let stdout = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    let stderr = String::from_utf8(out.get_output().stderr.clone()).unwrap();
    assert!(
        stdout.contains("2 points of preset paper-1, 1 failed"),
        "{stdout}"
    );
    assert!(stderr.contains("1 of 2 points failed"), "{stderr}");
    let csv = std::fs::read_to_string(dir.join("sweep.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), 2, "{csv}");
    assert!(
        rows[0].starts_with("1e-15,")
            && rows[0].contains("did not solve at generator angle")
            && rows[0].contains("residual"),
        "{}",
        rows[0]
    );
    assert!(rows[1].ends_with(",ok"), "{}", rows[1]);
    assert!(dir.join("sweep.svg").is_file());
    let _ = std::fs::remove_dir_all(&dir);
}
