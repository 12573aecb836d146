//! Hertz point contact of the balls (docs/model.md §4 "Flexible bearing").
//!
//! - [`hertz`]: the classical elliptical point contact, its ellipticity from the
//!   complete elliptic integrals, the load–deflection law Q = K δ^{3/2}, and the
//!   two raceway contacts of a ball in series.

pub mod hertz;
