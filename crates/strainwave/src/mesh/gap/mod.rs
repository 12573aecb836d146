//! The gap function (docs/model.md §3): for each flexspline tooth, each flank and each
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

/// The flank minimiser stops when its bracket is within 4 × this fraction of the
/// starting bracket around the minimiser: 1.4·10⁻⁶ of it, where 28 golden-section steps
/// ended before (≈ 3·10⁻¹⁰ m on the papers' drives).
pub(super) const SEARCH_XTOL: f64 = 0.35e-6;

mod frame;
mod probe;
mod smooth;

use frame::{FlankFit, FlankFrame};
pub use probe::{GapProbe, GapSearch};
use smooth::{rounded_min, Piece};
pub use smooth::{smooth_max, smooth_min, CONTACT_SMOOTHING};
