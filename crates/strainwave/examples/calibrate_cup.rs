//! Fits the cup to the paper's interferences (`strainwave::fit::cup`;
//! docs/calibration.md) and prints each fit and each drive's residual: first the cup
//! length and the ball-plane position together, then the length alone with the ball
//! plane at mid face (which is how the default `flexspline.length_mm` was calibrated:
//! the five interferences fix the coning, one combination of the two).
//! Run: `cargo run --release --example calibrate_cup -p strainwave [-- KEY=VALUE ...]`
//! (extra keys, e.g. `flexspline.model=semi-momentless`, set the structure calibrated).

use strainwave::fit::cup;

fn main() -> Result<(), strainwave::Error> {
    let extra: Vec<String> = std::env::args().skip(1).collect();
    for free in [[true, true], [true, false]] {
        println!(
            "== fitted: {}",
            if free[1] {
                "length and ball plane"
            } else {
                "length, ball plane at mid face (15 mm)"
            }
        );
        report(&cup::fit_cup([58.0, 15.0], free, &extra)?);
    }
    Ok(())
}

fn report(fit: &cup::CupFit) {
    let [(l0, l1), (z0, z1)] = fit.bounds_mm;
    let note = |k: usize| match (fit.at_bound[k], fit.standard_errors_mm[k]) {
        _ if !fit.free[k] => "held".to_string(),
        (true, _) => "at a bound".to_string(),
        (false, Some(se)) => format!("standard error {se:.3} mm"),
        (false, None) => "standard error not available".to_string(),
    };
    println!(
        "flexspline.length_mm = {:.3} (bounds {l0:.1} … {l1:.1}; {})",
        fit.length_mm,
        note(0)
    );
    println!(
        "flexspline.bearing_position_mm = {:.3} (bounds {z0:.1} … {z1:.1}; {})",
        fit.bearing_position_mm,
        note(1)
    );
    if let Some(rho) = fit.correlation {
        println!("correlation of the two: {rho:+.4}");
    }
    println!(
        "cost ½Σr² = {:.3e} mm², {} evaluations",
        fit.cost_mm2, fit.evaluations
    );
    println!(
        "{:<22} {:>10} {:>10} {:>11}",
        "drive", "paper, mm", "model, mm", "residual"
    );
    for r in &fit.residuals {
        println!(
            "{:<22} {:>10.4} {:>10.4} {:>+11.4}",
            r.drive, r.target_mm, r.model_mm, r.residual_mm
        );
    }
}
