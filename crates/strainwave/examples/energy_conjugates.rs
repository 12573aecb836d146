//! Energy conjugates of the loaded solve at one generator angle: for a conservative
//! model dE/dM_c = M_c dθ/dM_c (output torque varied by ±1 N·m) and
//! dE/dA = Σ P_j f(θ_j) + M_c dθ/dA (cam amplitude varied by ±10⁻⁵), each from two
//! neighbouring solves started from the middle one (docs/loaded.md). Run:
//! `cargo run --release -p strainwave --example energy_conjugates -- PRESET TORQUE_NM ψ_DEG [KEY=VALUE ...]`.
use strainwave::analysis::loaded::LoadedModel;
fn main() -> Result<(), strainwave::Error> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let preset = args.first().map_or("paper-1", String::as_str);
    let torque: f64 = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(800.0);
    let psi: f64 = args
        .get(2)
        .and_then(|a| a.parse::<f64>().ok())
        .unwrap_or(1.5)
        .to_radians();
    let sets: Vec<String> = args.iter().skip(3).cloned().collect();
    let d = strainwave::presets::find(preset)?.load(&sets)?.drive;
    let model = LoadedModel::new(&d)?;
    let mid = model.solve(psi, torque, None)?;
    // Torque: dE/dM = M dθ/dM for a conservative model.
    let h: f64 = std::env::var("SW_H")
        .ok()
        .and_then(|x| x.parse().ok())
        .unwrap_or(1.0);
    let a = model.solve(psi, torque - h, Some(&mid))?;
    let b = model.solve(psi, torque + h, Some(&mid))?;
    println!(
        "torque: dE/dM = {:.6e}  M dθ/dM = {:.6e}",
        (b.energy - a.energy) / (2.0 * h),
        torque * (b.windup - a.windup) / (2.0 * h)
    );
    // Cam amplitude: dE/dA + M_c dθ/dA·(sign) = Σ P f(θ_j).
    let mut ma = model.clone();
    let amp = model.cam_amplitude;
    let ha = amp * 1e-5;
    ma.cam_amplitude = amp - ha;
    let a = ma.solve(psi, torque, Some(&mid))?;
    ma.cam_amplitude = amp + ha;
    let b = ma.solve(psi, torque, Some(&mid))?;
    let gen = &model.generator;
    let conj: f64 = mid
        .ball_angles
        .iter()
        .zip(&mid.ball_loads)
        .map(|(t, p)| p * gen.cam.value(*t))
        .sum();
    println!(
        "cam amplitude: dE/dA = {:.6e}  M dθ/dA = {:.6e}  Σ P f = {:.6e}",
        (b.energy - a.energy) / (2.0 * ha),
        torque * (b.windup - a.windup) / (2.0 * ha),
        conj
    );
    Ok(())
}
