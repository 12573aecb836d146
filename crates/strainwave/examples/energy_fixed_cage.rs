//! Energy balance with the cage held: M_d against M_c·dθ_out/dψ + dE/dψ.
use strainwave::analysis::loaded::LoadedModel;
fn main() -> Result<(), strainwave::Error> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let torque: f64 = args.first().and_then(|a| a.parse().ok()).unwrap_or(800.0);
    let psi0: f64 = args
        .get(1)
        .and_then(|a| a.parse::<f64>().ok())
        .unwrap_or(1.5)
        .to_radians();
    let sets: Vec<String> = args.iter().skip(2).cloned().collect();
    let d = strainwave::presets::find(&std::env::var("SW_PRESET").unwrap_or("paper-1".into()))?
        .load(&sets)?
        .drive;
    let model = LoadedModel::new(&d)?;
    let zg = d.gears.teeth_flexspline as f64;
    let mid = model.solve(psi0, torque, None)?;
    let cage_lab = mid.cage_angle + psi0; // ball 0 in the lab frame
    let h = 0.01f64.to_radians();
    for (label, cage_of) in [
        ("cage rolling", None),
        ("cage fixed in lab", Some(cage_lab)),
        ("cage fixed on cam", Some(f64::NAN)),
    ] {
        let c = |p: f64| match cage_of {
            None => None,
            Some(x) if x.is_nan() => Some(mid.cage_angle),
            Some(x) => Some(x - p),
        };
        let sol = |p: f64| match c(p) {
            None => model.solve(p, torque, Some(&mid)),
            Some(cg) => model.solve_with_cage(p, cg, torque, Some(&mid)),
        };
        let a = sol(psi0 - h)?;
        let b = sol(psi0 + h)?;
        let m = sol(psi0)?;
        let de = (b.energy - a.energy) / (2.0 * h);
        let dth = (b.windup - a.windup) / (2.0 * h);
        let out = torque * (2.0 / zg - dth);
        println!(
            "{label:18}: M_d = {:.4}  M_c(2/Zg − dθ/dψ) = {:.4}  dE/dψ = {:.4}  sum = {:.4}",
            m.driving_torque,
            out,
            de,
            out + de
        );
    }
    Ok(())
}
