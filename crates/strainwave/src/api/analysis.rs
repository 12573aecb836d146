//! [`Analysis`]: what one force analysis of the loaded drive tells a user, in SI with
//! the units in the names (docs/model.md §5, outputs).

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::analysis::loaded::{LoadedModel, LoadedState};
use crate::analysis::summary::Summary;

/// One ball of the flexible bearing.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Ball {
    /// Angle from the major axis, rad (as the cage carries it; not wrapped).
    pub angle_rad: f64,
    /// Normal load, N.
    pub load_n: f64,
    /// Hertz approach δ = (P/K)^{2/3}, m.
    pub deflection_m: f64,
}

/// The line load of one flank of one tooth along the face width.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Tooth {
    /// Tooth index k (tooth 0 starts on the major axis).
    pub index: usize,
    /// `working` or `opposite`.
    pub flank: String,
    /// Angle of the tooth from the major axis, rad, in (−π, π].
    pub angle_rad: f64,
    /// Resultant of the flank, N.
    pub force_n: f64,
    /// Face-hat nodes from the front face, m.
    pub z_m: Vec<f64>,
    /// Line load q at those nodes, N/m.
    pub load_n_per_m: Vec<f64>,
}

/// The bore line pressure at one bore hat (the rows across the width summed).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BorePressure {
    /// Angle from the major axis, rad.
    pub angle_rad: f64,
    /// Line pressure, N/m.
    pub pressure_n_per_m: f64,
}

/// How the loaded solve went.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SolverReport {
    /// The contact solver of the last round (`active-set`, `restoring-forces`).
    pub method: String,
    /// Its iterations.
    pub iterations: usize,
    /// Its Newton iterations.
    pub newton_iterations: usize,
    /// Its residual.
    pub residual: f64,
    /// Linearisation rounds of the tooth contact.
    pub linearisation_rounds: usize,
    /// Contact-set iterations over all rounds.
    pub contact_set_iterations: usize,
    /// Rounds solved on half the nodes by the half-turn symmetry.
    pub halved_rounds: usize,
    /// `even` (the model of the even harmonics) or `all`.
    pub harmonics_resolved: String,
    /// Largest difference between the exact and the linearised gaps of loaded nodes, m.
    pub linearisation_error_m: f64,
}

/// The loaded drive at one generator angle ([`Model::analyze`](crate::Model::analyze)).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Analysis {
    /// Output torque M_c, N·m.
    pub torque_nm: f64,
    /// Generator angle ψ, rad.
    pub angle_rad: f64,
    /// Cage angle (ball 0 from the major axis), rad.
    pub cage_angle_rad: f64,
    /// Cam torque from the ball forces M_d, N·m (normal forces and rolling traction).
    pub driving_torque_nm: f64,
    /// Of M_d, the rolling traction on the cam, N·m.
    pub traction_torque_nm: f64,
    /// M_c/|U|: what virtual work asks of the mean of M_d over ψ, N·m.
    pub virtual_work_torque_nm: f64,
    /// Windup of the output end against the circular spline, rad.
    pub windup_rad: f64,
    /// Rotation of the rim against the circular spline, rad.
    pub rim_windup_rad: f64,
    /// The balls, in cage order.
    pub balls: Vec<Ball>,
    /// The loaded flanks, ordered by angle from the major axis.
    pub teeth: Vec<Tooth>,
    /// Sum of all tooth forces, N.
    pub total_tooth_force_n: f64,
    /// The torque the tooth forces put on the flexspline, N·m (the torque balance makes
    /// it −M_c).
    pub tooth_torque_nm: f64,
    /// The bore pressure around the circumference.
    pub bore: Vec<BorePressure>,
    /// Mesh zones: runs of loaded teeth as (first, last) tooth angles, rad.
    pub contact_zones_rad: Vec<(f64, f64)>,
    /// Net force on the flexspline from the teeth and the bore (x along the major
    /// axis), N.
    pub flexspline_net_force_n: [f64; 2],
    /// Net force on the outer ring from the balls and the bore, N.
    pub outer_ring_net_force_n: [f64; 2],
    /// Strain energy stored in the bodies and contacts, J.
    pub strain_energy_j: f64,
    /// Total potential Π = E − M_c θ, J (of two equilibria the lower is stable).
    pub potential_j: f64,
    /// How the solve went.
    pub solver: SolverReport,
    /// The solved state: the displacement field and a warm start for a neighbouring
    /// solve. Not serialised.
    #[serde(skip)]
    pub(crate) state: Option<Arc<LoadedState>>,
}

impl Analysis {
    /// The analysis of a solved state.
    pub(crate) fn new(model: &LoadedModel, st: LoadedState) -> Analysis {
        let sm = Summary::new(model, &st);
        let contact = &st.stats.last_contact;
        Analysis {
            torque_nm: st.torque,
            angle_rad: st.psi,
            cage_angle_rad: st.cage_angle,
            driving_torque_nm: st.driving_torque,
            traction_torque_nm: st.traction_torque,
            virtual_work_torque_nm: sm.virtual_work_torque,
            windup_rad: st.windup,
            rim_windup_rad: st.rim_windup,
            balls: st
                .ball_angles
                .iter()
                .zip(&st.ball_loads)
                .zip(&sm.ball_deflections)
                .map(|((&angle_rad, &load_n), &deflection_m)| Ball {
                    angle_rad,
                    load_n,
                    deflection_m,
                })
                .collect(),
            teeth: sm
                .teeth
                .iter()
                .map(|t| Tooth {
                    index: t.tooth,
                    flank: t.flank.name().to_string(),
                    angle_rad: t.angle,
                    force_n: t.force,
                    z_m: t.samples.iter().map(|s| s.0).collect(),
                    load_n_per_m: t.samples.iter().map(|s| s.1).collect(),
                })
                .collect(),
            total_tooth_force_n: sm.total_tooth_force,
            tooth_torque_nm: sm.tooth_torque,
            bore: sm
                .bore_angles
                .iter()
                .zip(&sm.bore_pressure)
                .map(|(&angle_rad, &pressure_n_per_m)| BorePressure {
                    angle_rad,
                    pressure_n_per_m,
                })
                .collect(),
            contact_zones_rad: sm.zones.clone(),
            flexspline_net_force_n: sm.flexspline_net_force,
            outer_ring_net_force_n: sm.outer_ring_net_force,
            strain_energy_j: st.energy,
            potential_j: st.potential(),
            solver: SolverReport {
                method: contact.method.name().to_string(),
                iterations: contact.iterations,
                newton_iterations: contact.newton_iterations,
                residual: contact.residual,
                linearisation_rounds: st.stats.rounds,
                contact_set_iterations: st.stats.contact_set_iterations,
                halved_rounds: st.stats.halved_rounds,
                harmonics_resolved: model.parity().name().to_string(),
                linearisation_error_m: st.stats.linearisation_error,
            },
            state: Some(Arc::new(st)),
        }
    }

    /// (M_d − M_c/|U|)/(M_c/|U|) at this angle; `None` without torque. Virtual work
    /// holds for the mean over the generator angle, not at one angle.
    pub fn virtual_work_error(&self) -> Option<f64> {
        (self.virtual_work_torque_nm > 0.0)
            .then(|| self.driving_torque_nm / self.virtual_work_torque_nm - 1.0)
    }

    /// The solved state, if this analysis was computed here (not deserialised).
    pub(crate) fn state(&self) -> Option<&LoadedState> {
        self.state.as_deref()
    }
}

/// Two solves at one angle from two starts ([`Model::branches`](crate::Model::branches)).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Branches {
    /// From the generator alone.
    pub cold: Analysis,
    /// Warm from the state a step back in ψ.
    pub warm: Analysis,
    /// The step back, rad.
    pub step_rad: f64,
    /// Whether the two starts found different equilibria (M_d differ by more than
    /// 10⁻⁴ relative).
    pub bistable: bool,
    /// Whether the warm branch has the lower total potential.
    pub warm_is_lower: bool,
}
