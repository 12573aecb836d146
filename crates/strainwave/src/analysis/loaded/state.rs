//! What a loaded solve returns: the state at one generator angle, the two states of
//! a bistable angle, and a state with its neighbours for the local energy balance.

use super::{Linear, ToothNode};
use crate::analysis::complementarity::{Method, Solution};

/// A solve at one angle from two starts ([`LoadedModel::branches`](super::LoadedModel::branches)).
#[derive(Debug, Clone)]
pub struct Branches {
    /// From the generator alone.
    pub cold: LoadedState,
    /// Warm from the state at ψ − `step`.
    pub warm: LoadedState,
    /// The step, rad.
    pub step: f64,
}

impl Branches {
    /// Whether the two starts found different equilibria: their cam torques differ by
    /// more than 10⁻⁴ relative (the linearisation's own tolerance moves M_d by less).
    pub fn differ(&self) -> bool {
        let (a, b) = (self.cold.driving_torque, self.warm.driving_torque);
        (a - b).abs() > 1e-4 * a.abs().max(b.abs())
    }

    /// The state with the lower total potential.
    pub fn lower(&self) -> &LoadedState {
        if self.warm.potential() < self.cold.potential() {
            &self.warm
        } else {
            &self.cold
        }
    }
}

/// The loaded drive at one generator angle.
#[derive(Debug, Clone)]
pub struct LoadedState {
    /// Generator angle ψ, rad.
    pub psi: f64,
    /// Output torque M_c, N·m.
    pub torque: f64,
    /// Cage angle (ball 0 from the major axis), rad.
    pub cage_angle: f64,
    /// Ball angles from the major axis, rad.
    pub ball_angles: Vec<f64>,
    /// Ball loads, N.
    pub ball_loads: Vec<f64>,
    /// Bore hat angles, rad, and resultants, N.
    pub hat_angles: Vec<f64>,
    /// Bore hat resultants, N.
    pub hat_forces: Vec<f64>,
    /// Tooth nodes.
    pub nodes: Vec<ToothNode>,
    /// Tooth node resultants f (N); the line load at the node is f/∫N_m.
    pub node_forces: Vec<f64>,
    /// Angle of each node's tooth from the major axis (material), rad.
    pub node_angles: Vec<f64>,
    /// Windup of the output end against the circular spline, rad.
    pub windup: f64,
    /// Rotation of the rim against the circular spline, rad.
    pub rim_windup: f64,
    /// Cam torque from the ball forces, N·m: the normal forces' −A Σ_j P_j f′(θ_j)
    /// plus [`Self::traction_torque`].
    pub driving_torque: f64,
    /// Of [`Self::driving_torque`], the rolling traction on the cam, N·m: the balls are
    /// held at the cage's spacing and roll without slip, so the tangential force that
    /// their normal forces leave unbalanced, Y = Σ_j ∂Π*/∂θ_j
    /// ([`crate::analysis::generator::GeneratorModel::cage_slope`]), is taken by
    /// traction at both races, equal at each (the ball's moment balance); the cam's
    /// share is −Y R_i/(R_i + R_o) (docs/loaded.md, "The energy budget").
    pub traction_torque: f64,
    /// The outer ring's translation (x, y), m.
    pub ring_translation: [f64; 2],
    /// Strain energy stored in the bodies and contacts, J: ½ fᵀ C f plus the Hertz
    /// (2/5 P δ) and tooth-layer (½ f²/k) energies of the loaded nodes.
    pub energy: f64,
    /// What the solve took ([`SolveStats`]).
    pub stats: SolveStats,
    /// What a solve started from this state takes over.
    pub(crate) warm: WarmStart,
}

/// What a loaded solve took: its rounds and the work in them (docs/loaded.md, "What is
/// solved"; `analyze` reports them).
#[derive(Debug, Clone, Default)]
pub struct SolveStats {
    /// Linearisation rounds.
    pub rounds: usize,
    /// Outer (contact-set) iterations of the rounds' complementarity solves, in all
    /// (each round's solve starts from the last round's solution, or the start's).
    pub contact_set_iterations: usize,
    /// Rounds whose contact problem a half turn maps onto itself, solved on half the
    /// nodes ([`crate::analysis::half_turn`]).
    pub halved_rounds: usize,
    /// Exact gap checks of far, unloaded nodes that the node screen spared over the
    /// rounds ([`SolveOptions::screen_nodes`](super::SolveOptions::screen_nodes)).
    pub screened_checks: usize,
    /// Node-rounds that far, unloaded nodes waited outside the contact problem
    /// ([`SolveOptions::far_nodes_wait`](super::SolveOptions::far_nodes_wait)).
    pub waited: usize,
    /// Largest difference between exact and linearised gaps of loaded nodes, m.
    pub linearisation_error: f64,
    /// The last round's complementarity solve.
    pub last_contact: ContactStats,
}

/// How one complementarity solve went.
#[derive(Debug, Clone, Copy, Default)]
pub struct ContactStats {
    /// The method used.
    pub method: Method,
    /// Outer iterations used.
    pub iterations: usize,
    /// Inner Newton iterations used in all.
    pub newton_iterations: usize,
    /// Final complementarity residual, relative to the gap scale.
    pub residual: f64,
}

impl ContactStats {
    /// The statistics of a solution.
    pub(super) fn of(s: &Solution) -> Self {
        ContactStats {
            method: s.method,
            iterations: s.iterations,
            newton_iterations: s.newton_iterations,
            residual: s.residual,
        }
    }
}

/// What a solve started from a state takes over from it: the contact solution, the
/// force directions and the flank screen (docs/loaded.md, "Which nodes").
#[derive(Debug, Clone)]
pub(crate) struct WarmStart {
    /// The contact solution of the last linearisation, for all nodes: those that
    /// waited outside the problem
    /// ([`SolveOptions::far_nodes_wait`](super::SolveOptions::far_nodes_wait)) with no
    /// force and their reference gap.
    pub(super) solution: Solution,
    /// Linearisation of each node (force directions).
    pub(crate) linear: Vec<Linear>,
    /// The flank screen after the last check, for a warm solve at the same generator
    /// and cage angles ([`FlankScreen`](super::screen::FlankScreen)).
    pub(super) flank_screen: Option<std::sync::Arc<super::screen::FlankScreen>>,
}

/// A solve and its two neighbours in the generator angle, with the cam torque that the
/// energy balance asks for ([`LoadedModel::local_balance`](super::LoadedModel::local_balance)).
#[derive(Debug, Clone)]
pub struct LocalBalance {
    /// The solve at ψ.
    pub mid: LoadedState,
    /// The solve at ψ − h.
    pub before: LoadedState,
    /// The solve at ψ + h.
    pub after: LoadedState,
    /// M_c (2/Z_g − dθ/dψ) + dE/dψ, N·m.
    pub balance: f64,
}

impl LoadedState {
    /// Total potential Π = E − M_c θ, J: the strain energy less the work of the output
    /// torque (a dead load) through the output windup. Of two equilibria at one angle
    /// the lower Π is the stable choice.
    pub fn potential(&self) -> f64 {
        self.energy - self.torque * self.windup
    }

    /// Angle of bore hat 0 from the major axis in this state, rad (0 unless the hats
    /// ride on the material, [`SolveOptions::material_hats`](super::SolveOptions::material_hats)).
    pub fn hat_offset(&self) -> f64 {
        self.hat_angles.first().copied().unwrap_or(0.0)
    }
}
