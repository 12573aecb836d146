//! The front door: [`Drive`], [`Model`] and their results, re-exported at the crate
//! root. Everything a program needs to go from a drive file to an efficiency.

pub mod analysis;
pub mod drive;
pub mod json;
pub mod model;
