//! The flexible bearing of the wave generator (docs/model.md §4).
//!
//! - [`outer_ring`]: the outer ring's twist stiffness and its section's torsion.
//! - [`stribeck`]: load distribution of a rigid-ring ball bearing under a radial load,
//!   the classical check of the ball law (docs/model.md §9).

pub mod outer_ring;
pub mod stribeck;
