//! The library's error type. Every variant names what was wrong and where, so the
//! command line can turn it into a report without guessing.

use std::ops::Range;

/// Errors of the strainwave model.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum Error {
    /// The drive description is not valid TOML, or does not match the schema
    /// (unknown key, wrong type). `span` is a byte range in the source text; `key` the
    /// dotted key there (`None` only for text that is not TOML at all, where the span
    /// gives the line).
    #[error("{}{message}", key.as_ref().map(|k| format!("`{k}`: ")).unwrap_or_default())]
    Parse {
        /// What the parser said.
        message: String,
        /// Where in the source, if known.
        span: Option<Range<usize>>,
        /// The dotted key the error is on, e.g. `gears.teeth_flexspline` or
        /// `cam.fourier[1].n`.
        key: Option<String>,
    },

    /// A value is outside what the model accepts.
    #[error("`{key}` = {value}: {reason}")]
    Invalid {
        /// Dotted key, e.g. `gears.teeth_circular`.
        key: String,
        /// The offending value as written.
        value: String,
        /// Why it is refused.
        reason: String,
    },

    /// A `key=value` override could not be applied.
    #[error("override `{assignment}`: {reason}")]
    Override {
        /// The override as given.
        assignment: String,
        /// Why it is refused.
        reason: String,
    },

    /// A drive file could not be read.
    #[error("cannot read drive file {path}: {message}")]
    Io {
        /// The path as given.
        path: String,
        /// What the system said.
        message: String,
    },

    /// No preset of that name exists.
    #[error("unknown preset `{name}`; the presets are: {known}")]
    UnknownPreset {
        /// The name asked for.
        name: String,
        /// Comma-separated list of the presets.
        known: String,
    },

    /// The inverse interference problem has no solution in the search range.
    #[error(
        "no circular-spline shift in [{lo}, {hi}] gives an interference of {target_mm} mm \
         (the interference goes from {at_lo_mm:.4} mm at {lo} to {at_hi_mm:.4} mm at {hi})"
    )]
    NoShiftForInterference {
        /// Target interference, mm.
        target_mm: f64,
        /// Lower end of the shift range.
        lo: f64,
        /// Upper end of the shift range.
        hi: f64,
        /// Interference at `lo`, mm.
        at_lo_mm: f64,
        /// Interference at `hi`, mm.
        at_hi_mm: f64,
    },

    /// A contact solver did not converge.
    #[error(
        "the {method} contact solver did not converge in {iterations} iterations \
         (last complementarity residual {residual:.3e}, {changes} contact nodes still changing)"
    )]
    NoConvergence {
        /// Method name.
        method: String,
        /// Outer iterations done.
        iterations: usize,
        /// Last residual (relative).
        residual: f64,
        /// Nodes whose contact state changed in the last iteration.
        changes: usize,
    },

    /// A contact solver's Newton step met a singular system (an unknown that no contact
    /// in the active set determines).
    #[error(
        "the {method} contact solver met a singular system at Newton step {iteration} \
         (complementarity residual {residual:.3e}): some unknown is not determined by \
         the contacts in the active set"
    )]
    SingularContactSystem {
        /// Method name.
        method: String,
        /// Newton step at which it happened.
        iteration: usize,
        /// Residual before the step (relative).
        residual: f64,
    },

    /// The loaded drive's repeated linearisation of the tooth gaps did not settle.
    #[error(
        "the tooth-contact linearisation did not converge in {rounds} rounds at generator \
         angle {psi_deg:.4}° under {torque_nm} N·m (exact and linearised tooth gaps still \
         differ by {gap_error_um:.4} µm, the limit is 0.001 µm; a tooth force's direction \
         still moved by {direction_change:.1e} of itself in the last round, the limit is \
         {direction_tolerance:.1e}, numerics.direction_tolerance)"
    )]
    LinearisationNoConvergence {
        /// Rounds done.
        rounds: usize,
        /// Generator angle, degrees.
        psi_deg: f64,
        /// Output torque, N·m.
        torque_nm: f64,
        /// Largest difference of exact and linearised gaps in the last round, µm.
        gap_error_um: f64,
        /// Largest relative change of a loaded tooth node's force direction in the
        /// last round.
        direction_change: f64,
        /// The limit of that change (`numerics.direction_tolerance`).
        direction_tolerance: f64,
    },

    /// A solver's failure (no convergence, a singular system) at one state of the
    /// drive: which solve, the generator angle, the cage angle and the torque, and
    /// the solver's own error with its last residuals.
    #[error(
        "the {stage} did not solve at generator angle {psi_deg:.4}° (cage angle \
         {cage_deg:.4}°) under {torque_nm} N·m: {source}"
    )]
    SolveFailed {
        /// Which solve: `unloaded drive` or `loaded drive`.
        stage: String,
        /// Generator angle ψ, degrees.
        psi_deg: f64,
        /// Cage angle (ball 0 from the major axis), degrees.
        cage_deg: f64,
        /// Output torque, N·m.
        torque_nm: f64,
        /// The solver's error ([`Error::NoConvergence`] or
        /// [`Error::SingularContactSystem`]).
        #[source]
        source: Box<Error>,
    },

    /// A measured-points file of `fit` is malformed: the line (1-based, in the text
    /// as given; `None` for the file as a whole) and what is wrong there.
    #[error("{}{reason}", line.map(|l| format!("points file, line {l}: ")).unwrap_or_else(|| "points file: ".into()))]
    Points {
        /// 1-based line of the text, if the fault is on one line.
        line: Option<usize>,
        /// What is wrong, naming the column where there is one.
        reason: String,
    },

    /// A free key of `fit` (`KEY=LO:HI`) cannot be fitted: unknown, not a real
    /// number in the drive, an empty range, or a bound that makes the drive invalid.
    #[error("free key `{key}`: {reason}")]
    FreeKey {
        /// The dotted key (or the whole specification if it has no key).
        key: String,
        /// Why it is refused.
        reason: String,
    },

    /// A model of the even harmonics only ([`crate::flexspline::parity::Parity`]),
    /// exact for the loads of a drive with the half turn, was asked to solve a problem
    /// that the half turn does not carry onto itself. Such a model is built only
    /// inside [`crate::analysis::loaded::LoadedModel`], which answers those problems
    /// with every harmonic instead; this is the refusal of the model on its own.
    #[error("the {stage} is modelled on its even harmonics only, but met a problem without the half-turn symmetry")]
    HalfTurnBroken {
        /// Which solve: `unloaded drive` or `loaded drive`.
        stage: String,
    },

    /// The drive has no tooth engagement at all, so no interference is defined.
    #[error("`{key}`: no flexspline tooth engages the circular spline: {detail}")]
    NoEngagement {
        /// The key that sets the wave's depth, `cam.deformation_ratio`.
        key: String,
        /// What the geometry shows.
        detail: String,
    },
}

impl Error {
    /// Shorthand for [`Error::Invalid`].
    pub fn invalid(key: &str, value: impl std::fmt::Display, reason: impl Into<String>) -> Self {
        Error::Invalid {
            key: key.to_string(),
            value: value.to_string(),
            reason: reason.into(),
        }
    }

    /// A solver's error ([`Error::NoConvergence`], [`Error::SingularContactSystem`])
    /// as an [`Error::SolveFailed`] at the given state (angles in rad, torque in N·m);
    /// any other error is returned unchanged.
    pub fn at_state(self, stage: &str, psi: f64, cage: f64, torque_nm: f64) -> Self {
        match self {
            Error::NoConvergence { .. } | Error::SingularContactSystem { .. } => {
                Error::SolveFailed {
                    stage: stage.to_string(),
                    // + 0.0: no "-0.0000°" in the message.
                    psi_deg: psi.to_degrees() + 0.0,
                    cage_deg: cage.to_degrees() + 0.0,
                    torque_nm,
                    source: Box::new(self),
                }
            }
            other => other,
        }
    }

    /// Whether a solver ran out of iterations or rounds (as opposed to bad input or a
    /// singular system): a fresh start may succeed where a warm one did not.
    pub fn is_non_convergence(&self) -> bool {
        match self {
            Error::NoConvergence { .. } | Error::LinearisationNoConvergence { .. } => true,
            Error::SolveFailed { source, .. } => source.is_non_convergence(),
            _ => false,
        }
    }

    /// The generator angle (degrees) at which a solve failed, for the errors that
    /// carry one.
    pub fn generator_angle_deg(&self) -> Option<f64> {
        match self {
            Error::SolveFailed { psi_deg, .. }
            | Error::LinearisationNoConvergence { psi_deg, .. } => Some(*psi_deg),
            _ => None,
        }
    }

    /// The dotted key the error is about, if it is about one: the refused key, the key
    /// a parser error stands on, or the key of a refused override.
    pub fn key(&self) -> Option<&str> {
        match self {
            Error::Invalid { key, .. }
            | Error::NoEngagement { key, .. }
            | Error::FreeKey { key, .. } => Some(key),
            Error::Parse { key, .. } => key.as_deref(),
            Error::Override { assignment, .. } => {
                let key = assignment
                    .split_once('=')
                    .map_or(assignment.as_str(), |(k, _)| k);
                Some(key.trim()).filter(|k| !k.is_empty())
            }
            _ => None,
        }
    }
}

/// Result with the library's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn running_out_of_rounds_is_told_apart_from_a_singular_system() {
        let rounds = Error::LinearisationNoConvergence {
            rounds: 100,
            psi_deg: 0.2,
            torque_nm: 1200.0,
            gap_error_um: 2e-4,
            direction_change: 1.8e-3,
            direction_tolerance: 1e-3,
        };
        assert!(rounds.is_non_convergence());
        let newton = Error::NoConvergence {
            method: "active-set".into(),
            iterations: 50,
            residual: 1e-3,
            changes: 2,
        };
        // Wrapped with the state it happened at, it is still a non-convergence.
        let wrapped = newton.at_state("loaded drive", 0.1, 0.0, 800.0);
        assert!(matches!(wrapped, Error::SolveFailed { .. }));
        assert!(wrapped.is_non_convergence());
        let bad = Error::invalid("load.output_torque_nm", -1.0, "must not be negative");
        assert!(!bad.is_non_convergence());
    }
}
