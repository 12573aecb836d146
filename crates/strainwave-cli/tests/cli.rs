//! The command line as a user meets it: exit codes, messages that name the key,
//! JSON keys the checks rely on.

use assert_cmd::Command;
use predicates::prelude::*;

fn sw() -> Command {
    Command::cargo_bin("strainwave").expect("binary")
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = sw()
        .args(args)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    serde_json::from_slice(&out).expect("JSON on stdout")
}

#[test]
fn version_and_presets() {
    sw().arg("--version")
        .assert()
        .success()
        .stdout(predicate::str::contains("strainwave"));
    let out = sw().arg("presets").assert().success();
    let text = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    for p in ["paper-1", "paper-2", "ratio-69", "ratio-99", "ratio-129"] {
        assert!(text.contains(p), "{p} missing from {text}");
    }
}

#[test]
fn geometry_json_has_the_documented_keys() {
    let v = json(&["geometry", "--preset", "paper-1", "--json"]);
    assert_eq!(v["gear_ratio"], -98.0);
    assert!(v["interference_mm"].is_number());
    for k in ["pitch", "base", "tip", "root", "bore"] {
        assert!(
            v["flexspline"][format!("{k}_diameter_mm")].is_number(),
            "flexspline.{k}"
        );
    }
    for k in ["pitch", "base", "tip", "root"] {
        assert!(
            v["circular_spline"][format!("{k}_diameter_mm")].is_number(),
            "circular_spline.{k}"
        );
    }
    let bore = v["flexspline"]["bore_diameter_mm"].as_f64().unwrap();
    assert!((bore - 155.0).abs() < 0.01);
    assert!(v["drive"]["defaults_used"]
        .as_array()
        .unwrap()
        .iter()
        .any(|k| k == "bearing.ball_count"));
    assert!(!v["gap_table"]["teeth"].as_array().unwrap().is_empty());
}

#[test]
fn set_overrides_apply_and_bare_words_are_strings() {
    let a = json(&["geometry", "--preset", "paper-1", "--json"]);
    let b = json(&[
        "geometry",
        "--preset",
        "paper-1",
        "--json",
        "--set",
        "gears.shift_circular=3.99",
    ]);
    let d = a["interference_mm"].as_f64().unwrap() - b["interference_mm"].as_f64().unwrap();
    assert!((d - 0.0219).abs() < 2e-4, "{d}");
    sw().args(["geometry", "--preset", "paper-1", "--set", "cam.shape=cos2"])
        .assert()
        .success();
}

#[test]
fn printed_preset_round_trips_through_a_file() {
    let text = sw()
        .args(["preset", "paper-2"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let dir = std::env::temp_dir().join(format!("strainwave-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("paper-2.toml");
    std::fs::write(&path, &text).unwrap();
    let from_file = json(&["geometry", path.to_str().unwrap(), "--json"]);
    let from_preset = json(&["geometry", "--preset", "paper-2", "--json"]);
    assert_eq!(from_file["interference_mm"], from_preset["interference_mm"]);
    assert_eq!(from_file["flexspline"], from_preset["flexspline"]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn calibrate_finds_a_shift_that_reproduces_the_target() {
    // The paper: 0.191 mm at X_b = 3.99. The cup length is the least-squares fit to
    // five interferences (docs/calibration.md), whose residual here is +0.0018 mm, so
    // 0.191 mm comes at X_b ≈ 3.9933.
    let v = json(&[
        "calibrate",
        "--preset",
        "paper-1",
        "--interference-mm",
        "0.191",
        "--json",
    ]);
    assert!((v["interference_mm"].as_f64().unwrap() - 0.191).abs() < 1e-4);
    let x = v["shift_circular"].as_f64().unwrap();
    assert!((x - 3.99).abs() < 0.004, "{x}");
    sw().args([
        "calibrate",
        "--preset",
        "paper-1",
        "--interference-mm",
        "5",
        "--min-shift",
        "3.9",
        "--max-shift",
        "4.0",
    ])
    .assert()
    .failure()
    .stderr(predicate::str::contains("no circular-spline shift"));
}

#[test]
fn bad_input_exits_non_zero_and_names_the_key() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["--set", "gears.teeth_circular=200"],
            "gears.teeth_circular",
        ),
        (&["--set", "gears.module_mm=-0.8"], "gears.module_mm"),
        (
            &["--set", "gears.shift_circular=nan"],
            "gears.shift_circular",
        ),
        (&["--set", "gears.modul_mm=1"], "gears.modul_mm"),
        (&["--set", "cam.shape=square"], "square"),
    ];
    for (extra, needle) in cases {
        let mut args = vec!["geometry", "--preset", "paper-1"];
        args.extend_from_slice(extra);
        sw().args(&args)
            .assert()
            .failure()
            .stderr(predicate::str::contains(*needle))
            .stderr(predicate::str::contains("panicked").not());
    }
    sw().args(["geometry", "--preset", "paper1"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("paper-1"));
    sw().args(["geometry"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("no drive given"));
}

#[test]
fn bad_file_points_at_the_line() {
    let dir = std::env::temp_dir().join(format!("strainwave-cli-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.toml");
    std::fs::write(
        &path,
        "[gears]\nmodule_mm = 0.8\nteeth_flexspline = 196\nteeth_circular = 199\n",
    )
    .unwrap();
    sw().args(["geometry", path.to_str().unwrap()])
        .assert()
        .failure()
        .stderr(predicate::str::contains("teeth_circular = 199"))
        .stderr(predicate::str::contains("Z_b = Z_g + 2"));
    std::fs::write(&path, "[gears]\nmodule_mm = 0.8\nunknown_key = 1\n").unwrap();
    sw().args(["geometry", path.to_str().unwrap()])
        .assert()
        .failure()
        .stderr(predicate::str::contains("unknown_key"));
    sw().args(["geometry", dir.join("missing.toml").to_str().unwrap()])
        .assert()
        .failure()
        .stderr(predicate::str::contains("cannot read drive file"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn deform_json_has_the_documented_keys_and_plots_are_written() {
    let dir = std::env::temp_dir().join(format!("strainwave-cli-deform-{}", std::process::id()));
    let v = json(&[
        "deform",
        "--preset",
        "paper-1",
        "--json",
        "--set",
        "numerics.harmonics=64",
        "--plot",
        dir.to_str().unwrap(),
    ]);
    let cam = v["cam_profile"].as_array().unwrap();
    assert!(cam[0]["angle_deg"].is_number() && cam[0]["radial_deviation_mm"].is_number());
    let s = &v["sections"].as_array().unwrap()[0];
    assert!(s["z_mm"].is_number());
    for k in ["angle_deg", "w_mm", "v_mm", "u_mm"] {
        assert!(s["samples"][0][k].is_number(), "sections.samples.{k}");
    }
    let balls = v["balls"].as_array().unwrap();
    assert_eq!(balls.len(), 24);
    for k in ["angle_deg", "load_n", "deflection_um"] {
        assert!(balls[0][k].is_number(), "balls.{k}");
    }
    assert!(v["bore_contact"][0]["pressure_n_per_mm"].is_number());
    assert!((v["interference_mm"].as_f64().unwrap() - 0.213).abs() < 0.002);
    for f in ["deformed.svg", "ball-loads.svg", "bore-pressure.svg"] {
        let text = std::fs::read_to_string(dir.join(f)).unwrap();
        assert!(
            text.starts_with("<svg") && text.trim_end().ends_with("</svg>"),
            "{f}"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
    sw().args(["deform", "--preset", "paper-1", "--step-deg", "0"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("--step-deg"));
}

/// Fast loaded-drive overrides: reduced resolution, interference removed.
/// Reduced resolution for the commands (the warm chain, `branch_steps` 0: these test
/// the command line, not the branch rule).
const FAST: [&str; 10] = [
    "--set",
    "numerics.harmonics=48",
    "--set",
    "numerics.bore_hats=48",
    "--set",
    "gears.shift_circular=4.34",
    "--set",
    "numerics.generator_positions=2",
    "--set",
    "numerics.branch_steps=0",
];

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

/// A small xorshift generator seeded from the clock; the seed is printed.
struct Rng(u64);

impl Rng {
    fn new() -> Rng {
        let seed = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(1, |d| d.as_nanos() as u64)
            | 1;
        eprintln!("kill delays from seed {seed}");
        Rng(seed)
    }

    /// Uniform in [0, 1).
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Checks that every file under an output folder is whole: each CSV equal to the
/// uninterrupted run's (`reference`, by name), SVG and HTML complete, each kept curve
/// a TOML file with its rows, nothing else but temporaries. Returns the number of
/// kept curves.
fn assert_whole(dir: &std::path::Path, reference: &std::path::Path) -> usize {
    let mut kept = 0;
    let Ok(entries) = std::fs::read_dir(dir) else {
        return 0;
    };
    for e in entries.flatten() {
        let path = e.path();
        let name = e.file_name().to_string_lossy().into_owned();
        if name.starts_with('.') && name.contains(".tmp-") {
            continue; // a temporary a killed run left: hidden, and removed by the next run
        }
        if name == ".checkpoints" {
            for c in std::fs::read_dir(&path).unwrap().flatten() {
                let cname = c.file_name().to_string_lossy().into_owned();
                if cname.starts_with('.') && cname.contains(".tmp-") {
                    continue;
                }
                let text = std::fs::read_to_string(c.path()).unwrap();
                let t: toml::Table = toml::from_str(&text)
                    .unwrap_or_else(|e| panic!("kept curve {cname} is not whole: {e}"));
                assert!(
                    t["rows"].as_array().is_some_and(|r| !r.is_empty()),
                    "{cname}"
                );
                kept += 1;
            }
            continue;
        }
        let bytes = std::fs::read(&path).unwrap();
        let text = String::from_utf8(bytes).unwrap();
        if name.ends_with(".csv") {
            let want = std::fs::read_to_string(reference.join(&name)).unwrap();
            assert_eq!(text, want, "{name} differs from the uninterrupted run's");
        } else if name.ends_with(".svg") {
            assert!(
                text.starts_with("<svg") && text.trim_end().ends_with("</svg>"),
                "{name} is cut"
            );
        } else if name.ends_with(".html") {
            assert!(text.trim_end().ends_with("</html>"), "{name} is cut");
        } else {
            panic!("unexpected file {name} in the output folder");
        }
    }
    kept
}

/// Runs `args` (with `--out DIR` last) into `reference` on one thread, then into
/// another folder on two threads, killed `kills` times at random moments up to the
/// reference run's duration, each run resuming the last; after each kill every file
/// is whole. The last run completes: the same CSV bytes as the reference (so also the
/// same with one and two threads), the kept curves resumed and then removed.
fn kill_and_resume(args: &[&str], name: &str, kills: usize) {
    let base = std::env::temp_dir().join(format!("sw-kill-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    let (reference, killed) = (base.join("reference"), base.join("killed"));
    let run = |out: &std::path::Path, threads: &str| {
        let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_strainwave"));
        c.args(args)
            .args(["--out", out.to_str().unwrap(), "--threads", threads])
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::null());
        c
    };
    let started = std::time::Instant::now();
    let status = run(&reference, "1").status().unwrap();
    assert!(status.success(), "the reference run failed: {status}");
    let duration = started.elapsed();
    let mut rng = Rng::new();
    for _ in 0..kills {
        let mut child = run(&killed, "2").arg("--resume").spawn().unwrap();
        let delay = duration.mul_f64(rng.next());
        std::thread::sleep(delay);
        let _ = child.kill();
        child.wait().unwrap();
        assert_whole(&killed, &reference);
    }
    let kept = assert_whole(&killed, &reference);
    let out = run(&killed, "2").arg("--resume").output().unwrap();
    assert!(out.status.success(), "the resumed run failed");
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert_eq!(assert_whole(&killed, &reference), 0, "checkpoints left");
    for e in std::fs::read_dir(&reference).unwrap().flatten() {
        let n = e.file_name().to_string_lossy().into_owned();
        if n.ends_with(".csv") {
            let a = std::fs::read(e.path()).unwrap();
            let b = std::fs::read(killed.join(&n)).unwrap();
            assert_eq!(
                a, b,
                "{n}: the resumed two-thread run differs from one thread"
            );
        }
    }
    let leftovers: Vec<String> = std::fs::read_dir(&killed)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
    // Each kept curve of the last killed run was taken up, not solved again.
    let resumed: usize = stdout
        .split(" resumed")
        .next()
        .and_then(|s| s.rsplit([' ', '(']).next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no resumed count in {stdout}"));
    assert!(
        resumed >= kept,
        "{resumed} points resumed, {kept} curves kept: {stdout}"
    );
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn a_killed_sweep_leaves_whole_files_and_resumes_to_the_same_bytes() {
    let mut args = vec![
        "sweep",
        "--preset",
        "paper-1",
        "--vary",
        "gears.shift_circular=4.34,4.38",
        "--vary",
        "load.output_torque_nm=300,600",
    ];
    args.extend(FAST);
    args.extend(["--set", "numerics.face_hats=4"]);
    kill_and_resume(&args, "sweep", 3);
}

/// The same for the quick study (issue: interrupted `reproduce`; one and two threads
/// give the same CSV bytes). A few minutes in a debug build.
#[test]
#[ignore]
fn a_killed_quick_reproduce_leaves_whole_files_and_resumes_to_the_same_bytes() {
    kill_and_resume(&["reproduce", "--quick"], "reproduce", 3);
}

#[test]
fn shell_response_json_has_the_issue_keys() {
    let v = json(&[
        "shell-response",
        "--preset",
        "paper-1",
        "--load-n",
        "1000",
        "--arc-deg",
        "10",
        "--ball-plane",
        "held",
        "--bare-rim",
        "--set",
        "flexspline.model=revolution",
        "--json",
    ]);
    assert_eq!(v["deformation_model"], "revolution");
    assert_eq!(v["bare_rim"], true);
    let samples = v["samples"].as_array().unwrap();
    assert!(samples.len() > 50);
    assert_eq!(samples[0]["z_mm"].as_f64().unwrap(), 0.0);
    assert!(
        samples[0]["w_mm"].as_f64().unwrap() < 0.0,
        "inward is negative"
    );
    let k = v["front_face_stiffness_n_per_mm"].as_f64().unwrap();
    assert!((k - 1000.0 / samples[0]["w_mm"].as_f64().unwrap().abs()).abs() < 1e-6 * k);
    // A bad arc names the flag; a plate diaphragm on the semi-momentless shell is
    // refused by key.
    let refused = |extra: &[&str], names: &str| {
        let mut args = vec!["shell-response", "--preset", "paper-1", "--load-n", "1000"];
        args.extend(extra);
        sw().args(&args)
            .assert()
            .failure()
            .stderr(predicate::str::contains(names));
    };
    refused(&["--arc-deg", "120"], "--arc-deg");
    refused(
        &[
            "--arc-deg",
            "10",
            "--set",
            "flexspline.diaphragm=plate",
            "--set",
            "flexspline.model=semi-momentless",
        ],
        "flexspline.diaphragm",
    );
}

/// Reduced resolution for the fit tests (X_b = 4.34: almost no interference, fast).
const FIT_RESOLUTION: &[&str] = &[
    "--set",
    "numerics.harmonics=32",
    "--set",
    "numerics.bore_hats=32",
    "--set",
    "numerics.face_hats=4",
    "--set",
    "numerics.generator_positions=2",
    "--set",
    "numerics.branch_steps=0",
    "--set",
    "gears.shift_circular=4.34",
];

#[test]
fn fit_names_the_bad_line_of_the_points_file_and_the_bad_bound() {
    let dir = std::env::temp_dir().join(format!("strainwave-cli-fit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let data = dir.join("rig.csv");
    let fit = |data: &std::path::Path, free: &str| {
        let mut c = sw();
        c.args(["fit", "--preset", "paper-1", "--data"])
            .arg(data)
            .args(["--free", free]);
        c.assert().failure()
    };
    let free = "mesh.friction_coefficient=0.02:0.2";
    for (text, want) in [
        (
            "# rig 2\noutput_torque_nm,eta_mesh\n400,0.87\n1200,0.88,1\n",
            "line 4: 3 fields, but",
        ),
        ("output_torque_nm,eta_mesh\n400,0,87\n", "line 2: 3 fields"),
        (
            "output_torque_nm,eta_mesh\n400,O.87\n",
            "`eta_mesh` is `O.87`",
        ),
        (
            "output_torque_nm,eta_mesh,weight\n400,0.87,-2\n",
            "`weight` is -2",
        ),
        ("torque,eta_mesh\n400,0.87\n", "unknown column `torque`"),
        ("output_torque_nm,weight\n400,1\n", "no measured column"),
    ] {
        std::fs::write(&data, text).unwrap();
        fit(&data, free)
            .stderr(predicate::str::contains(want))
            .stderr(predicate::str::contains("panicked").not());
    }
    sw().args(["fit", "--preset", "paper-1", "--data"])
        .arg(dir.join("missing.csv"))
        .args(["--free", free])
        .assert()
        .failure()
        .stderr(predicate::str::contains("cannot read points file"));
    std::fs::write(&data, "output_torque_nm,eta_generator\n800,0.97\n").unwrap();
    for (free, want) in [
        (
            "bearing.groove_ratio_inner=0.45:0.53",
            "the lower bound 0.45 is outside",
        ),
        ("mesh.fricton=0:0.5", "`mesh.fricton`: unknown key"),
        ("mesh.friction_coefficient=0.2:0.1", "is empty"),
        ("bearing.ball_count=10:30", "is not a real number"),
    ] {
        fit(&data, free).stderr(predicate::str::contains(want));
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn fit_recovers_one_key_writes_json_and_a_drive_file_that_loads() {
    // η_H of the model at k = 1.2e-9 m³; fitted from the preset's 8.3e-10.
    let k = 1.2e-9;
    let mut args: Vec<&str> = vec!["efficiency", "--preset", "paper-1", "--json"];
    args.extend_from_slice(FIT_RESOLUTION);
    let set = format!("bearing.rolling_resistance_k={k}");
    args.extend_from_slice(&["--set", &set, "--torque", "800"]);
    let eta = json(&args)["eta_generator"].as_f64().unwrap();
    let dir = std::env::temp_dir().join(format!("strainwave-cli-fit1-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let data = dir.join("rig.csv");
    std::fs::write(
        &data,
        format!("output_torque_nm,eta_generator\n800,{eta:?}\n"),
    )
    .unwrap();
    let out = dir.join("fitted.toml");
    let mut args: Vec<&str> = vec!["fit", "--preset", "paper-1", "--json"];
    args.extend_from_slice(FIT_RESOLUTION);
    let (d, o) = (data.to_str().unwrap(), out.to_str().unwrap());
    args.extend_from_slice(&[
        "--data",
        d,
        "--free",
        "bearing.rolling_resistance_k=1e-10:3e-9",
        "--out",
        o,
    ]);
    let v = json(&args);
    let got = v["fitted"]["bearing.rolling_resistance_k"]
        .as_f64()
        .unwrap();
    assert!((got / k - 1.0).abs() < 1e-4, "fitted {got}, true {k}");
    assert!(v["cost"].as_f64().unwrap() < 1e-12, "{v}");
    assert_eq!(v["converged"], true, "{v}");
    let p = &v["points"][0];
    assert_eq!(p["output_torque_nm"], 800.0);
    assert_eq!(p["measured"].as_f64(), Some(eta));
    let (m, r) = (
        p["model"].as_f64().unwrap(),
        p["residual"].as_f64().unwrap(),
    );
    assert!((r - (m - eta)).abs() < 1e-15, "{r} against {m} - {eta}");
    // More rolling resistance, lower η_H.
    assert!(
        p["sensitivities"]["bearing.rolling_resistance_k"]
            .as_f64()
            .unwrap()
            < 0.0
    );
    // The written drive loads and holds the fitted value and the overrides.
    let text = std::fs::read_to_string(&out).unwrap();
    let table: toml::Table = toml::from_str(&text).unwrap();
    let written = table["bearing"]["rolling_resistance_k"].as_float().unwrap();
    assert!(
        (written / got - 1.0).abs() < 1e-12,
        "{written} against {got}"
    );
    let g = json(&["geometry", o, "--json"]);
    assert!(g["interference_mm"].is_number());
    assert!(text.contains("shift_circular = 4.34"));
    std::fs::remove_dir_all(&dir).ok();
}
