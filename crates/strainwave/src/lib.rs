//! # strainwave
//!
//! Efficiency of a harmonic drive (strain wave gear) with a cam wave generator, from
//! a spatial force analysis of every ball of the flexible bearing and every tooth
//! along its face width (S.E. and I.E. Lyuminarsky, 2013; the model in the project's
//! words is docs/model.md).
//!
//! ## The front door
//!
//! A [`Drive`] is a validated drive description (a built-in preset, TOML text or a
//! file; keys as in docs/drive-file.md). A [`Model`] is everything of it that does not
//! depend on the load; ask it for an [`Analysis`] at one torque and generator angle,
//! or for the [`Efficiency`] at a torque, averaged over the generator angle.
//!
//! ```no_run
//! use strainwave::{Drive, Model};
//!
//! let drive = Drive::from_path("my-drive.toml")?.with("gears.shift_circular", 4.306)?;
//! let model = Model::new(&drive)?;
//! let e = model.efficiency(800.0)?;
//! println!("η_H = {:.3}  η_mesh = {:.3}", e.eta_generator, e.eta_mesh);
//! let a = model.analyze(800.0, 0.0)?;
//! for ball in &a.balls {
//!     println!("{:7.2}°  {:8.1} N", ball.angle_rad.to_degrees(), ball.load_n);
//! }
//! # Ok::<(), strainwave::Error>(())
//! ```
//!
//! Every error is an [`Error`] that names the key (and, for text, the byte span) it is
//! about. Inputs at the edges carry their units in their names (`torque_nm`,
//! `angle_deg`); results are SI with the unit in each field's name.
//!
//! This crate is the model only: no terminal, no threads of its own (its parallel loops
//! run on rayon's pool and give the same bits on any number of threads).
//!
//! ## Studies
//!
//! [`study`] runs grids of efficiency (the paper's figures, [`study::figures`], and its
//! conclusions, [`study::conclusions`]); [`fit`] fits drive keys to measured
//! efficiencies; [`presets`] holds the paper's drives.
//!
//! ## The layers
//!
//! The model's modules, in the order of the physics, stay public for research and for
//! the tests that check each layer against closed forms and CalculiX:
//! - [`drive`]: the parameters ([`drive::DriveSpec`]), their schema, overrides and
//!   checks;
//! - [`geometry`]: exact involute geometry of both gears;
//! - [`ring`]: thin ring closed forms, the source of the four-force cam;
//! - [`cam`]: cam shapes as Fourier series;
//! - [`kinematics`]: gear ratio and the relative turn of the gears;
//! - [`mesh`]: tooth poses, the gap function and the interference;
//! - [`contact`]: Hertz point contact;
//! - [`bearing`]: the flexible ball bearing;
//! - [`flexspline`]: the flexspline as a thin shell of revolution (and, for
//!   comparison, a semi-momentless shell and a plane ring);
//! - [`analysis`]: the contact problems — unloaded and loaded drive;
//! - [`efficiency`]: rolling and mesh losses, averaged over the generator angle.

pub mod analysis;
mod api;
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

pub use analysis::unloaded::Unloaded;
pub use api::analysis::{Analysis, Ball, BorePressure, Branches, SolverReport, Tooth};
pub use api::drive::{Drive, Value};
pub use api::json;
pub use api::model::{Deflection, LossData, Model, Options};
pub use drive::schema::KeyDoc;
pub use drive::DriveSpec;
pub use efficiency::{Efficiency, Position};
pub use error::{Error, Result};
pub use flexspline::patch::{PatchLoad, PatchOver, PatchResponse};
pub use geometry::{DriveGeometry, Gear};
pub use mesh::{DisplacementField, GapTable};
