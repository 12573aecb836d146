//! Presets, geometry, overrides, bad input, `deform` and the shell response.

use super::*;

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
