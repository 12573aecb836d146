//! The C¹ roundings of the gap's max and min switches (docs/model.md §3), with the piece
//! that gives each value, so that a probe can freeze it.

/// Rounding band of the max/min switches in [`super::MeshSetup::contact_gap`], m.
///
/// 1 µm: small against the tooth overlaps it decides (0.1–0.2 mm at the papers'
/// interference) and against the teeth's own compliance under load (line loads of
/// 10⁴–10⁵ N/m over c′ ≈ 1.4·10¹⁰ N/m² give 1–7 µm), but wide against the finite-
/// difference steps of the linearisation (0.1 µm), so the Jacobian is resolved.
pub const CONTACT_SMOOTHING: f64 = 1e-6;

/// max(a, b) rounded over |a − b| < `width` by a parabola (C¹; exact outside the band,
/// at most `width`/4 above max(a, b) inside it). `width = 0` is the plain max.
pub fn smooth_max(a: f64, b: f64, width: f64) -> f64 {
    rounded_max(a, b, width, None).0
}

/// Which piece of a rounded max (or min) gives its value: the first argument, the
/// second, or the parabola inside the band.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Piece {
    A,
    B,
    Band,
}

/// [`smooth_max`] with the piece that gives it; with `frozen`, that piece's formula
/// whatever a and b are. The pieces meet with equal values and slopes at the band's
/// edges, so a piece frozen at a point has that point's value and gradient there, but
/// none of the jumps of the second derivative that the rounding has at the edges (a
/// central difference across such a jump is off by O(step / width)).
pub(super) fn rounded_max(a: f64, b: f64, width: f64, frozen: Option<Piece>) -> (f64, Piece) {
    let d = a - b;
    let piece = frozen.unwrap_or(if d.abs() >= width {
        if a.max(b) == a {
            Piece::A
        } else {
            Piece::B
        }
    } else {
        Piece::Band
    });
    let value = match (frozen, piece) {
        (None, Piece::A | Piece::B) => a.max(b),
        (Some(_), Piece::A) => a,
        (Some(_), Piece::B) => b,
        (_, Piece::Band) => 0.5 * (a + b) + d * d / (4.0 * width) + width / 4.0,
    };
    (value, piece)
}

/// [`smooth_min`] with the piece that gives it, like [`rounded_max`].
pub(super) fn rounded_min(a: f64, b: f64, width: f64, frozen: Option<Piece>) -> (f64, Piece) {
    let (value, piece) = rounded_max(-a, -b, width, frozen);
    (-value, piece)
}

/// min(a, b) rounded like [`smooth_max`].
pub fn smooth_min(a: f64, b: f64, width: f64) -> f64 {
    -smooth_max(-a, -b, width)
}
