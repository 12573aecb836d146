//! A contact gap searched once and its probe: the search's branches frozen, so that the
//! gap is evaluated at nearby poses in closed form for its derivatives (docs/model.md §3).

use super::frame::{FlankFit, FlankFrame};
use super::smooth::{rounded_min, Piece};
use super::*;

/// A contact gap searched at one pose ([`MeshSetup::contact_gap_search`]): its value
/// and what the flank search found, from which [`GapSearch::probe`] builds the
/// [`GapProbe`] without searching again.
#[derive(Debug, Clone, Copy)]
pub struct GapSearch<'a> {
    pub(super) frame: FlankFrame<'a>,
    /// The pose searched.
    pub(super) pose: ToothPose,
    /// The flexspline tip corner's radial clearance g_r, m.
    pub(super) radial: f64,
    /// The flank search and the piece of the rounded max of the flank gap and the
    /// radial clearance; `None` where the tooth is radially clear (by ten widths).
    pub(super) fit: Option<(FlankFit, Piece)>,
    /// The contact gap, m.
    pub(super) value: f64,
}

impl<'a> GapSearch<'a> {
    /// The gap: [`MeshSetup::contact_gap_smoothed`] at the searched pose.
    pub fn value(&self) -> f64 {
        self.value
    }

    /// The flexspline tip corner's radial clearance g_r at the searched pose, m: where
    /// it is ten rounding widths or more, the gap is this clearance without a flank
    /// search (out of mesh).
    pub fn radial_clearance(&self) -> f64 {
        self.radial
    }

    /// The [`GapProbe`] at the searched pose: the search's branches frozen, with the
    /// minimiser r* of branch (a) refined beyond the search's tolerance by a second
    /// minimiser's run inside the first one's last bracket, to `POLISH_XTOL`. (Where
    /// r* sits in a rounding band the gap at a fixed r has a large ∂²d/∂r∂p, ≈ 1/width,
    /// and the frozen gradient's error ∂²d/∂r∂p·δr from the search's δr ≈ 10⁻¹⁰ m was
    /// ~10⁻⁴ of the gradient — enough to break the mirror symmetry of the two flanks'
    /// loads at zero torque.) Equal, bit for bit, to a probe searched afresh at that
    /// pose.
    pub fn probe(&self) -> GapProbe<'a> {
        let (frame, pose) = (self.frame, &self.pose);
        let Some((mut fit, outer)) = self.fit else {
            return GapProbe {
                frame,
                shape: Shape::Radial,
                value: self.value,
                offset: 0.0,
                base: BasePoints::at(&frame, pose, None),
            };
        };
        if let (Some((r, _)), Some([a, b])) = (fit.point, fit.bracket) {
            let f = |r: f64| frame.point_gap(pose, r, true);
            let (better, at, _) = brent_argmin(&f, a, b, POLISH_XTOL);
            if better <= f(r) {
                fit.point = Some((at, frame.point_gap_with(pose, at, true, None).1));
            }
        }
        let shape = Shape::Flank {
            point: fit.point,
            corner: fit.corner,
            join: fit.join,
            outer,
            radially_clear: self.radial >= 0.0,
        };
        let mut probe = GapProbe {
            frame,
            shape,
            value: self.value,
            offset: 0.0,
            base: BasePoints::at(&frame, pose, fit.point.map(|(r, _)| r)),
        };
        // The frozen gap at the base differs from the searched one where r* was
        // polished (by ½ ∂²d/∂r² δr², ≲ 10⁻¹⁴ m); shift it onto the searched value.
        probe.offset = self.value - probe.eval(pose);
        probe
    }
}

/// A contact gap evaluated once with the full search of
/// [`MeshSetup::contact_gap_smoothed`], with the structure of its result frozen so that
/// it can be re-evaluated at nearby poses in closed form.
///
/// The gap is g(p) = min over the flexspline flank radius r of d(r, p) (branch (a)),
/// combined with the tip-corner distance c(p) (branch (b)) and the radial clearance
/// g_r(p) by the C¹ roundings [`smooth_min`] / [`smooth_max`]. By the envelope theorem,
/// at an interior minimiser r* (∂d/∂r = 0) or at a fixed end of the flank
/// (r* = r_f or r_a, which do not move with the pose), dg/dp = ∂d/∂p (r*, p): the
/// minimiser's own shift with the pose changes the minimum only at second order. So
/// [`GapProbe::eval`] evaluates d at the frozen r* (no search), with the base pose's
/// branches — which of (a) and (b) enter, the out-of-mesh cut-off, the nearest tooth
/// space of the circular spline, and which piece of each rounding (the plain max/min
/// or the parabola; see [`smooth_max`]) gives the value. The pieces meet with equal
/// values and slopes, so the frozen gap has the searched gap's value and gradient at
/// the base pose; freezing them keeps the kinks of the roundings' second derivatives
/// out of the differences (r* of a minimum inside a rounding band sits at the band's
/// edge). Central differences of it about the base pose thus give the gradient of the
/// searched gap, at a few closed-form evaluations instead of a search each.
///
/// Away from the base pose the frozen value follows the base's branches even where
/// the search would switch (the annulus cut-off is not applied): the continuation a
/// derivative means, not a gap.
#[derive(Debug, Clone, Copy)]
pub struct GapProbe<'a> {
    frame: FlankFrame<'a>,
    shape: Shape,
    value: f64,
    /// Searched minus frozen gap at the base pose, m.
    offset: f64,
    /// The pose-independent points of the base pose's tooth.
    base: BasePoints,
}

/// The points of a probe's tooth that do not move with its displacement, only with its
/// centre line (the pose's, whose windup differences shift it): the flexspline's tip
/// corner and frozen flank point r* in the undeformed tooth, and the circular spline's
/// tip corner. [`GapProbe::eval`] takes them where the centre line is the base pose's,
/// which spares three of its five sines and cosines, bit for bit.
#[derive(Debug, Clone, Copy)]
struct BasePoints {
    center_angle: f64,
    tip: Point,
    point: Option<Point>,
    cs_corner: Point,
}

impl BasePoints {
    pub(super) fn at(frame: &FlankFrame, pose: &ToothPose, r: Option<f64>) -> Self {
        BasePoints {
            center_angle: pose.center_angle,
            tip: frame.fs_flank_point(pose, frame.geometry.flexspline.tip_radius),
            point: r.map(|r| frame.fs_flank_point(pose, r)),
            cs_corner: frame.cs_corner(),
        }
    }
}

impl GapProbe<'_> {
    /// The gap at the base pose: [`MeshSetup::contact_gap_smoothed`] exactly.
    pub fn value(&self) -> f64 {
        self.value
    }

    /// The gap at `pose` with the base pose's frozen minimiser and branches (see
    /// [`GapProbe`]); equal to [`GapProbe::value`] at the base pose.
    pub fn eval(&self, pose: &ToothPose) -> f64 {
        let frame = &self.frame;
        let base = &self.base;
        let same = pose.center_angle == base.center_angle;
        let fs_tip = if same {
            base.tip
        } else {
            frame.fs_flank_point(pose, frame.geometry.flexspline.tip_radius)
        };
        let (radial, tip_gap) = frame.tip_corner_from(pose, fs_tip);
        self.offset
            + match self.shape {
                Shape::Radial => radial,
                Shape::Flank {
                    point,
                    corner,
                    join,
                    outer,
                    radially_clear,
                } => {
                    let a = point.map(|(r, piece)| {
                        let p0 = match base.point {
                            Some(p0) if same => p0,
                            _ => frame.fs_flank_point(pose, r),
                        };
                        frame
                            .placed_point_gap(pose.place_point(p0), false, Some(piece))
                            .0
                    });
                    let b = corner
                        .map(|piece| frame.corner_gap_with(pose, Some(piece), base.cs_corner).1);
                    let flank = match (a, b) {
                        (Some(a), Some(b)) => Some(rounded_min(a, b, frame.width, Some(join)).0),
                        (a, None) => a,
                        (None, b) => b,
                    };
                    frame
                        .combine(radial, tip_gap, flank, radially_clear, Some(outer))
                        .0
                }
            }
    }
}

/// Which branches make up a contact gap (see [`GapProbe`]).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Shape {
    /// Radially clear by more than ten rounding widths: the radial clearance alone.
    Radial,
    /// The flank gap against the radial clearance.
    Flank {
        /// Flank radius r* of the flexspline point with the smallest gap (branch (a)),
        /// if any point lies in the circular spline's annulus, m, and the piece of its
        /// rounded max of normal and radial escape.
        point: Option<(f64, Piece)>,
        /// The piece of the circular spline's tip corner's rounded gap (branch (b)),
        /// if the corner faces the flank.
        corner: Option<Piece>,
        /// The piece of the rounded min of (a) and (b), where both enter.
        join: Piece,
        /// The piece of the rounded max of the flank gap and the radial clearance.
        outer: Piece,
        /// Whether the flexspline's tip corner is inside the circular spline's tip
        /// circle (g_r ≥ 0; decides the exact gap's hard switches at `width = 0`).
        radially_clear: bool,
    },
}

/// The tolerance of the gap probe's second run for r* ([`GapSearch::probe`]), m. In
/// the rounding band the gap's curvature along the flank is ≈ 1/(2 width) = 5·10⁵ /m,
/// and its values round at ≈ 10⁻¹⁷ m (an angle of order one times the base radius),
/// so r* is determined to √(2·10⁻¹⁷ / 5·10⁵) ≈ 6·10⁻¹² m and no better: a bracket of
/// 4·10⁻¹² m is that, and the gradient's error ∂²d/∂r∂p·δr ≈ 4·10⁻⁶ of it. (The run
/// to 1.4·10⁻⁶ of the first bracket, ≈ 4·10⁻¹⁶ m, took ≈ 26 evaluations a probe on
/// paper-2's wedge efficiency, the last ones comparing rounding.)
const POLISH_XTOL: f64 = 1e-12;
