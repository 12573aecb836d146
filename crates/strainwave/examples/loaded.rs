//! The loaded paper drive 1: windup, driving torque against virtual work, tooth loads.
//! Run: `cargo run --release --example loaded -p strainwave -- [torque_nm] [psi_deg] [--set k=v ...]`.

use strainwave::analysis::loaded::LoadedModel;

fn main() -> Result<(), strainwave::Error> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let torque: f64 = args.first().and_then(|a| a.parse().ok()).unwrap_or(800.0);
    let psi: f64 = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(0.0);
    let sets: Vec<String> = args
        .iter()
        .skip(2)
        .filter(|a| *a != "--set")
        .cloned()
        .collect();
    let d = strainwave::presets::find("paper-1")?.load(&sets)?.drive;
    let t0 = std::time::Instant::now();
    let model = LoadedModel::new(&d)?;
    let t1 = std::time::Instant::now();
    let st = model.solve(psi.to_radians(), torque, None)?;
    let t2 = std::time::Instant::now();
    let u = strainwave::kinematics::gear_ratio(&d).abs();
    println!(
        "model {:?}, solve {:?}; {} rounds, linearisation error {:.2e} m, {} contact iterations",
        t1 - t0,
        t2 - t1,
        st.stats.rounds,
        st.stats.linearisation_error,
        st.stats.last_contact.iterations
    );
    println!(
        "M_c = {torque} N·m: M_d = {:.4} N·m, M_c/|U| = {:.4} N·m (error {:+.2} %)",
        st.driving_torque,
        torque / u,
        100.0 * (st.driving_torque * u / torque - 1.0)
    );
    println!(
        "windup {:.5}° (rim {:.5}°), torsion compliance {:.3e} rad/N·m",
        st.windup.to_degrees(),
        st.rim_windup.to_degrees(),
        model.torsion
    );
    let loaded: Vec<_> = st
        .nodes
        .iter()
        .zip(&st.node_forces)
        .filter(|(_, f)| **f > 0.0)
        .collect();
    println!("{} tooth nodes, {} loaded", st.nodes.len(), loaded.len());
    let mut teeth: std::collections::BTreeMap<(usize, &str), f64> = Default::default();
    for (n, f) in &loaded {
        *teeth.entry((n.tooth, n.flank.name())).or_default() += **f;
    }
    let mut moment = 0.0;
    for ((k, flank), f) in &teeth {
        println!("  tooth {k:>3} {flank:>8}: {f:8.1} N");
        moment += f;
    }
    let balls: f64 = st.ball_loads.iter().sum();
    println!(
        "sum of tooth forces {moment:.1} N; sum of ball loads {balls:.1} N; max ball {:.1} N",
        st.ball_loads.iter().fold(0.0f64, |a, b| a.max(*b))
    );
    Ok(())
}
