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
use super::pose::{polar, wrap, ToothPose};
use crate::geometry::involute::inv_at;
use crate::geometry::DriveGeometry;

/// The two flanks of a flexspline tooth.
///
/// With the cam turning counter-clockwise and a positive output torque, the
/// circular spline bears on the flank that faces +φ, whichever member is fixed:
/// that is the working flank.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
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
}

impl MeshSetup<'_> {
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
        let s = flank.side();
        let fs = &self.geometry.flexspline;
        let cs = &self.geometry.circular;
        let pitch_b = cs.angular_pitch();
        let space = (pose.deformed_angle() / pitch_b).round() * pitch_b;
        let (cs_in, cs_out) = cs.flank_range();
        let (fs_in, fs_out) = fs.flank_range();
        let cs_theta = cs.half_angle_at_pitch() + crate::geometry::involute::inv(cs.rack.alpha);
        let fs_theta = fs.half_angle_at_pitch() + crate::geometry::involute::inv(fs.rack.alpha);

        // (a) A flexspline flank point at radius r against the circular-spline flank.
        let fs_point_gap = |r: f64| -> f64 {
            let theta0 = pose.center_angle + s * (fs_theta - inv_at(fs.base_radius, r));
            let (rho, th) = polar(pose.place(r, theta0));
            if rho > cs_out || (rho < cs_in && width == 0.0) {
                return f64::INFINITY;
            }
            let flank_angle =
                space + s * (cs_theta - inv_at(cs.base_radius, rho.max(cs.base_radius)));
            let g = cs.base_radius * s * wrap(flank_angle - th);
            if width > 0.0 {
                // Continuous form: a point can escape along the flank normal or
                // radially inside the tip circle, whichever is shorter.
                smooth_max(g, cs_in - rho, width)
            } else {
                g
            }
        };
        let n = self.samples.max(2);
        let radius = |i: usize| fs_in + (fs_out - fs_in) * i as f64 / (n - 1) as f64;
        let sampled: Vec<f64> = (0..n).map(|i| fs_point_gap(radius(i))).collect();
        let mut best = sampled.iter().copied().fold(f64::INFINITY, f64::min);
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
            let edge = |far: f64| -> f64 {
                if fs_point_gap(far).is_finite() {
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
            let lo = edge(radius(i.saturating_sub(1)));
            let hi = edge(radius((i + 1).min(n - 1)));
            // (Not rounded between local minima: which samples are local minima
            // changes discretely, so a rounding would switch on and off.)
            best = golden_min(&fs_point_gap, lo, hi).min(here).min(before);
        }

        // (b) The circular spline's tip corner against the flexspline flank.
        let corner_angle = space + s * (cs_theta - inv_at(cs.base_radius, cs_in));
        let corner = [cs_in * corner_angle.cos(), cs_in * corner_angle.sin()];
        let (rho, th) = polar(pose.unplace(corner));
        if rho >= fs_in && (rho <= fs_out || width > 0.0) {
            let flank_angle = pose.center_angle + s * (fs_theta - inv_at(fs.base_radius, rho));
            let mut corner_gap = fs.base_radius * s * wrap(th - flank_angle);
            if width > 0.0 {
                // Continuous form: beyond the flexspline's tip circle the corner is
                // radially clear of the flank by ρ − r_a.
                corner_gap = smooth_max(corner_gap, rho - fs_out, width);
            }
            best = if best.is_finite() {
                smooth_min(best, corner_gap, width)
            } else {
                corner_gap
            };
        }
        best.is_finite().then_some(best)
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
        let s = flank.side();
        let fs = &self.geometry.flexspline;
        let cs = &self.geometry.circular;
        let tip = fs.tip_radius;
        let theta0 = pose.center_angle
            + s * (fs.half_angle_at_pitch() + crate::geometry::involute::inv(fs.rack.alpha)
                - inv_at(fs.base_radius, tip));
        let (rho, th) = polar(pose.place(tip, theta0));
        let radial = cs.tip_radius - rho;
        // Normal distance of the flexspline's tip corner to the circular-spline flank's
        // involute, continued inside the tip circle: where the corner is radially clear
        // but faces a tooth space it is this far from the circular spline's tip corner
        // (and the flank gap proper, which needs the corner beyond the tip circle, is
        // out of mesh). It takes over from the flank gap continuously as the corner
        // crosses the tip circle.
        let tip_gap = {
            let pitch_b = cs.angular_pitch();
            let space = (pose.deformed_angle() / pitch_b).round() * pitch_b;
            let cs_theta = cs.half_angle_at_pitch() + crate::geometry::involute::inv(cs.rack.alpha);
            let flank_angle =
                space + s * (cs_theta - inv_at(cs.base_radius, rho.max(cs.base_radius)));
            cs.base_radius * s * wrap(flank_angle - th)
        };
        if width > 0.0 {
            // Radially clear by more than ten rounding widths: out of mesh; the
            // radial clearance (this hides the jump of the nearest tooth space half
            // a pitch away, and no contact is possible there).
            if radial >= 10.0 * width {
                return radial;
            }
            // The continuous flank gap already lets every point escape radially.
            return match self.flank_gap_smoothed(pose, flank, width) {
                Some(g) => smooth_max(g, radial, width),
                None => radial,
            };
        }
        let flank_gap = match self.flank_gap_smoothed(pose, flank, width) {
            Some(g) if radial >= 0.0 => g.min(tip_gap),
            Some(g) => g,
            None => tip_gap,
        };
        flank_gap.max(radial)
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
    let d = a - b;
    if d.abs() >= width {
        a.max(b)
    } else {
        0.5 * (a + b) + d * d / (4.0 * width) + width / 4.0
    }
}

/// min(a, b) rounded like [`smooth_max`].
pub fn smooth_min(a: f64, b: f64, width: f64) -> f64 {
    -smooth_max(-a, -b, width)
}

/// Golden-section search for the minimum of `f` on [a, b].
fn golden_min(f: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    if a == b {
        return f(a);
    }
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let mut c = b - g * (b - a);
    let mut d = a + g * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..28 {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = f(d);
        }
    }
    fc.min(fd)
}
