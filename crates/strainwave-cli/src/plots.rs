//! Plots and tables that several commands share: ball loads around the bearing and the
//! bore pressure.

use strainwave_report::{Plot, Series};

/// Ball loads (N) at their angles (rad) from the major axis, as an SVG plot.
pub fn ball_loads_svg(title: &str, angles: &[f64], loads: &[f64]) -> miette::Result<String> {
    let mut balls: Vec<(f64, f64)> = angles
        .iter()
        .zip(loads)
        .map(|(t, p)| (t.to_degrees().rem_euclid(360.0), *p))
        .collect();
    balls.sort_by(|a, b| a.0.total_cmp(&b.0));
    Plot::new(title, "angle from the major axis, deg", "ball load, N")
        .svg(&[Series::marked("ball load", balls)])
        .map_err(|e| miette::miette!("{e}"))
}

/// Bore line pressure (N/m) at the hats (rad), as an SVG plot in N/mm.
pub fn bore_pressure_svg(angles: &[f64], pressure: &[f64]) -> miette::Result<String> {
    let bore: Vec<(f64, f64)> = angles
        .iter()
        .zip(pressure)
        .map(|(t, p)| (t.to_degrees(), p * 1e-3))
        .collect();
    Plot::new(
        "Outer ring on the flexspline bore",
        "angle from the major axis, deg",
        "line pressure, N/mm",
    )
    .svg(&[Series::marked("bore pressure", bore)])
    .map_err(|e| miette::miette!("{e}"))
}

/// The ball table of a text report: angle, load and Hertz approach of each ball.
pub fn ball_table(out: &mut String, angles: &[f64], loads: &[f64], approach: &[f64]) {
    outln!(
        out,
        "{:>9} {:>10} {:>12}",
        "ball at°",
        "load, N",
        "approach, µm"
    );
    for ((t, p), d) in angles.iter().zip(loads).zip(approach) {
        outln!(
            out,
            "{:>9.2} {:>10.2} {:>12.3}",
            t.to_degrees().rem_euclid(360.0),
            p,
            d * 1e6
        );
    }
}
