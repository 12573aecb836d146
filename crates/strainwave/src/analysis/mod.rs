//! The force analysis (docs/model.md §5): the discrete contact problem and its solvers.

pub mod complementarity;
pub mod generator;
pub mod half_turn;
mod kernel;
pub mod loaded;
pub mod summary;
pub mod unloaded;
