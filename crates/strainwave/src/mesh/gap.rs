//! The gap function (MODEL.md §3): for each flexspline tooth, each flank and each
//! axial station, the signed normal distance to the circular-spline flank it faces.
//! Negative is overlap.
//!
//! Involutes of one base circle are parallel curves whose normals are tangent to the
//! base circle, so the normal distance from a point P (radius ρ, angle θ) to a flank
//! of base radius r_b is exact in closed form:
//! g = r_b · s · (θ_flank(ρ) − θ),  θ_flank(ρ) = φ_space + s (θ_p + inv α − inv α_ρ),
//! with s = ±1 the side. The gap of a flank pair is the smallest of
//! (a) the distance of the flexspline flank's points (sampled, then refined) to the
//!     circular-spline flank, over the points that lie in the circular spline's
//!     toothed annulus, and
//! (b) the distance of the circular spline's tip corner to the flexspline flank, in
//!     the tooth's own (undeformed) frame.
//! A flank with no point in the other gear's flank range is out of mesh (`None`).

use super::field::DisplacementField;
use super::minimise::{brent_argmin, brent_argmin_beside};
use super::pose::{wrap, Point, ToothPose};
use crate::geometry::involute::{involute_angle_of, involute_point};
use crate::geometry::DriveGeometry;

/// The two flanks of a flexspline tooth.
///
/// With the cam turning counter-clockwise and a positive output torque, the
/// circular spline bears on the flank that faces +φ, whichever member is fixed:
/// that is the working flank.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Flank {
    /// The +φ flank.
    Working,
    /// The −φ flank.
    Opposite,
}

impl Flank {
    /// Both flanks, working first.
    pub const BOTH: [Flank; 2] = [Flank::Working, Flank::Opposite];

    /// The side s = ±1.
    pub fn side(self) -> f64 {
        match self {
            Flank::Working => 1.0,
            Flank::Opposite => -1.0,
        }
    }

    /// Lower-case name for output.
    pub fn name(self) -> &'static str {
        match self {
            Flank::Working => "working",
            Flank::Opposite => "opposite",
        }
    }
}

/// The gaps of one tooth at one axial station: [working, opposite], metres.
pub type FlankGaps = [Option<f64>; 2];

/// Gaps of one tooth over the axial stations.
#[derive(Debug, Clone, PartialEq)]
pub struct ToothGaps {
    /// Tooth index k (0 at the major axis for ψ = 0).
    pub index: usize,
    /// Angle of the tooth centre from the major axis in the undeformed flexspline, rad.
    pub angle: f64,
    /// One entry per axial station.
    pub stations: Vec<FlankGaps>,
}

impl ToothGaps {
    /// Total overlap at a station: the sum of both flanks' overlaps (positive), m.
    pub fn overlap(&self, station: usize) -> f64 {
        self.stations[station]
            .iter()
            .map(|g| g.map_or(0.0, |g| (-g).max(0.0)))
            .sum()
    }
}

/// Gaps of every tooth of the drive at one generator angle.
#[derive(Debug, Clone, PartialEq)]
pub struct GapTable {
    /// Generator angle ψ, rad (from the circular spline).
    pub psi: f64,
    /// Axial stations, metres from the open end.
    pub stations: Vec<f64>,
    /// One entry per flexspline tooth.
    pub teeth: Vec<ToothGaps>,
}

/// Inputs of the gap computation that do not change from tooth to tooth.
#[derive(Debug, Clone, Copy)]
pub struct MeshSetup<'a> {
    /// Gear geometry.
    pub geometry: &'a DriveGeometry,
    /// Rotation of the flexspline relative to the circular spline from the kinematics
    /// (see [`crate::kinematics::flexspline_turn`]), rad.
    pub flexspline_turn: f64,
    /// Windup: extra elastic rotation of the flexspline, rad.
    pub windup: f64,
    /// Generator angle ψ from the circular spline, rad.
    pub psi: f64,
    /// Sample points along a flank.
    pub samples: usize,
    /// The samples' radii and angles, if tabled for this geometry and `samples`
    /// ([`FlankSamples`]; the same gaps, to rounding, without the table).
    pub sample_table: Option<&'a FlankSamples>,
}

/// The flexspline flank's sample radii r_i, evenly from its form to its tip radius,
/// with (sin, cos) of their polar angles from the tooth's centre line on the working
/// side, φ_i = θ_p + inv α − inv α(r_i). They are the same for every tooth, flank and
/// pose, so with the table a sample of the flank search costs no `acos` and no
/// `sincos` of its own: the point is turned onto the tooth's centre line by the one
/// rotation of the pose.
#[derive(Debug, Clone, PartialEq)]
pub struct FlankSamples {
    radii: Vec<f64>,
    angles: Vec<(f64, f64)>,
}

impl FlankSamples {
    /// The table of `n` (at least 2) samples of `geometry`'s flexspline flank.
    pub fn new(geometry: &DriveGeometry, n: usize) -> Self {
        let fs = &geometry.flexspline;
        let n = n.max(2);
        let radii: Vec<f64> = (0..n)
            .map(|i| sample_radius(fs.flank_range(), n, i))
            .collect();
        let angles = radii
            .iter()
            .map(|&r| fs.involute_half_angle(r).sin_cos())
            .collect();
        FlankSamples { radii, angles }
    }
}

/// Sample `i` of `n` evenly spaced radii over the flank `(from, to)`, m.
fn sample_radius((from, to): (f64, f64), n: usize, i: usize) -> f64 {
    from + (to - from) * i as f64 / (n - 1) as f64
}

impl<'a> MeshSetup<'a> {
    /// The same setup with the windup changed by `delta`.
    pub fn clone_with_windup(&self, delta: f64) -> Self {
        MeshSetup {
            windup: self.windup + delta,
            ..*self
        }
    }

    /// Angle of tooth `k`'s centre line in the circular spline's frame, and its
    /// material angle from the major axis.
    pub fn tooth_angles(&self, k: usize) -> (f64, f64) {
        let fs = &self.geometry.flexspline;
        let material = k as f64 * fs.angular_pitch();
        let center = material + self.flexspline_turn + self.windup;
        (center, wrap(center - self.psi))
    }

    /// Pose of tooth `k` at axial station `z` in the field.
    pub fn pose(&self, k: usize, z: f64, field: &dyn DisplacementField) -> (ToothPose, f64) {
        let (center, from_major) = self.tooth_angles(k);
        let d = field.at(from_major, z);
        (
            ToothPose::new(center, self.geometry.mid_radius, &d),
            from_major,
        )
    }

    /// The gap of one flank of a posed tooth, or `None` if it is out of mesh.
    pub fn flank_gap(&self, pose: &ToothPose, flank: Flank) -> Option<f64> {
        self.flank_gap_smoothed(pose, flank, 0.0)
    }

    /// [`Self::flank_gap`] with the switch between the flank points (a) and the tip
    /// corner (b) rounded by [`smooth_min`] of width `width` (m; 0 for the exact min).
    pub fn flank_gap_smoothed(&self, pose: &ToothPose, flank: Flank, width: f64) -> Option<f64> {
        let frame = FlankFrame::new(self.geometry, pose, flank, width);
        self.flank_search(&frame, pose).value
    }

    /// The search behind [`Self::flank_gap_smoothed`]: its value and where it was found.
    fn flank_search(&self, frame: &FlankFrame, pose: &ToothPose) -> FlankFit {
        let (fs_in, fs_out) = (frame.fs_in, frame.fs_out);
        // (a) A flexspline flank point at radius r against the circular-spline flank.
        let fs_point_gap = |r: f64| -> f64 { frame.point_gap(pose, r, true) };
        let n = self.samples.max(2);
        let radius = |i: usize| sample_radius((fs_in, fs_out), n, i);
        let sampled: Vec<f64> = match self.sample_table.filter(|t| t.radii.len() == n) {
            Some(table) => {
                let centre = pose.center_angle.sin_cos();
                (0..n)
                    .map(|i| frame.sample_gap(pose, table, i, centre))
                    .collect()
            }
            None => (0..n).map(|i| fs_point_gap(radius(i))).collect(),
        };
        let mut best = sampled.iter().copied().fold(f64::INFINITY, f64::min);
        // The flank radius of `best` (the hard min below keeps a single arg-min).
        let mut best_r = sampled
            .iter()
            .position(|&g| g == best)
            .map_or(fs_in, radius);
        // The minimiser's final bracket around `best_r`, if it came from one.
        let mut best_bracket = None;
        // Refine every local minimum of the samples between its neighbours (clamped at
        // the ends of the flank): refining only the best sample made the gap jump by
        // the sampling error of the other minimum when the two traded places, and
        // refining only inside made it jump when the best sample reached an end. A
        // neighbour outside the circular spline's annulus (infinite gap) is first moved
        // onto the annulus' edge by bisection, so that the search keeps the finite part
        // of the bracket.
        for i in 0..n {
            let here = sampled[i];
            let left = if i > 0 { sampled[i - 1] } else { f64::INFINITY };
            let right = if i + 1 < n {
                sampled[i + 1]
            } else {
                f64::INFINITY
            };
            if !(here.is_finite() && here <= left && here <= right) {
                continue;
            }
            let before = best;
            let mid = radius(i);
            // The neighbour's sample j, or the annulus' edge between it and sample i.
            let edge = |j: usize| -> f64 {
                let far = radius(j);
                if sampled[j].is_finite() {
                    return far;
                }
                let (mut inside, mut outside) = (mid, far);
                for _ in 0..40 {
                    let m = 0.5 * (inside + outside);
                    if fs_point_gap(m).is_finite() {
                        inside = m;
                    } else {
                        outside = m;
                    }
                }
                inside
            };
            let lo = edge(i.saturating_sub(1));
            let hi = edge((i + 1).min(n - 1));
            // (Not rounded between local minima: which samples are local minima
            // changes discretely, so a rounding would switch on and off.)
            // A local minimum at an end sample: the run may stop where the end
            // sample would beat its result (see `brent_argmin_beside`).
            let end = if i == 0 {
                Some((lo, here))
            } else if i + 1 == n {
                Some((hi, here))
            } else {
                None
            };
            let (refined, at, bracket) =
                brent_argmin_beside(&fs_point_gap, lo, hi, SEARCH_XTOL * (hi - lo), end);
            best = refined.min(here).min(before);
            if best == refined {
                best_r = at;
                best_bracket = Some(bracket);
            } else if best == here && here < before {
                best_r = mid;
                best_bracket = None;
            }
        }
        let point = best
            .is_finite()
            .then(|| (best_r, frame.point_gap_with(pose, best_r, true, None).1));

        // (b) The circular spline's tip corner against the flexspline flank.
        let corner = frame.corner_gap(pose);
        let mut join = Piece::A;
        if let Some((corner_gap, _)) = corner {
            best = if best.is_finite() {
                let (g, piece) = rounded_min(best, corner_gap, frame.width, None);
                join = piece;
                g
            } else {
                corner_gap
            };
        }
        FlankFit {
            value: best.is_finite().then_some(best),
            point,
            bracket: best_bracket,
            corner: corner.map(|(_, piece)| piece),
            join,
        }
    }

    /// A gap that is continuous through the edges of the mesh, for the loaded
    /// analysis: the teeth can escape either along the flank normal or radially, so the
    /// penetration is the smaller of the two and the gap is max(g_flank, g_r) with the
    /// radial clearance g_r = r_a,CS − ρ_corner of the flexspline's tip corner on this
    /// side. Where the corner is inside the tip circle (g_r ≥ 0) the flank gap is
    /// replaced by the corner's distance to the involute continued inside, so that a
    /// corner facing a tooth space keeps its flank clearance and one under a tooth's tip
    /// land gets g_r. (This used to return g_r as soon as g_r ≥ 0, which made the gap
    /// jump from a positive flank clearance to ≈ 0 as the corner crossed the tip
    /// circle — a jump that the hat-weighted mean gap of a loaded node sees, and which
    /// made the loaded solve cycle.)
    ///
    /// The two switches of this gap — flank points against tip corner inside the flank
    /// gap, and flank gap against radial clearance — are rounded over a band of
    /// [`CONTACT_SMOOTHING`] (see [`Self::contact_gap_smoothed`]), so that the gap is
    /// C¹ and its linearisation does not jump from one round of the loaded solve to the
    /// next.
    pub fn contact_gap(&self, pose: &ToothPose, flank: Flank) -> f64 {
        self.contact_gap_smoothed(pose, flank, CONTACT_SMOOTHING)
    }

    /// [`Self::contact_gap`] with the max/min switches rounded by [`smooth_max`] /
    /// [`smooth_min`] of width `width` (m); `width = 0` gives the exact, kinked gap.
    /// The rounded gap equals the exact one wherever the two branches differ by more
    /// than `width`, and exceeds it (max) or falls below it (min) by at most `width`/4.
    pub fn contact_gap_smoothed(&self, pose: &ToothPose, flank: Flank, width: f64) -> f64 {
        self.contact_gap_search(pose, flank, width).value()
    }

    /// [`Self::contact_gap_smoothed`] at `pose`, with the structure of the result
    /// frozen for evaluating it at nearby poses without a search: see [`GapProbe`].
    pub fn contact_gap_probe(&self, pose: &ToothPose, flank: Flank, width: f64) -> GapProbe<'a> {
        self.contact_gap_search(pose, flank, width).probe()
    }

    /// The search behind [`Self::contact_gap_smoothed`] and [`Self::contact_gap_probe`]
    /// at `pose`, kept so that a gap searched once can be probed later without a second
    /// search (the probe only adds the polish of the minimiser, see
    /// [`GapSearch::probe`]).
    pub fn contact_gap_search(&self, pose: &ToothPose, flank: Flank, width: f64) -> GapSearch<'a> {
        let frame = FlankFrame::new(self.geometry, pose, flank, width);
        let (radial, tip_gap) = frame.tip_corner(pose);
        // Radially clear by more than ten rounding widths: out of mesh; the radial
        // clearance (this hides the jump of the nearest tooth space half a pitch away,
        // and no contact is possible there).
        let (fit, value) = if width > 0.0 && radial >= 10.0 * width {
            (None, radial)
        } else {
            let fit = self.flank_search(&frame, pose);
            let (value, outer) = frame.combine(radial, tip_gap, fit.value, radial >= 0.0, None);
            (Some((fit, outer)), value)
        };
        GapSearch {
            frame,
            pose: *pose,
            radial,
            fit,
            value,
        }
    }

    /// Gaps of every tooth at the given axial stations.
    pub fn table(&self, field: &dyn DisplacementField, stations: &[f64]) -> GapTable {
        let zg = self.geometry.flexspline.z as usize;
        let teeth = (0..zg)
            .map(|k| {
                let mut angle = 0.0;
                let per_station = stations
                    .iter()
                    .map(|&z| {
                        let (pose, from_major) = self.pose(k, z, field);
                        angle = from_major;
                        [
                            self.flank_gap(&pose, Flank::Working),
                            self.flank_gap(&pose, Flank::Opposite),
                        ]
                    })
                    .collect();
                ToothGaps {
                    index: k,
                    angle,
                    stations: per_station,
                }
            })
            .collect();
        GapTable {
            psi: self.psi,
            stations: stations.to_vec(),
            teeth,
        }
    }
}

/// A contact gap searched at one pose ([`MeshSetup::contact_gap_search`]): its value
/// and what the flank search found, from which [`GapSearch::probe`] builds the
/// [`GapProbe`] without searching again.
#[derive(Debug, Clone, Copy)]
pub struct GapSearch<'a> {
    frame: FlankFrame<'a>,
    /// The pose searched.
    pose: ToothPose,
    /// The flexspline tip corner's radial clearance g_r, m.
    radial: f64,
    /// The flank search and the piece of the rounded max of the flank gap and the
    /// radial clearance; `None` where the tooth is radially clear (by ten widths).
    fit: Option<(FlankFit, Piece)>,
    /// The contact gap, m.
    value: f64,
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
    fn at(frame: &FlankFrame, pose: &ToothPose, r: Option<f64>) -> Self {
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

/// What the flank search found (see [`MeshSetup::flank_gap_smoothed`]).
#[derive(Debug, Clone, Copy, PartialEq)]
struct FlankFit {
    /// The flank gap, `None` out of mesh.
    value: Option<f64>,
    /// Arg-min radius of branch (a), if it is finite, m, with its rounding's piece.
    point: Option<(f64, Piece)>,
    /// The last bracket of the minimiser that found `point`, if one did.
    bracket: Option<[f64; 2]>,
    /// The piece of branch (b)'s rounding, if (b) entered.
    corner: Option<Piece>,
    /// The piece of the rounded min of (a) and (b).
    join: Piece,
}

/// The closed-form pieces of the gap of one flank pair, with the quantities that do
/// not depend on the pose (and the nearest circular-spline tooth space, frozen at the
/// pose the frame was made for).
#[derive(Debug, Clone, Copy)]
struct FlankFrame<'a> {
    geometry: &'a DriveGeometry,
    /// Side s = ±1.
    s: f64,
    /// Rounding width, m.
    width: f64,
    /// Angle of the circular spline's tooth space the tooth faces, rad.
    space: f64,
    /// Circular spline's flank range (tip, form radius), m.
    cs_in: f64,
    cs_out: f64,
    /// Flexspline's flank range (form, tip radius), m.
    fs_in: f64,
    fs_out: f64,
    /// Half tooth angles at the pitch circle plus inv α, rad.
    cs_theta: f64,
    fs_theta: f64,
}

impl<'a> FlankFrame<'a> {
    fn new(geometry: &'a DriveGeometry, pose: &ToothPose, flank: Flank, width: f64) -> Self {
        let fs = &geometry.flexspline;
        let cs = &geometry.circular;
        let pitch_b = cs.angular_pitch();
        let (cs_in, cs_out) = cs.flank_range();
        let (fs_in, fs_out) = fs.flank_range();
        FlankFrame {
            geometry,
            s: flank.side(),
            width,
            space: (pose.deformed_angle() / pitch_b).round() * pitch_b,
            cs_in,
            cs_out,
            fs_in,
            fs_out,
            cs_theta: cs.half_angle_at_pitch() + crate::geometry::involute::inv(cs.rack.alpha),
            fs_theta: fs.half_angle_at_pitch() + crate::geometry::involute::inv(fs.rack.alpha),
        }
    }

    /// The base-circle angle of this flank's circular-spline involute, space + s θ_cs
    /// (see [`involute_angle_of`]).
    fn cs_start(&self) -> f64 {
        self.space + self.s * self.cs_theta
    }

    /// The base-circle angle of the flexspline flank's involute in `pose`'s undeformed
    /// tooth frame, centre + s θ_fs.
    fn fs_start(&self, pose: &ToothPose) -> f64 {
        pose.center_angle + self.s * self.fs_theta
    }

    /// The base-tangent distance of point `p` from the circular-spline flank's involute
    /// (continued inside the base circle): r_b times the angle between that involute
    /// and the one through `p`, positive on the flank's open side.
    fn cs_distance(&self, p: [f64; 2]) -> f64 {
        let (rb, s) = (self.geometry.circular.base_radius, self.s);
        rb * s * wrap(self.cs_start() - involute_angle_of(rb, p, s))
    }

    /// Branch (a): the flexspline flank point at radius `r` against the circular-spline
    /// flank. With `cut`, infinite for a point outside the circular spline's annulus
    /// (beyond its form radius, or inside its tip circle for the exact gap).
    fn point_gap(&self, pose: &ToothPose, r: f64, cut: bool) -> f64 {
        self.point_gap_with(pose, r, cut, None).0
    }

    /// [`Self::point_gap`] with the piece of its rounding (see [`rounded_max`]).
    fn point_gap_with(
        &self,
        pose: &ToothPose,
        r: f64,
        cut: bool,
        frozen: Option<Piece>,
    ) -> (f64, Piece) {
        let p0 = self.fs_flank_point(pose, r);
        self.placed_point_gap(pose.place_point(p0), cut, frozen)
    }

    /// The flexspline flank's point at radius `r` in `pose`'s undeformed tooth.
    fn fs_flank_point(&self, pose: &ToothPose, r: f64) -> Point {
        let fs = &self.geometry.flexspline;
        involute_point(fs.base_radius, r, self.fs_start(pose), self.s)
    }

    /// The circular spline's tip corner on this flank.
    fn cs_corner(&self) -> Point {
        let cs = &self.geometry.circular;
        involute_point(cs.base_radius, self.cs_in, self.cs_start(), self.s)
    }

    /// [`Self::point_gap`] at sample `i` of `table`, with (sin, cos) of the pose's
    /// centre-line angle: the point r_i (cos, sin)(centre + s φ_i) by the angle sum.
    fn sample_gap(
        &self,
        pose: &ToothPose,
        table: &FlankSamples,
        i: usize,
        (sc, cc): (f64, f64),
    ) -> f64 {
        let r = table.radii[i];
        let (sp, cp) = table.angles[i];
        let sp = self.s * sp;
        let p0 = [r * (cc * cp - sc * sp), r * (sc * cp + cc * sp)];
        self.placed_point_gap(pose.place_point(p0), true, None).0
    }

    /// Branch (a) for the flexspline flank point already placed at `p`.
    fn placed_point_gap(&self, p: [f64; 2], cut: bool, frozen: Option<Piece>) -> (f64, Piece) {
        let width = self.width;
        let rho = (p[0] * p[0] + p[1] * p[1]).sqrt();
        if cut && (rho > self.cs_out || (rho < self.cs_in && width == 0.0)) {
            return (f64::INFINITY, Piece::A);
        }
        let g = self.cs_distance(p);
        if width > 0.0 {
            // Continuous form: a point can escape along the flank normal or
            // radially inside the tip circle, whichever is shorter.
            rounded_max(g, self.cs_in - rho, width, frozen)
        } else {
            (g, Piece::A)
        }
    }

    /// Branch (b): the circular spline's tip corner against the flexspline flank, in
    /// the tooth's own (undeformed) frame, if the corner faces the flank, with the
    /// piece of its rounding.
    fn corner_gap(&self, pose: &ToothPose) -> Option<(f64, Piece)> {
        let (rho, gap, piece) = self.corner_gap_with(pose, None, self.cs_corner());
        (rho >= self.fs_in && (rho <= self.fs_out || self.width > 0.0)).then_some((gap, piece))
    }

    /// [`Self::corner_gap`] whether or not the corner faces the flank, with the
    /// corner's radius in the tooth's frame, and its rounding's piece `frozen` if given;
    /// `corner` is [`Self::cs_corner`].
    fn corner_gap_with(
        &self,
        pose: &ToothPose,
        frozen: Option<Piece>,
        corner: Point,
    ) -> (f64, f64, Piece) {
        let (fs, s) = (&self.geometry.flexspline, self.s);
        let q = pose.unplace(corner);
        let rho = (q[0] * q[0] + q[1] * q[1]).sqrt();
        // The base-tangent distance from the flexspline flank's involute.
        let own = involute_angle_of(fs.base_radius, q, s);
        let corner_gap = fs.base_radius * s * wrap(own - self.fs_start(pose));
        if self.width > 0.0 {
            // Continuous form: beyond the flexspline's tip circle the corner is
            // radially clear of the flank by ρ − r_a.
            let (g, piece) = rounded_max(corner_gap, rho - self.fs_out, self.width, frozen);
            (rho, g, piece)
        } else {
            (rho, corner_gap, Piece::A)
        }
    }

    /// The flexspline's tip corner: its radial clearance g_r = r_a,CS − ρ and its
    /// normal distance to the circular-spline flank's involute continued inside the
    /// tip circle. Where the corner is radially clear but faces a tooth space it is
    /// this far from the circular spline's tip corner (and the flank gap proper, which
    /// needs the corner beyond the tip circle, is out of mesh). It takes over from the
    /// flank gap continuously as the corner crosses the tip circle.
    fn tip_corner(&self, pose: &ToothPose) -> (f64, f64) {
        let tip = self.fs_flank_point(pose, self.geometry.flexspline.tip_radius);
        self.tip_corner_from(pose, tip)
    }

    /// [`Self::tip_corner`] with the flexspline's tip corner in the undeformed tooth,
    /// [`Self::fs_flank_point`] at the tip radius, given.
    fn tip_corner_from(&self, pose: &ToothPose, tip: Point) -> (f64, f64) {
        let cs = &self.geometry.circular;
        let p = pose.place_point(tip);
        let rho = (p[0] * p[0] + p[1] * p[1]).sqrt();
        (cs.tip_radius - rho, self.cs_distance(p))
    }

    /// The contact gap from the flank gap (`None` out of mesh) and the tip corner's
    /// radial clearance and involute distance (see [`MeshSetup::contact_gap`]), with
    /// the piece of the rounded max (`frozen` if given).
    fn combine(
        &self,
        radial: f64,
        tip_gap: f64,
        flank: Option<f64>,
        radially_clear: bool,
        frozen: Option<Piece>,
    ) -> (f64, Piece) {
        if self.width > 0.0 {
            // The continuous flank gap already lets every point escape radially.
            return match flank {
                Some(g) => rounded_max(g, radial, self.width, frozen),
                None => (radial, Piece::B),
            };
        }
        let flank_gap = match flank {
            Some(g) if radially_clear => g.min(tip_gap),
            Some(g) => g,
            None => tip_gap,
        };
        (flank_gap.max(radial), Piece::A)
    }
}

/// Rounding band of the max/min switches in [`MeshSetup::contact_gap`], m.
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
enum Piece {
    A,
    B,
    Band,
}

/// [`smooth_max`] with the piece that gives it; with `frozen`, that piece's formula
/// whatever a and b are. The pieces meet with equal values and slopes at the band's
/// edges, so a piece frozen at a point has that point's value and gradient there, but
/// none of the jumps of the second derivative that the rounding has at the edges (a
/// central difference across such a jump is off by O(step / width)).
fn rounded_max(a: f64, b: f64, width: f64, frozen: Option<Piece>) -> (f64, Piece) {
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
fn rounded_min(a: f64, b: f64, width: f64, frozen: Option<Piece>) -> (f64, Piece) {
    let (value, piece) = rounded_max(-a, -b, width, frozen);
    (-value, piece)
}

/// min(a, b) rounded like [`smooth_max`].
pub fn smooth_min(a: f64, b: f64, width: f64) -> f64 {
    -smooth_max(-a, -b, width)
}

/// The tolerance of the gap probe's second run for r* ([`GapSearch::probe`]), m. In
/// the rounding band the gap's curvature along the flank is ≈ 1/(2 width) = 5·10⁵ /m,
/// and its values round at ≈ 10⁻¹⁷ m (an angle of order one times the base radius),
/// so r* is determined to √(2·10⁻¹⁷ / 5·10⁵) ≈ 6·10⁻¹² m and no better: a bracket of
/// 4·10⁻¹² m is that, and the gradient's error ∂²d/∂r∂p·δr ≈ 4·10⁻⁶ of it. (The run
/// to 1.4·10⁻⁶ of the first bracket, ≈ 4·10⁻¹⁶ m, took ≈ 26 evaluations a probe on
/// paper-2's wedge efficiency, the last ones comparing rounding.)
const POLISH_XTOL: f64 = 1e-12;

/// The flank minimiser stops when its bracket is within 4 × this fraction of the
/// starting bracket around the minimiser: 1.4·10⁻⁶ of it, where 28 golden-section steps
/// ended before (≈ 3·10⁻¹⁰ m on the papers' drives).
pub(super) const SEARCH_XTOL: f64 = 0.35e-6;
