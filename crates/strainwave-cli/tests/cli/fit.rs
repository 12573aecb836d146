//! `fit`: its errors name the line and the bound; a key is recovered.

use super::*;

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
