//! The tooth mesh: tooth poses on the deformed flexspline, the gap function of both
//! flanks, and the interference of the unloaded drive (docs/model.md §3).

pub mod field;
pub mod gap;
pub mod interference;
mod minimise;
pub mod pose;

pub use field::{DisplacementField, MidSurface, RingField};
pub use gap::{Flank, GapTable, MeshSetup, ToothGaps};
pub use interference::{calibrate_circular_shift, interference, Interference};
