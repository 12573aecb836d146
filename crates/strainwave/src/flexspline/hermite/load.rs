//! The load distributions along the beam axis that the Hermite beam takes.

/// A load distribution along the beam axis. For the shell harmonics the "force" of a
/// point load is a line load in N/m (per unit length of circumference) and the
/// intensities are pressures in N/m².
#[derive(Debug, Clone, PartialEq)]
pub enum AxialLoad {
    /// A concentrated load `force` at `z`.
    Point {
        /// Position.
        z: f64,
        /// Magnitude.
        force: f64,
    },
    /// A uniform load `intensity` over `from ≤ z ≤ to`.
    Uniform {
        /// Start.
        from: f64,
        /// End.
        to: f64,
        /// Load per unit length.
        intensity: f64,
    },
    /// A Courant hat: zero at `left`, `intensity` at `peak`, zero at `right`, linear
    /// in between. `left == peak` or `peak == right` gives a half hat (the end nodes of
    /// a hat basis).
    Hat {
        /// Where the hat starts.
        left: f64,
        /// Where it peaks.
        peak: f64,
        /// Where it ends.
        right: f64,
        /// Value at the peak.
        intensity: f64,
    },
    /// A continuous piecewise-linear load through the points (z, q), z non-decreasing,
    /// zero outside the first and last point.
    PiecewiseLinear(Vec<(f64, f64)>),
}

impl AxialLoad {
    /// A unit point load at `z`.
    pub(crate) fn unit_point(z: f64) -> Self {
        AxialLoad::Point { z, force: 1.0 }
    }

    /// A unit Courant hat.
    pub fn unit_hat(left: f64, peak: f64, right: f64) -> Self {
        AxialLoad::Hat {
            left,
            peak,
            right,
            intensity: 1.0,
        }
    }
}
