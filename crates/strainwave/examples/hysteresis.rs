//! Is the loaded drive's quasi-static path reversible? A continuation in the generator
//! angle from ψ₁ to ψ₂ and back, each solve warm-started from the last, at a fixed
//! output torque. For each segment the cam's work (trapezoidal M_d Δψ) is set against
//! the output work M_c (2Δψ/Z_g − Δθ) and the change of stored energy ΔE; on a
//! conservative path without snap-through the sum over the loop vanishes and the two
//! passes give the same state at each angle. Run:
//! `cargo run --release -p strainwave --example hysteresis -- PRESET TORQUE_NM ψ1 ψ2 STEPS [KEY=VALUE ...]`
//! (angles in degrees).

use strainwave::analysis::loaded::{LoadedModel, LoadedState};

fn main() -> Result<(), strainwave::Error> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let preset = args.first().map_or("paper-1", String::as_str);
    let number =
        |i: usize, default: f64| args.get(i).and_then(|a| a.parse().ok()).unwrap_or(default);
    let (torque, from, to) = (number(1, 800.0), number(2, 1.0), number(3, 2.0));
    let steps = number(4, 20.0).max(1.0) as usize;
    let sets: Vec<String> = args.iter().skip(5).cloned().collect();
    let d = strainwave::presets::find(preset)?.load(&sets)?.drive;
    let model = LoadedModel::new(&d)?;
    let zg = d.gears.teeth_flexspline as f64;
    println!("{preset} at {torque} N·m, ψ {from}° → {to}° → {from}° in {steps} steps {sets:?}");
    let angles: Vec<f64> = (0..=steps)
        .map(|i| (from + (to - from) * i as f64 / steps as f64).to_radians())
        .collect();
    let mut forward: Vec<LoadedState> = Vec::with_capacity(steps + 1);
    for &psi in &angles {
        let st = model.solve(psi, torque, forward.last())?;
        forward.push(st);
    }
    let mut backward: Vec<LoadedState> = Vec::with_capacity(steps + 1);
    for &psi in angles.iter().rev() {
        let start = backward.last().or(forward.last());
        let st = model.solve(psi, torque, start)?;
        backward.push(st);
    }
    backward.reverse();
    // Work balance of one segment from state a to state b: cam work − output work − ΔE.
    let miss = |a: &LoadedState, b: &LoadedState| {
        let dpsi = b.psi - a.psi;
        0.5 * (a.driving_torque + b.driving_torque) * dpsi
            - torque * (2.0 * dpsi / zg - (b.windup - a.windup))
            - (b.energy - a.energy)
    };
    println!("ψ, deg   M_d fwd / back, N·m   E fwd − back, mJ   windup fwd − back, µrad");
    for (f, b) in forward.iter().zip(&backward) {
        println!(
            "{:7.3}  {:9.4} / {:9.4}   {:+10.4}   {:+10.4}",
            f.psi.to_degrees(),
            f.driving_torque,
            b.driving_torque,
            1e3 * (f.energy - b.energy),
            1e6 * (f.windup - b.windup)
        );
    }
    let out_work = torque * 2.0 * (angles[steps] - angles[0]) / zg;
    let fwd: f64 = forward.windows(2).map(|w| miss(&w[0], &w[1])).sum();
    let back: f64 = backward.windows(2).map(|w| miss(&w[1], &w[0])).sum();
    println!(
        "work balance (cam − output − ΔE), mJ: forward {:+.4}, backward {:+.4}, loop {:+.4}; \
         output work over the range {:.4} mJ",
        1e3 * fwd,
        1e3 * back,
        1e3 * (fwd + back),
        1e3 * out_work
    );
    let worst = forward
        .windows(2)
        .map(|w| (w[0].psi.to_degrees(), 1e3 * miss(&w[0], &w[1])))
        .fold(
            (0.0, 0.0),
            |m: (f64, f64), x| if x.1.abs() > m.1.abs() { x } else { m },
        );
    println!(
        "largest forward segment miss {:+.4} mJ from ψ = {:.3}°",
        worst.1, worst.0
    );
    Ok(())
}
