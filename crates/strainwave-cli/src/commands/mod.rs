//! One module per subcommand.

pub mod analyze;
pub mod calibrate;
pub mod deform;
pub mod efficiency;
pub mod fit;
pub mod geometry;
pub mod merge;
pub mod presets;
pub mod reproduce;
pub mod shell_response;
pub mod stiffness;
pub mod sweep;
