//! The flank screen of the loaded solve: which flanks cannot have come into contact
//! since their last search (MODEL.md §3, the gap as a normal distance).

use crate::geometry::DriveGeometry;
use crate::mesh::pose::ToothPose;

/// What the flank search of one solve last found at each (tooth, flank, face hat):
/// the gap g₀ and the tooth's pose. A tooth is rigid, so between two poses no point of
/// it moves by more than δ = |Δroot| + |Δ(γ + c)| ρ, c the centre-line angle and ρ the
/// largest distance of a tooth point from its mid-surface root point; the gap is a
/// normal distance to the other flank, which moves by at most as much (MODEL.md §3).
/// A flank with g₀ − 2δ ≥ limit cannot be below the limit and is not searched again
/// (the factor 2 covers the rounding of the switch between flank points and tip
/// corner). Within one solve the rounds change the poses by micrometres at most, and
/// all but the flanks near contact are skipped.
pub(super) struct FlankScreen {
    /// Per slot (tooth · 2 + flank) · face hats + hat: g₀, root point, γ + c.
    last: Vec<Option<(f64, [f64; 2], f64)>>,
    /// ρ, m.
    reach: f64,
}

impl FlankScreen {
    pub(super) fn new(geometry: &DriveGeometry) -> Self {
        let fs = &geometry.flexspline;
        FlankScreen {
            last: Vec::new(),
            reach: (fs.tip_radius - geometry.mid_radius).abs()
                + fs.tip_radius * fs.angular_pitch() / 2.0,
        }
    }

    /// Whether the flank in `slot`, now at `pose`, is surely not below `limit` (never
    /// for a flank not searched yet, or whose gap was not finite).
    pub(super) fn clear_of(&self, slot: usize, pose: &ToothPose, limit: f64) -> bool {
        let Some(Some((gap, root, turn))) = self.last.get(slot) else {
            return false;
        };
        let moved = (pose.root[0] - root[0]).hypot(pose.root[1] - root[1])
            + (pose.rotation() + pose.center_angle - turn).abs() * self.reach;
        gap.is_finite() && gap - 2.0 * moved >= limit
    }

    pub(super) fn record(&mut self, slot: usize, pose: &ToothPose, gap: f64) {
        if self.last.len() <= slot {
            self.last.resize(slot + 1, None);
        }
        self.last[slot] = Some((gap, pose.root, pose.rotation() + pose.center_angle));
    }
}
