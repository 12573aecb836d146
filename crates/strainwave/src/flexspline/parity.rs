//! Which Fourier harmonics a model of the flexspline resolves (docs/model.md §4): all, or
//! for a drive that a turn of π carries onto itself the even ones only.

/// Which Fourier harmonics of the flexspline a model resolves.
///
/// Loads that a turn of π carries onto themselves have no odd harmonics: their terms at
/// φ and φ + π cancel. A drive with the half turn ([`crate::analysis::half_turn`])
/// meets only such loads, so its model may leave the odd harmonics out; their systems
/// then answer every load with zero.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Parity {
    /// Every harmonic n = 0..=N.
    #[default]
    All,
    /// The even harmonics only; the odd ones are not built.
    Even,
}

impl Parity {
    /// Whether harmonic n is resolved.
    pub fn keeps(self, n: usize) -> bool {
        self == Parity::All || n % 2 == 0
    }

    /// Lower-case name for output: `all` or `even`.
    pub fn name(self) -> &'static str {
        match self {
            Parity::All => "all",
            Parity::Even => "even",
        }
    }
}
