//! Where the local energy balance's miss comes from (docs/loaded.md). At a solved
//! state, the miss M_d − [M_c (2/Z_g − dθ/dψ) + dE/dψ] (neighbours ±h) against the
//! work of the cage: the balls are held equally spaced and carried along the races at
//! β = dθ_cage/dψ, so the cage does the work (1 + β) Y per unit ψ, with
//! Y = Σ_j P_j ∂g_j/∂θ_j the slope of the ball contacts' complementary energy along
//! the races at frozen forces (ball–ball terms depend on differences only; the cam,
//! the ball–hat terms and the ring's translation do not). Also the hat-mean Jacobian
//! defect of the tooth nodes. M_d contains the cam's share of the traction that the
//! cage work stands for (`LoadedState::traction_torque`), so the miss should be the
//! defect plus the flexspline's share. Run:
//! `cargo run --release -p strainwave --example energy_budget -- PRESET TORQUE_NM ψ1,ψ2,... [KEY=VALUE ...]`
//! (angles in degrees, or `lattice:N` for the lattice of generator positions of
//! `efficiency::lattice`, with the means over it: the mean miss is what the lattice
//! mean of M_d owes to the model, the mean balance's deviation from M_c/|U| what it
//! owes to the sampling of the ripple)
//! (`SW_MATERIAL_HATS=1` lets the bore hats ride on the material, which removes the
//! bore's Galerkin defect from the rest.)

use strainwave::analysis::loaded::{LoadedModel, LoadedState, LocalBalance, SolveOptions};

/// The balls' and hats' placement energy at a cage angle, with the state's forces and
/// ring translation frozen.
fn complementary(model: &LoadedModel, st: &LoadedState, cage: f64) -> f64 {
    let p = model
        .generator
        .problem_with_hats(model.cam_amplitude, cage, st.hat_offset());
    let f: Vec<f64> = st
        .ball_loads
        .iter()
        .chain(&st.hat_forces)
        .copied()
        .collect();
    p.placement_energy(&f, &st.ring_translation)
}

fn main() -> Result<(), strainwave::Error> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let preset = args.first().map_or("paper-1", String::as_str);
    let torque: f64 = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(800.0);
    let which = args.get(2).map_or("1.5", String::as_str);
    let sets: Vec<String> = args.iter().skip(3).cloned().collect();
    let d = strainwave::presets::find(preset)?.load(&sets)?.drive;
    let mut model = LoadedModel::new(&d)?;
    if std::env::var_os("SW_MATERIAL_HATS").is_some() {
        model.set_options(SolveOptions {
            material_hats: true,
            ..model.options()
        });
    }
    // `lattice:N`: the N generator positions of `efficiency::lattice`.
    let angles: Vec<f64> = match which.strip_prefix("lattice:") {
        Some(n) => strainwave::efficiency::lattice(
            n.trim().parse().unwrap_or(12),
            strainwave::efficiency::periods(&model),
        )
        .iter()
        .map(|p| p.to_degrees())
        .collect(),
        None => which
            .split(',')
            .filter_map(|a| a.trim().parse().ok())
            .collect(),
    };
    let h = 0.002f64.to_radians();
    let (ri, ro) = (
        model.generator.outer_race_radius - model.generator.ball_diameter,
        model.generator.outer_race_radius,
    );
    let beta = strainwave::kinematics::cage_turn(&d, 1.0, ri, ro);
    println!(
        "{preset} at {torque} N·m {sets:?}, material hats {}, β = {beta:.5}",
        model.options().material_hats
    );
    println!(
        "ψ, deg   M_d      traction  (analytic/FD)    miss     cage left  defect   rest  (N·m)"
    );
    let mut sums = [0.0; 4];
    for &psi in &angles {
        let LocalBalance {
            mid,
            before: a,
            after: b,
            balance,
        } = model.local_balance(psi.to_radians(), torque, h)?;
        let miss = mid.driving_torque - balance;
        let e = 1e-5;
        let y = (complementary(&model, &mid, mid.cage_angle + e)
            - complementary(&model, &mid, mid.cage_angle - e))
            / (2.0 * e);
        // The cage's work (1 + β) Y less the cam's traction torque in M_d: what the
        // flexspline's share of the traction would add.
        let cage = (1.0 + beta) * y + mid.traction_torque;
        let defect = model.jacobian_defect(&mid, &a, &b, h)?;
        println!(
            "{psi:6.3}  {:7.4}  {:+.5} / {:+.5}  {miss:+.4}  {cage:+.4}  {defect:+.4}  {:+.4}",
            mid.driving_torque,
            mid.traction_torque,
            -y * ri / (ri + ro),
            miss - cage - defect
        );
        for (acc, x) in sums
            .iter_mut()
            .zip([mid.driving_torque, balance, miss, defect])
        {
            *acc += x / angles.len() as f64;
        }
    }
    let target = torque / strainwave::kinematics::gear_ratio(&d).abs();
    println!(
        "means: M_d {:.4} ({:+.2} % against M_c/|U| = {target:.4}), balance {:.4} ({:+.2} %), \
         miss {:+.4}, defect {:+.4} N·m",
        sums[0],
        100.0 * (sums[0] / target - 1.0),
        sums[1],
        100.0 * (sums[1] / target - 1.0),
        sums[2],
        sums[3]
    );
    Ok(())
}
