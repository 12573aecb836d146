//! The switches of the loaded solve: what the checks turn off or change to compare a
//! solve with and without a shortcut (docs/loaded.md, "What is solved"). The defaults
//! are the model's; every study and command solves with them.

/// How a [`LoadedModel`](super::LoadedModel) solves: set with
/// [`LoadedModel::with_options`](super::LoadedModel::with_options) or
/// [`LoadedModel::set_options`](super::LoadedModel::set_options).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveOptions {
    /// Whether the bore hats ride on the flexspline's material (see
    /// [`LoadedModel::hat_offset`](super::LoadedModel::hat_offset)) instead of staying
    /// on the wave (the default). On the material the energy budget closes exactly, but
    /// the hats' phase is a third period that the lattice of generator positions does
    /// not average out (docs/loaded.md, "The energy budget"); for energy checks.
    pub material_hats: bool,
    /// Whether the search for flanks entering contact skips the flanks that cannot
    /// have closed since they were last searched (`FlankScreen`); off only to check
    /// that the skipping changes nothing.
    pub screen_flanks: bool,
    /// Whether the exact gap check skips the unloaded nodes that cannot have closed
    /// to within `FAR_GAP` since it last searched them (`NodeScreen`; their
    /// linear gap stands in); off only to check what the skipping changes.
    pub screen_nodes: bool,
    /// Whether, once teeth carry the torque, the unloaded nodes farther off than
    /// `WAIT_GAP` wait outside a round's contact problem (they join when the exact
    /// check finds them closer); off only to check that the waiting changes nothing.
    pub far_nodes_wait: bool,
    /// Most linearisation rounds before
    /// [`Error::LinearisationNoConvergence`](crate::Error::LinearisationNoConvergence)
    /// (default 100; a solve takes 5–25, a few at the papers' interference up to ≈ 60,
    /// where the force directions settle slowly).
    pub max_rounds: usize,
    /// Rounding width of the contact gap's max/min switches, m
    /// ([`crate::mesh::gap::CONTACT_SMOOTHING`] by default).
    pub contact_smoothing: f64,
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions {
            material_hats: false,
            screen_flanks: true,
            screen_nodes: true,
            far_nodes_wait: true,
            max_rounds: 100,
            contact_smoothing: crate::mesh::gap::CONTACT_SMOOTHING,
        }
    }
}
