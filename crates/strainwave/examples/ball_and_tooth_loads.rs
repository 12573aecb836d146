//! Tutorial 3: ball and tooth loads at one generator position.
//!
//! Reads a TOML drive file and solves the loaded drive once, at one output torque and
//! one generator angle ([`Model::analyze`]). The [`Analysis`] it returns holds every
//! ball of the flexible bearing ([`Ball`]: angle, normal load, Hertz approach) and
//! every loaded tooth flank ([`Tooth`]: angle, resultant, line load along the face
//! width); this prints both, and the torque balance that checks them.
//!
//! Run: `cargo run --release -p strainwave --example ball_and_tooth_loads [-- DRIVE.toml]`
//! (about a second; default `examples/drives/paper-1.toml` at X_b = 4.306, as in
//! tutorial 1).

use strainwave::{Analysis, Drive, Model};

const DRIVE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/drives/paper-1.toml");

fn main() -> Result<(), strainwave::Error> {
    let drive = match std::env::args().nth(1) {
        Some(path) => Drive::from_path(path)?,
        None => Drive::from_path(DRIVE)?.with("gears.shift_circular", 4.306)?,
    };
    let (torque_nm, angle_deg) = (800.0, 0.0);
    let a: Analysis = Model::new(&drive)?.analyze(torque_nm, angle_deg)?;

    println!(
        "{torque_nm} N·m at generator angle {angle_deg}° ({})",
        drive.source()
    );
    println!("\nballs (angle from the major axis, normal load, Hertz approach):");
    for (j, ball) in a.balls.iter().enumerate().filter(|(_, b)| b.load_n > 0.0) {
        println!(
            "  ball {j:2}  {:8.2}°  {:8.1} N  {:6.2} µm",
            ball.angle_rad.to_degrees(),
            ball.load_n,
            ball.deflection_m * 1e6
        );
    }
    let unloaded = a.balls.iter().filter(|b| b.load_n <= 0.0).count();
    println!("  ({unloaded} of {} balls carry nothing)", a.balls.len());

    // The drive has two waves; the flanks of the one about the major axis (|angle| < 90°).
    println!(
        "\nloaded flanks of the wave at 0° (resultant; largest line load, where along the face):"
    );
    let loaded = || a.teeth.iter().filter(|t| t.force_n > 0.0);
    for t in loaded().filter(|t| t.angle_rad.abs() < std::f64::consts::FRAC_PI_2) {
        let (z, q) = t
            .z_m
            .iter()
            .zip(&t.load_n_per_m)
            .fold((0.0, 0.0), |m, (&z, &q)| if q > m.1 { (z, q) } else { m });
        println!(
            "  tooth {:3} {:>8}  {:7.2}°  {:7.1} N  {:6.1} N/mm at z = {:4.1} mm",
            t.index,
            t.flank,
            t.angle_rad.to_degrees(),
            t.force_n,
            q * 1e-3,
            z * 1e3
        );
    }
    let other = loaded().filter(|t| t.angle_rad.abs() >= std::f64::consts::FRAC_PI_2);
    println!(
        "  (and {} loaded flanks on the wave at 180°)",
        other.count()
    );
    println!(
        "\ntooth forces sum to {:.0} N; their torque {:.2} N·m balances M_c = {torque_nm} N·m",
        a.total_tooth_force_n, a.tooth_torque_nm
    );
    println!(
        "cam torque M_d = {:.3} N·m here (virtual work asks {:.3} N·m of its mean over the angle)",
        a.driving_torque_nm, a.virtual_work_torque_nm
    );
    Ok(())
}
