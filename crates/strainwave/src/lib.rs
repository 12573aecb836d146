//! # strainwave
//!
//! Efficiency of a harmonic drive (strain wave gear) with a cam wave generator, from
//! a spatial force analysis (S.E. and I.E. Lyuminarsky, 2013; see `MODEL.md`).
//!
//! This crate is the model only: no terminal, no files, no threads. Inputs are plain
//! structs ([`drive::DriveSpec`]) read from TOML text; lengths are SI inside, with unit
//! suffixes at the edges (`module_mm`, `output_torque_nm`).
//!
//! Modules, in the order of the physics:
//! - [`drive`]: the drive description, its schema, overrides and checks;
//! - [`presets`]: the paper's drives;
//! - [`geometry`]: exact involute geometry of both gears;
//! - [`ring`]: thin ring closed forms, the source of the four-force cam;
//! - [`cam`]: cam shapes as Fourier series;
//! - [`kinematics`]: gear ratio and the relative turn of the gears;
//! - [`mesh`]: tooth poses, the gap function and the interference;
//! - [`contact`]: Hertz point contact;
//! - [`bearing`]: the flexible ball bearing;
//! - [`flexspline`]: the flexspline as a semi-momentless shell;
//! - [`analysis`]: the contact problems — unloaded and loaded drive;
//! - [`efficiency`]: rolling and mesh losses, averaged over the generator angle;
//! - [`fit`]: drive keys fitted to measured efficiencies (bounded least squares);
//! - [`study`]: parameter grids of efficiency (the paper's figures).

pub mod analysis;
pub mod bearing;
pub mod cam;
mod checks;
pub mod contact;
pub mod drive;
pub mod efficiency;
pub mod error;
pub mod fit;
pub mod flexspline;
pub mod geometry;
pub mod kinematics;
pub mod mesh;
pub mod presets;
pub mod ring;
pub mod study;

pub use error::{Error, Result};
