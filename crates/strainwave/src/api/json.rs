//! The JSON documents of an efficiency and of an analysis as the command line's
//! `--json` prints them and the Python package returns them: units in the key names
//! (`torque_nm`, `z_mm`, `angle_deg`), lengths in mm rounded to 0.1 µm.

use serde_json::{json, Value};

use super::analysis::Analysis;
use super::model::Model;
use crate::efficiency::Efficiency;

/// Millimetres from metres, rounded to 0.1 µm.
pub fn mm(x: f64) -> f64 {
    (x * 1e7).round() / 1e4
}

/// `efficiency --json` of `e`, a period mean of `model`: the means, their ripple, the
/// losses, M_d against virtual work, the loss data and every position.
pub fn efficiency(model: &Model, e: &Efficiency) -> Value {
    let losses = model.loss_data();
    let eta_h = e.ripple(|p| p.eta_generator);
    let eta_m = e.ripple(|p| p.eta_mesh);
    let rho = losses.reduced_radius_m;
    json!({
        "torque_nm": e.torque,
        "eta_generator": e.eta_generator,
        "eta_mesh": e.eta_mesh,
        "eta_total": e.eta_total(),
        "eta_generator_ripple": [eta_h.0, eta_h.1],
        "eta_mesh_ripple": [eta_m.0, eta_m.1],
        "loss_bearing_nm": e.bearing_loss,
        "loss_mesh_nm": e.mesh_loss,
        "driving_torque_nm": e.driving_torque,
        "driving_torque_virtual_work_nm": e.virtual_work_torque,
        "driving_torque_error": e.driving_torque / e.virtual_work_torque - 1.0,
        "input_torque_nm": e.input_torque(),
        "ball_speed_ratio": losses.ball_speed_ratio,
        "reduced_radius": model.drive().spec().bearing.reduced_radius.name(),
        "reduced_radius_mm": [rho.0 * 1e3, rho.1 * 1e3],
        "profile_angle_deg": losses.profile_angle_rad.to_degrees(),
        "periods_deg": [e.periods.0.to_degrees(), e.periods.1.to_degrees()],
        "positions": e.positions.iter().map(|p| json!({
            "angle_deg": p.psi.to_degrees(),
            "driving_torque_nm": p.driving_torque,
            "loss_bearing_nm": p.bearing_loss,
            "loss_mesh_nm": p.mesh_loss,
            "eta_generator": p.eta_generator,
            "eta_mesh": p.eta_mesh,
        })).collect::<Vec<_>>(),
    })
}

/// `analyze --json` of `st`, solved at generator angle `angle_deg`: the torques, the
/// windup, the ball loads, the tooth load map, the bore contact, the mesh zones, the
/// balances and the solver's counters.
pub fn analysis(st: &Analysis, angle_deg: f64) -> Value {
    let deg = |x: f64| x.to_degrees();
    let sol = &st.solver;
    json!({
        "torque_nm": st.torque_nm,
        "angle_deg": angle_deg,
        "cage_angle_deg": deg(st.cage_angle_rad),
        "driving_torque_nm": st.driving_torque_nm,
        "driving_torque_traction_nm": st.traction_torque_nm,
        "driving_torque_virtual_work_nm": st.virtual_work_torque_nm,
        "driving_torque_error": st.virtual_work_error(),
        "windup_deg": deg(st.windup_rad),
        "rim_windup_deg": deg(st.rim_windup_rad),
        "balls": st.balls.iter().map(|b| json!({
            "angle_deg": deg(b.angle_rad).rem_euclid(360.0),
            "load_n": b.load_n,
            "deflection_um": b.deflection_m * 1e6,
        })).collect::<Vec<_>>(),
        "teeth": st.teeth.iter().map(|t| json!({
            "index": t.index,
            "angle_deg": deg(t.angle_rad),
            "flank": t.flank,
            "force_n": t.force_n,
            "samples": t.z_m.iter().zip(&t.load_n_per_m).map(|(z, q)| json!({
                "z_mm": mm(*z),
                "load_n_per_mm": q * 1e-3,
            })).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
        "total_tooth_force_n": st.total_tooth_force_n,
        "tooth_torque_nm": -st.tooth_torque_nm,
        "bore_contact": st.bore.iter().map(|b| json!({
            "angle_deg": deg(b.angle_rad),
            "pressure_n_per_mm": b.pressure_n_per_m * 1e-3,
        })).collect::<Vec<_>>(),
        "contact_zone_deg": st.contact_zones_rad.iter().map(|(s, e)| json!([deg(*s), deg(*e)])).collect::<Vec<_>>(),
        "flexspline_net_force_n": st.flexspline_net_force_n,
        "outer_ring_net_force_n": st.outer_ring_net_force_n,
        "strain_energy_j": st.strain_energy_j,
        "potential_j": st.potential_j,
        "solver": {
            "method": sol.method,
            "iterations": sol.iterations,
            "newton_iterations": sol.newton_iterations,
            "residual": sol.residual,
            "linearisation_rounds": sol.linearisation_rounds,
            "contact_set_iterations": sol.contact_set_iterations,
            "halved_rounds": sol.halved_rounds,
            "harmonics_resolved": sol.harmonics_resolved,
            "linearisation_error_um": sol.linearisation_error_m * 1e6,
        },
    })
}
