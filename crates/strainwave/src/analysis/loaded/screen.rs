//! The screens of the loaded solve: which flanks cannot have come into contact since
//! their last search, and which far, unloaded nodes are still clear without a new
//! search (MODEL.md §3, the gap as a normal distance).

use crate::geometry::DriveGeometry;
use crate::mesh::pose::ToothPose;

/// A tooth pose as the screens remember it: root point and γ + c.
type Mark = ([f64; 2], f64);

/// ρ, the largest distance of a tooth point from its mid-surface root point (m).
fn reach(geometry: &DriveGeometry) -> f64 {
    let fs = &geometry.flexspline;
    (fs.tip_radius - geometry.mid_radius).abs() + fs.tip_radius * fs.angular_pitch() / 2.0
}

fn mark(pose: &ToothPose) -> Mark {
    (pose.root, pose.rotation() + pose.center_angle)
}

/// How far a point of the (rigid) tooth can have moved from `from` to `pose`:
/// δ = |Δroot| + |Δ(γ + c)| ρ.
fn moved(pose: &ToothPose, (root, turn): &Mark, reach: f64) -> f64 {
    (pose.root[0] - root[0]).hypot(pose.root[1] - root[1])
        + (pose.rotation() + pose.center_angle - turn).abs() * reach
}

/// What the flank search of one solve last found at each (tooth, flank, face hat):
/// the gap g₀ and the tooth's pose. A tooth is rigid, so between two poses no point of
/// it moves by more than δ ([`moved`]); the gap is a normal distance to the other
/// flank, which moves by at most as much (MODEL.md §3).
/// A flank with g₀ − 2δ ≥ limit cannot be below the limit and is not searched again
/// (the factor 2 covers the rounding of the switch between flank points and tip
/// corner). Within one solve the rounds change the poses by micrometres at most, and
/// all but the flanks near contact are skipped.
pub(super) struct FlankScreen {
    /// Per slot (tooth · 2 + flank) · face hats + hat: g₀ and the pose.
    last: Vec<Option<(f64, Mark)>>,
    reach: f64,
}

impl FlankScreen {
    pub(super) fn new(geometry: &DriveGeometry) -> Self {
        FlankScreen {
            last: Vec::new(),
            reach: reach(geometry),
        }
    }

    /// Whether the flank in `slot`, now at `pose`, is surely not below `limit` (never
    /// for a flank not searched yet, or whose gap was not finite).
    pub(super) fn clear_of(&self, slot: usize, pose: &ToothPose, limit: f64) -> bool {
        let Some(Some((gap, from))) = self.last.get(slot) else {
            return false;
        };
        gap.is_finite() && gap - 2.0 * moved(pose, from, self.reach) >= limit
    }

    pub(super) fn record(&mut self, slot: usize, pose: &ToothPose, gap: f64) {
        if self.last.len() <= slot {
            self.last.resize(slot + 1, None);
        }
        self.last[slot] = Some((gap, mark(pose)));
    }
}

/// What the exact gap check of one solve last found at each node: its hat-weighted
/// gap ḡ₀ and the tooth's pose at each quadrature station of its hat. ḡ is a weighted
/// mean of station gaps, each of which moves by at most 2δ(z) ([`FlankScreen`]), so
/// ḡ ≥ ḡ₀ − 2 max_z δ(z): a node for which that bound is still above the limit cannot
/// have closed, and need not be searched again.
pub(super) struct NodeScreen {
    /// Per slot, as [`FlankScreen`]'s: ḡ₀ and the poses at the stations.
    last: Vec<Option<(f64, Vec<Mark>)>>,
    reach: f64,
}

impl NodeScreen {
    pub(super) fn new(geometry: &DriveGeometry) -> Self {
        NodeScreen {
            last: Vec::new(),
            reach: reach(geometry),
        }
    }

    /// Whether the node in `slot`, now at `poses` (its stations, in the order
    /// recorded), is surely not below `limit` (never for a node not recorded).
    pub(super) fn clear_of(&self, slot: usize, poses: &[ToothPose], limit: f64) -> bool {
        let Some(Some((gap, from))) = self.last.get(slot) else {
            return false;
        };
        if from.len() != poses.len() || !gap.is_finite() {
            return false;
        }
        let most = poses
            .iter()
            .zip(from)
            .map(|(p, m)| moved(p, m, self.reach))
            .fold(0.0, f64::max);
        gap - 2.0 * most >= limit
    }

    pub(super) fn record(&mut self, slot: usize, poses: &[ToothPose], gap: f64) {
        if self.last.len() <= slot {
            self.last.resize(slot + 1, None);
        }
        self.last[slot] = Some((gap, poses.iter().map(mark).collect()));
    }
}
