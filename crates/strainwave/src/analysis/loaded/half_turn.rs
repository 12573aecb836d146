//! The loaded drive's half turn (see [`crate::analysis::half_turn`]): with even tooth
//! numbers on both gears, tooth k + z/2 is tooth k turned by π, and a state whose
//! loads are carried onto themselves by that turn has a field of period π.
//!
//! Such a drive is modelled on its even harmonics ([`Parity::Even`]): the odd ones of
//! its loads are zero. Every problem it solves is then halved, and the states it
//! produces are carried onto themselves. A problem that cannot be halved, or a field of
//! loads without the symmetry, is answered by the model of every harmonic instead
//! ([`LoadedModel::full`]), built at first need; on the papers' drives that never
//! happens (`reproduce` at the study resolution, counted).

use std::f64::consts::PI;
use std::sync::OnceLock;

use rustc_hash::FxHashMap;

use super::{Cached, Linear, LoadedModel, ToothNode};
use crate::analysis::half_turn::{largest, partners_agree};
use crate::drive::DriveSpec;
use crate::error::{Error, Result};
use crate::flexspline::parity::Parity;
use crate::geometry::DriveGeometry;
use crate::mesh::pose::wrap;

/// Largest difference from π of the angles of partner tooth nodes, rad: the two come
/// from one pose of the teeth, and differ from π by rounding (≈ 10⁻¹⁵).
const PARTNER_ANGLE_TOL: f64 = 1e-10;

/// The model of every harmonic beside one of the even harmonics, built at first need.
/// A clone starts without it.
#[derive(Debug, Default)]
pub(super) struct FullModel(OnceLock<Box<LoadedModel>>);

impl Clone for FullModel {
    fn clone(&self) -> Self {
        FullModel::default()
    }
}

impl LoadedModel {
    /// Whether the drive's counts let a turn of π carry it onto itself: even tooth
    /// numbers on both gears, an even number of balls and of bore hats. (The cam's
    /// period π is checked on the numbers of its problems.)
    pub(super) fn half_turn_counts(drive: &DriveSpec, geometry: &DriveGeometry) -> bool {
        let even = |n: i64| n % 2 == 0;
        even(geometry.flexspline.z as i64)
            && even(geometry.circular.z as i64)
            && even(drive.bearing.ball_count.max(1))
            && even(drive.numerics.bore_hats.max(8))
    }

    /// The harmonics this model resolves.
    pub fn parity(&self) -> Parity {
        self.generator.flexspline.parity()
    }

    /// The model of every harmonic: this one, or for a model of the even harmonics its
    /// twin, built at the first call with this model's settings (its
    /// [`SolveOptions`](super::SolveOptions), the halving, the cam amplitude, the layer
    /// and the torsion as they are then; new options build it again).
    pub fn full(&self) -> Result<&LoadedModel> {
        if self.parity() == Parity::All {
            return Ok(self);
        }
        if let Some(m) = self.full.0.get() {
            return Ok(m);
        }
        let mut m =
            Self::with_parity(&self.drive, self.geometry, Parity::All)?.ok_or_else(|| {
                Error::HalfTurnBroken {
                    stage: "unloaded drive".into(),
                }
            })?;
        m.cam_amplitude = self.cam_amplitude;
        m.torsion = self.torsion;
        m.layer = self.layer;
        m.options = self.options;
        m.generator.half_turn = self.generator.half_turn;
        m.generator.options = self.generator.options;
        Ok(self.full.0.get_or_init(|| Box::new(m)))
    }

    /// Whether each tooth node of a round's problem and its half-turn partner
    /// (`partners`, over the balls, the bore nodes and then the tooth nodes of `lin`)
    /// have the same linearisation turned by π: equal gradients and windups (to
    /// [`crate::analysis::half_turn::SYMMETRY_TOL`] of the largest) and angles π apart
    /// (to [`PARTNER_ANGLE_TOL`]). With the partners' faces and flanks the same, that
    /// is what makes the compliance of a model of the even harmonics commute with the
    /// turn ([`LoadedModel::reduced_compliance`]).
    pub(super) fn paired_linearisations(&self, partners: &[usize], lin: &[Linear]) -> bool {
        let Some(head) = partners.len().checked_sub(lin.len()) else {
            return false;
        };
        let grad = largest(lin.iter().flat_map(|l| l.grad));
        let windup = largest(lin.iter().map(|l| l.windup));
        lin.iter().enumerate().all(|(i, l)| {
            let Some(m) = partners[head + i]
                .checked_sub(head)
                .and_then(|j| lin.get(j))
            else {
                return false;
            };
            (0..3).all(|c| partners_agree(l.grad[c], m.grad[c], grad))
                && partners_agree(l.windup, m.windup, windup)
                && wrap(m.angle - l.angle - PI).abs() <= PARTNER_ANGLE_TOL
        })
    }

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
