//! The closed-form pieces of the gap of one flank pair (docs/model.md §3): the involute
//! distances of the flexspline's flank points and of the circular spline's tip corner.

use super::smooth::{rounded_max, Piece};
use super::*;

/// What the flank search found (see [`MeshSetup::flank_gap_smoothed`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct FlankFit {
    /// The flank gap, `None` out of mesh.
    pub(super) value: Option<f64>,
    /// Arg-min radius of branch (a), if it is finite, m, with its rounding's piece.
    pub(super) point: Option<(f64, Piece)>,
    /// The last bracket of the minimiser that found `point`, if one did.
    pub(super) bracket: Option<[f64; 2]>,
    /// The piece of branch (b)'s rounding, if (b) entered.
    pub(super) corner: Option<Piece>,
    /// The piece of the rounded min of (a) and (b).
    pub(super) join: Piece,
}

/// The closed-form pieces of the gap of one flank pair, with the quantities that do
/// not depend on the pose (and the nearest circular-spline tooth space, frozen at the
/// pose the frame was made for).
#[derive(Debug, Clone, Copy)]
pub(super) struct FlankFrame<'a> {
    pub(super) geometry: &'a DriveGeometry,
    /// Side s = ±1.
    pub(super) s: f64,
    /// Rounding width, m.
    pub(super) width: f64,
    /// Angle of the circular spline's tooth space the tooth faces, rad.
    pub(super) space: f64,
    /// Circular spline's flank range (tip, form radius), m.
    pub(super) cs_in: f64,
    pub(super) cs_out: f64,
    /// Flexspline's flank range (form, tip radius), m.
    pub(super) fs_in: f64,
    pub(super) fs_out: f64,
    /// Half tooth angles at the pitch circle plus inv α, rad.
    pub(super) cs_theta: f64,
    pub(super) fs_theta: f64,
}

impl<'a> FlankFrame<'a> {
    pub(super) fn new(
        geometry: &'a DriveGeometry,
        pose: &ToothPose,
        flank: Flank,
        width: f64,
    ) -> Self {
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
    pub(super) fn cs_start(&self) -> f64 {
        self.space + self.s * self.cs_theta
    }

    /// The base-circle angle of the flexspline flank's involute in `pose`'s undeformed
    /// tooth frame, centre + s θ_fs.
    pub(super) fn fs_start(&self, pose: &ToothPose) -> f64 {
        pose.center_angle + self.s * self.fs_theta
    }

    /// The base-tangent distance of point `p` from the circular-spline flank's involute
    /// (continued inside the base circle): r_b times the angle between that involute
    /// and the one through `p`, positive on the flank's open side.
    pub(super) fn cs_distance(&self, p: [f64; 2]) -> f64 {
        let (rb, s) = (self.geometry.circular.base_radius, self.s);
        rb * s * wrap(self.cs_start() - involute_angle_of(rb, p, s))
    }

    /// Branch (a): the flexspline flank point at radius `r` against the circular-spline
    /// flank. With `cut`, infinite for a point outside the circular spline's annulus
    /// (beyond its form radius, or inside its tip circle for the exact gap).
    pub(super) fn point_gap(&self, pose: &ToothPose, r: f64, cut: bool) -> f64 {
        self.point_gap_with(pose, r, cut, None).0
    }

    /// [`Self::point_gap`] with the piece of its rounding (see [`rounded_max`]).
    pub(super) fn point_gap_with(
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
    pub(super) fn fs_flank_point(&self, pose: &ToothPose, r: f64) -> Point {
        let fs = &self.geometry.flexspline;
        involute_point(fs.base_radius, r, self.fs_start(pose), self.s)
    }

    /// The circular spline's tip corner on this flank.
    pub(super) fn cs_corner(&self) -> Point {
        let cs = &self.geometry.circular;
        involute_point(cs.base_radius, self.cs_in, self.cs_start(), self.s)
    }

    /// [`Self::point_gap`] at sample `i` of `table`, with (sin, cos) of the pose's
    /// centre-line angle: the point r_i (cos, sin)(centre + s φ_i) by the angle sum.
    pub(super) fn sample_gap(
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
    pub(super) fn placed_point_gap(
        &self,
        p: [f64; 2],
        cut: bool,
        frozen: Option<Piece>,
    ) -> (f64, Piece) {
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
    pub(super) fn corner_gap(&self, pose: &ToothPose) -> Option<(f64, Piece)> {
        let (rho, gap, piece) = self.corner_gap_with(pose, None, self.cs_corner());
        (rho >= self.fs_in && (rho <= self.fs_out || self.width > 0.0)).then_some((gap, piece))
    }

    /// [`Self::corner_gap`] whether or not the corner faces the flank, with the
    /// corner's radius in the tooth's frame, and its rounding's piece `frozen` if given;
    /// `corner` is [`Self::cs_corner`].
    pub(super) fn corner_gap_with(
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
    pub(super) fn tip_corner(&self, pose: &ToothPose) -> (f64, f64) {
        let tip = self.fs_flank_point(pose, self.geometry.flexspline.tip_radius);
        self.tip_corner_from(pose, tip)
    }

    /// [`Self::tip_corner`] with the flexspline's tip corner in the undeformed tooth,
    /// [`Self::fs_flank_point`] at the tip radius, given.
    pub(super) fn tip_corner_from(&self, pose: &ToothPose, tip: Point) -> (f64, f64) {
        let cs = &self.geometry.circular;
        let p = pose.place_point(tip);
        let rho = (p[0] * p[0] + p[1] * p[1]).sqrt();
        (cs.tip_radius - rho, self.cs_distance(p))
    }

    /// The contact gap from the flank gap (`None` out of mesh) and the tip corner's
    /// radial clearance and involute distance (see [`MeshSetup::contact_gap`]), with
    /// the piece of the rounded max (`frozen` if given).
    pub(super) fn combine(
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
