//! The loaded drive's half turn (see [`crate::analysis::half_turn`]): with even tooth
//! numbers on both gears, tooth k + z/2 is tooth k turned by π, and a state whose
//! loads are carried onto themselves by that turn has a field of period π.

use rustc_hash::FxHashMap;

use super::{Cached, Linear, LoadedModel, ToothNode};
use crate::analysis::half_turn::{largest, partners_agree};

impl LoadedModel {
    /// z/2 of the flexspline where both gears have even tooth numbers (the half turn
    /// carries tooth k onto tooth k + z/2 and the circular spline onto itself), and the
    /// half turn is on ([`crate::analysis::generator::GeneratorModel::half_turn`]).
    pub(super) fn half_teeth(&self) -> Option<usize> {
        let (zf, zc) = (self.geometry.flexspline.z, self.geometry.circular.z);
        (self.generator.half_turn && zf % 2 == 0 && zc % 2 == 0).then_some(zf as usize / 2)
    }

    /// The tooth node a half turn carries `node` onto.
    pub(super) fn turned(&self, node: ToothNode, half: usize) -> ToothNode {
        ToothNode {
            tooth: (node.tooth + half) % (2 * half),
            ..node
        }
    }

    /// The half turn's partner of each node of a round's contact problem — the balls
    /// and bore nodes ([`crate::analysis::generator::GeneratorModel::half_turn_partners`]),
    /// then the tooth nodes `nodes` — if every tooth node's partner is among them.
    pub(super) fn problem_partners(&self, nodes: &[ToothNode]) -> Option<Vec<usize>> {
        let half = self.half_teeth()?;
        let mut partners = self.generator.half_turn_partners()?;
        let head = partners.len();
        let index = self.node_index(nodes);
        for &node in nodes {
            let j = index.get(&self.key(self.turned(node, half)))?;
            partners.push(head + j);
        }
        Some(partners)
    }

    /// z/2 if the loads are carried onto themselves by the half turn (to
    /// [`crate::analysis::half_turn::SYMMETRY_TOL`] of the largest bore and tooth force): each bore node's force is
    /// its partner's, and each loaded tooth node has its partner loaded alike, along
    /// the same direction. The field of such loads has period π.
    pub(super) fn paired_loads(
        &self,
        hat_forces: &[f64],
        lin: &[Option<Linear>],
        node_forces: &[f64],
        nodes: &[ToothNode],
    ) -> Option<usize> {
        let half = self.half_teeth()?;
        let partners = self.generator.half_turn_partners()?;
        let nb = self.generator.balls;
        let close = partners_agree;
        let hats = largest(hat_forces.iter().copied());
        let bore_paired = hat_forces
            .iter()
            .enumerate()
            .all(|(h, &f)| close(f, hat_forces[partners[nb + h] - nb], hats));
        if !bore_paired || lin.len() != nodes.len() || node_forces.len() != nodes.len() {
            return None;
        }
        let teeth = largest(node_forces.iter().copied());
        let index = self.node_index(nodes);
        for (i, &node) in nodes.iter().enumerate() {
            let (f, Some(l)) = (node_forces[i], lin[i]) else {
                continue;
            };
            if f <= 0.0 {
                continue;
            }
            let j = *index.get(&self.key(self.turned(node, half)))?;
            let m = lin[j]?;
            let g = largest(l.grad);
            let same = close(node_forces[j], f, teeth)
                && (0..3).all(|c| close(m.grad[c], l.grad[c], g))
                && close(m.windup, l.windup, l.windup.abs());
            if !same {
                return None;
            }
        }
        Some(half)
    }

    /// The node whose gaps stand for `node`'s in `field`: its tooth turned back into
    /// the first half where the field has the half turn's period, else itself.
    pub(super) fn canonical(&self, field: &Cached, node: ToothNode) -> ToothNode {
        match field.half() {
            Some(half) => ToothNode {
                tooth: node.tooth % half,
                ..node
            },
            None => node,
        }
    }

    /// Each node's index in `nodes`, by its key.
    fn node_index(&self, nodes: &[ToothNode]) -> FxHashMap<(usize, usize, usize), usize> {
        nodes
            .iter()
            .enumerate()
            .map(|(i, n)| (self.key(*n), i))
            .collect()
    }

    /// A node as a hashable key: (tooth, flank, face hat).
    fn key(&self, node: ToothNode) -> (usize, usize, usize) {
        let f = usize::from(node.flank != crate::mesh::gap::Flank::BOTH[0]);
        (node.tooth, f, node.hat)
    }
}
