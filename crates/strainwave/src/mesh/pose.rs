//! The pose of a flexspline tooth (docs/model.md §3): the tooth is rigid and rides on the
//! deformed mid-surface; its root point moves by (w, v) and its axis turns with the
//! section normal by γ.

use super::field::MidSurface;

/// A plane point, metres.
pub type Point = [f64; 2];

/// Unit radial vector at angle φ.
fn radial(phi: f64) -> Point {
    [phi.cos(), phi.sin()]
}

/// The rigid-body placement of one tooth in the circular spline's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToothPose {
    /// Angle of the tooth's centre line in the undeformed flexspline, in the circular
    /// spline's frame.
    pub center_angle: f64,
    /// Unit radial vector of the centre line.
    axis: Point,
    /// Undeformed mid-surface point on the centre line.
    pub root0: Point,
    /// Deformed mid-surface point.
    pub root: Point,
    /// Rotation of the tooth axis (counter-clockwise).
    rotation: f64,
    /// (sin, cos) of `rotation`, for [`ToothPose::place`] and [`ToothPose::unplace`]
    /// (a flank search places one pose some fifty times).
    turn: (f64, f64),
}

impl ToothPose {
    /// The pose from the mid-surface displacement at the tooth's centre line.
    pub fn new(center_angle: f64, mid_radius: f64, d: &MidSurface) -> Self {
        let er = radial(center_angle);
        let root0 = [mid_radius * er[0], mid_radius * er[1]];
        Self::placed(center_angle, er, root0, d, d.rotation.sin_cos())
    }

    /// The pose of the same tooth (centre line and mid radius) under another
    /// displacement `d`: [`ToothPose::new`] bit for bit, without its sine and cosine
    /// of the centre line (nor of the rotation, where `d` keeps this pose's).
    pub fn displaced(&self, d: &MidSurface) -> Self {
        let turn = if d.rotation == self.rotation {
            self.turn
        } else {
            d.rotation.sin_cos()
        };
        Self::placed(self.center_angle, self.axis, self.root0, d, turn)
    }

    /// The pose from its centre line (angle, unit radial vector `er`, undeformed root
    /// point) and displacement, with (sin, cos) of its rotation.
    fn placed(
        center_angle: f64,
        er: Point,
        root0: Point,
        d: &MidSurface,
        turn: (f64, f64),
    ) -> Self {
        let et = [-er[1], er[0]];
        let root = [
            root0[0] + d.w * er[0] + d.v * et[0],
            root0[1] + d.w * er[1] + d.v * et[1],
        ];
        ToothPose {
            center_angle,
            axis: er,
            root0,
            root,
            rotation: d.rotation,
            turn,
        }
    }

    /// Rotation of the tooth axis (counter-clockwise), rad.
    pub fn rotation(&self) -> f64 {
        self.rotation
    }

    /// Where a point of the undeformed tooth (polar radius `r`, polar angle `theta`
    /// in the circular spline's frame) goes: p = root + R(γ)(p₀ − root₀).
    pub fn place(&self, r: f64, theta: f64) -> Point {
        let (s, c) = theta.sin_cos();
        self.place_point([r * c, r * s])
    }

    /// [`ToothPose::place`] of the undeformed-tooth point `p0` given in Cartesian
    /// coordinates.
    pub fn place_point(&self, p0: Point) -> Point {
        let d = [p0[0] - self.root0[0], p0[1] - self.root0[1]];
        let (s, c) = self.turn;
        [
            self.root[0] + c * d[0] - s * d[1],
            self.root[1] + s * d[0] + c * d[1],
        ]
    }

    /// The inverse of [`ToothPose::place`]: the undeformed-tooth point that lands on `p`.
    pub fn unplace(&self, p: Point) -> Point {
        let d = [p[0] - self.root[0], p[1] - self.root[1]];
        let (s, c) = self.turn;
        [
            self.root0[0] + c * d[0] + s * d[1],
            self.root0[1] - s * d[0] + c * d[1],
        ]
    }

    /// Polar angle of the deformed root point.
    pub fn deformed_angle(&self) -> f64 {
        self.root[1].atan2(self.root[0])
    }
}

/// Wraps an angle into (−π, π].
pub fn wrap(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let y = a + PI;
    // rem_euclid is exact, so y itself where it is already in [0, 2π) (the fmod behind
    // it is slow, and gap angles are nearly always there).
    let r = if (0.0..TAU).contains(&y) {
        y
    } else {
        y.rem_euclid(TAU)
    };
    let x = r - PI;
    if x <= -PI {
        x + TAU
    } else {
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn place_and_unplace_are_inverse() {
        let d = MidSurface {
            w: 0.7e-3,
            v: -0.2e-3,
            u: 0.0,
            rotation: 0.03,
        };
        let pose = ToothPose::new(0.4, 79e-3, &d);
        let p = pose.place(82e-3, 0.41);
        let q = pose.unplace(p);
        let back = [82e-3 * 0.41f64.cos(), 82e-3 * 0.41f64.sin()];
        assert!((q[0] - back[0]).abs() < 1e-15 && (q[1] - back[1]).abs() < 1e-15);
    }

    #[test]
    fn a_displaced_pose_is_the_new_pose_bit_for_bit() {
        let d = MidSurface {
            w: 0.7e-3,
            v: -0.2e-3,
            u: 0.1e-3,
            rotation: 0.03,
        };
        let base = ToothPose::new(0.4, 79e-3, &d);
        for dd in [
            MidSurface { w: d.w + 1e-7, ..d },
            MidSurface { v: d.v - 1e-7, ..d },
            MidSurface {
                rotation: d.rotation + 1e-6,
                ..d
            },
        ] {
            assert_eq!(base.displaced(&dd), ToothPose::new(0.4, 79e-3, &dd));
        }
    }

    #[test]
    fn pure_radial_displacement_translates_the_tooth() {
        let d = MidSurface {
            w: 1e-3,
            ..MidSurface::default()
        };
        let pose = ToothPose::new(0.0, 79e-3, &d);
        let p = pose.place(82e-3, 0.0);
        assert!((p[0] - 83e-3).abs() < 1e-15 && p[1].abs() < 1e-15);
    }
}
