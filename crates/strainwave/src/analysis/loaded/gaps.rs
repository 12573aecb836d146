//! The tooth nodes' exact gaps and their linearisation (docs/model.md §5): the hat-weighted
//! mean of the section gaps over a face hat's quadrature, the search for flanks that
//! come into contact, and the gradient of a node's gap by central differences of the
//! frozen probe.

use rayon::prelude::*;
use rustc_hash::FxHashMap as HashMap;

use super::{Cached, FlankScreen, Linear, LoadedModel, NodeScreen, ToothNode, FAR_GAP};
use crate::mesh::field::{DisplacementField, MidSurface};
use crate::mesh::gap::{Flank, GapSearch, MeshSetup};
use crate::mesh::pose::ToothPose;

/// Quadrature of a face hat N_m: points z and weights w·N_m(z), three Gauss points
/// on each of its (one or two) elements; Σ w f(z) / ∫N_m is the hat-weighted mean.
pub(super) fn hat_quadrature(nodes: &[f64], m: usize) -> Vec<(f64, f64)> {
    let nz = nodes.len();
    let mut out = Vec::with_capacity(6);
    for (lo, hi, rising) in [
        (m.checked_sub(1), Some(m), true),
        (Some(m), (m + 1 < nz).then_some(m + 1), false),
    ] {
        if let (Some(lo), Some(hi)) = (lo, hi) {
            let (a, c) = (nodes[lo], nodes[hi]);
            for (x, w) in GX.iter().zip(GW) {
                let z = 0.5 * (a + c) + 0.5 * (c - a) * x;
                let t = (z - a) / (c - a);
                let shape = if rising { t } else { 1.0 - t };
                out.push((z, w * 0.5 * (c - a) * shape));
            }
        }
    }
    out
}

/// What [`LoadedModel::check_exact`] found: the largest gap error (m), per node the
/// linear gap that stood in for a search the screen spared, and how many it spared.
pub(super) struct ExactCheck {
    pub(super) error: f64,
    pub(super) skipped: Vec<Option<f64>>,
    pub(super) screened: usize,
}

/// Finite-difference steps (displacement m, rotation rad) of the gap's linearisation.
pub(super) const GAP_STEPS: (f64, f64) = (1e-7, 1e-6);

/// Central differences of a section's gap `gap` (a function of the tooth pose) about
/// the section displacement `d` of a tooth centred at `center` on the mid radius `r`:
/// ∂g/∂w, ∂g/∂v (steps 0.1 µm), ∂g/∂γ and ∂g/∂θ for a windup θ (steps 1 µrad). A windup
/// δθ turns the tooth by δθ and moves it along the wave by δθ: its section
/// displacement is d + δθ ∂d/∂φ, with `slope` = ∂d/∂φ.
pub(super) fn pose_gradient(
    center: f64,
    r: f64,
    d: MidSurface,
    slope: MidSurface,
    (hw, hg): (f64, f64),
    gap: &dyn Fn(&ToothPose) -> f64,
) -> [f64; 4] {
    let base = ToothPose::new(center, r, &d);
    let at = |dd: MidSurface| gap(&base.displaced(&dd));
    let diff = |plus: MidSurface, minus: MidSurface, h: f64| (at(plus) - at(minus)) / (2.0 * h);
    let dw = diff(
        MidSurface { w: d.w + hw, ..d },
        MidSurface { w: d.w - hw, ..d },
        hw,
    );
    let dv = diff(
        MidSurface { v: d.v + hw, ..d },
        MidSurface { v: d.v - hw, ..d },
        hw,
    );
    let dg = diff(
        MidSurface {
            rotation: d.rotation + hg,
            ..d
        },
        MidSurface {
            rotation: d.rotation - hg,
            ..d
        },
        hg,
    );
    let shifted = |t: f64| {
        let dd = MidSurface {
            w: d.w + t * slope.w,
            v: d.v + t * slope.v,
            u: d.u + t * slope.u,
            rotation: d.rotation + t * slope.rotation,
        };
        gap(&ToothPose::new(center + t, r, &dd))
    };
    [dw, dv, dg, (shifted(hg) - shifted(-hg)) / (2.0 * hg)]
}

/// Gauss–Legendre points on [−1, 1].
const GX: [f64; 3] = [-0.774_596_669_241_483_4, 0.0, 0.774_596_669_241_483_4];
const GW: [f64; 3] = [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0];

impl LoadedModel {
    /// The contact gap at one section ([`MeshSetup::contact_gap_smoothed`] with this
    /// model's rounding width) and the tip corner's radial clearance
    /// ([`crate::mesh::gap::GapSearch::radial_clearance`]), for the flank screen's
    /// records.
    pub(super) fn screened_gap(
        &self,
        setup: &MeshSetup,
        pose: &ToothPose,
        flank: Flank,
    ) -> (f64, f64) {
        let search = setup.contact_gap_search(pose, flank, self.options.contact_smoothing);
        (search.value(), search.radial_clearance())
    }

    /// The contact gap search of tooth section (tooth, flank, z) in `field`
    /// ([`MeshSetup::contact_gap_search`] with this model's rounding width), from the
    /// field's memo or searched.
    pub(super) fn section_search<'a>(
        &self,
        setup: &MeshSetup<'a>,
        field: &Cached<'a>,
        (tooth, flank, z): (usize, Flank, f64),
    ) -> GapSearch<'a> {
        field.search((tooth, flank, z), || {
            let pose = setup.pose(tooth, z, field).0;
            setup.contact_gap_search(&pose, flank, self.options.contact_smoothing)
        })
    }

    /// Exact contact gap of a node ([`MeshSetup::contact_gap`], hat-weighted over its
    /// face hat); where the field has the half turn's period, its
    /// [`Self::canonical`] node's.
    pub(super) fn node_gap<'a>(
        &self,
        setup: &MeshSetup<'a>,
        field: &Cached<'a>,
        node: ToothNode,
    ) -> Option<f64> {
        let node = self.canonical(field, node);
        let m = node.hat;
        let sum: f64 = hat_quadrature(&self.face_nodes, m)
            .iter()
            .map(|&(z, w)| {
                w * self
                    .section_search(setup, field, (node.tooth, node.flank, z))
                    .value()
            })
            .sum();
        Some(sum / self.face_weights[m])
    }

    /// The slot of a node in the screens: (tooth · 2 + flank) · face hats + hat.
    pub(super) fn slot(&self, node: ToothNode) -> usize {
        let f = usize::from(node.flank != Flank::BOTH[0]);
        (node.tooth * 2 + f) * self.face_nodes.len() + node.hat
    }

    /// The poses of a node's tooth at the quadrature stations of its hat.
    pub(super) fn station_poses(
        &self,
        setup: &MeshSetup,
        field: &dyn DisplacementField,
        node: ToothNode,
    ) -> Vec<ToothPose> {
        hat_quadrature(&self.face_nodes, node.hat)
            .iter()
            .map(|&(z, _)| setup.pose(node.tooth, z, field).0)
            .collect()
    }

    /// Hat-weighted mean of the section displacement (w, v, γ) of a node's tooth.
    pub(super) fn node_displacement(
        &self,
        angle: f64,
        hat: usize,
        field: &dyn DisplacementField,
    ) -> [f64; 3] {
        let mut sum = [0.0; 3];
        for (z, k) in hat_quadrature(&self.face_nodes, hat) {
            let d = field.at(angle, z);
            sum[0] += k * d.w;
            sum[1] += k * d.v;
            sum[2] += k * d.rotation;
        }
        sum.map(|x| x / self.face_weights[hat])
    }

    /// Flanks not yet in `nodes` whose contact gap at a face node is below `limit`.
    /// The flanks that `screen` shows cannot have closed to `limit` since their last
    /// search are not searched again (most without their pose: `field` must be the
    /// one the screen last followed). Where the field has the half turn's period
    /// ([`Cached::half`]) the first half of the teeth is searched, and a flank found
    /// brings its partner (whose records the screen then does not update).
    pub(super) fn flanks_below(
        &self,
        setup: &MeshSetup,
        field: &Cached,
        nodes: &[ToothNode],
        limit: f64,
        screen: &mut FlankScreen,
    ) -> Vec<ToothNode> {
        let z = self.geometry.flexspline.z as usize;
        let mut taken = vec![false; z * 2 * self.face_nodes.len()];
        for &node in nodes {
            taken[self.slot(node)] = true;
        }
        let half = field.half();
        // The flanks to look at: free, and not surely clear by the drift alone.
        let mut candidates = Vec::new();
        for k in 0..half.unwrap_or(z) {
            let center = setup.tooth_angles(k).0;
            for flank in Flank::BOTH {
                for m in 0..self.face_nodes.len() {
                    let node = ToothNode {
                        tooth: k,
                        flank,
                        hat: m,
                    };
                    let slot = self.slot(node);
                    let partner = half.map(|h| self.turned(node, h));
                    let free = |n: ToothNode| !taken[self.slot(n)];
                    if !(free(node) || partner.is_some_and(free)) {
                        continue;
                    }
                    if self.options.screen_flanks && screen.surely_clear(slot, center, limit) {
                        continue;
                    }
                    candidates.push((node, slot, partner));
                }
            }
        }
        // Each flank's pose and, unless the screen clears it there, its search: in
        // parallel; the screen's records and the flanks found then in order.
        let view: &FlankScreen = screen;
        let searched: Vec<_> = candidates
            .par_iter()
            .map(|&(node, slot, _)| {
                let pose = setup.pose(node.tooth, self.face_nodes[node.hat], field).0;
                if self.options.screen_flanks && view.clear_of(slot, &pose, limit) {
                    return None;
                }
                let gap = self.screened_gap(setup, &pose, node.flank);
                Some((pose, gap))
            })
            .collect();
        let mut out = Vec::new();
        for (&(node, slot, partner), found) in candidates.iter().zip(searched) {
            let Some((pose, (gap, radial))) = found else {
                continue;
            };
            screen.record(slot, &pose, gap, radial);
            if gap < limit {
                let free = |n: &ToothNode| !taken[self.slot(*n)];
                out.extend(std::iter::once(node).chain(partner).filter(free));
            }
        }
        out
    }

    /// The exact gap check after a solve (docs/model.md §5): each loaded node's exact gap
    /// against its linear one (the solved gap less its layer's compression), each
    /// unloaded node's exact gap against overlap; `forces` and `gaps` are the tooth
    /// nodes' solved forces and gaps. An unloaded node is searched unless `screen`
    /// shows it still clear by FAR_GAP, in which case it cannot be in overlap and its
    /// linear gap stands in for the exact one (the `skipped` entry); a node and its
    /// half-turn partner take the decision of their canonical slot. The searches run
    /// in parallel; the screen's records and the error are then taken in the order of
    /// the nodes.
    pub(super) fn check_exact<'a>(
        &self,
        setup: &MeshSetup<'a>,
        field: &Cached<'a>,
        nodes: &[ToothNode],
        (forces, gaps): (&[f64], &[f64]),
        screen: &mut NodeScreen,
    ) -> ExactCheck {
        let loaded = |a: usize| forces[a] > 0.0;
        let exact = |node| self.node_gap(setup, field, node).unwrap_or(f64::INFINITY);
        // The canonical slots of the unloaded nodes, in the order the nodes reach them.
        let mut slots: Vec<(usize, ToothNode)> = Vec::new();
        let mut slot_of: HashMap<usize, usize> = HashMap::default();
        if self.options.screen_nodes {
            for (a, &node) in nodes.iter().enumerate() {
                if !loaded(a) {
                    let canon = self.canonical(field, node);
                    let slot = self.slot(canon);
                    slot_of.entry(slot).or_insert_with(|| {
                        slots.push((slot, canon));
                        slots.len() - 1
                    });
                }
            }
        }
        let view: &NodeScreen = screen;
        let (exacts, checks): (Vec<Option<f64>>, Vec<_>) = rayon::join(
            || {
                nodes
                    .par_iter()
                    .enumerate()
                    .map(|(a, &node)| {
                        (loaded(a) || !self.options.screen_nodes).then(|| exact(node))
                    })
                    .collect()
            },
            || {
                slots
                    .par_iter()
                    .map(|&(slot, canon)| {
                        let poses = self.station_poses(setup, field, canon);
                        let clear = view.clear_of(slot, &poses, FAR_GAP);
                        let gap = (!clear).then(|| exact(canon));
                        (poses, gap)
                    })
                    .collect()
            },
        );
        let checked: Vec<Option<f64>> = slots
            .iter()
            .zip(checks)
            .map(|(&(slot, _), (poses, gap))| {
                if let Some(g) = gap {
                    screen.record(slot, &poses, g);
                }
                gap
            })
            .collect();
        let mut out = ExactCheck {
            error: 0.0,
            skipped: vec![None; nodes.len()],
            screened: 0,
        };
        for (a, &node) in nodes.iter().enumerate() {
            let check = match exacts[a] {
                Some(g) => Some(g),
                None => {
                    let slot = self.slot(self.canonical(field, node));
                    slot_of.get(&slot).and_then(|&k| checked[k])
                }
            };
            let Some(exact) = check else {
                out.skipped[a] = Some(gaps[a]);
                out.screened += 1;
                continue;
            };
            if loaded(a) {
                let linear = gaps[a] - forces[a] / (self.layer * self.face_weights[node.hat]);
                out.error = out.error.max((exact - linear).abs());
            } else if exact < 0.0 {
                // An unloaded node the new pose has pushed into overlap.
                out.error = out.error.max(-exact);
            }
        }
        out
    }

    /// Linearisation of a node about a state: the hat-weighted mean gap ḡ, its
    /// gradient over the section displacement (w, v, γ) and ∂ḡ/∂θ. The gradient is the
    /// hat-weighted mean of the pointwise gradients (central differences of the exact
    /// gap at each quadrature point), so that ḡ + ∇ḡ·(ū − ū_ref) is the first-order
    /// change of ḡ for a section displacement uniform over the hat — the Jacobian of
    /// the Galerkin gap, which makes the forces derivable from the strain energy.
    ///
    /// The pointwise gap is searched once, at the state (or taken from the search of
    /// the field's last gap check, [`Self::section_search`]); the differences evaluate
    /// it with the minimising flank point and the branches found there frozen
    /// ([`crate::mesh::gap::GapProbe`]): by the envelope theorem that is the gap's
    /// derivative, and it spares eight searches per quadrature point.
    pub(super) fn linearise<'a>(
        &self,
        setup: &MeshSetup<'a>,
        field: &Cached<'a>,
        node: ToothNode,
    ) -> Option<Linear> {
        let from_major = setup.tooth_angles(node.tooth).1;
        // The gap and its gradient are the canonical node's (local to the tooth);
        // the angle is the node's own.
        let at = self.canonical(field, node);
        let mut sum = [0.0; 5];
        for (z, k) in hat_quadrature(&self.face_nodes, node.hat) {
            let point = field.point((at.tooth, at.flank, z), || {
                self.point_linearisation(setup, field, at, z)
            });
            for (acc, x) in sum.iter_mut().zip(point) {
                *acc += k * x;
            }
        }
        let [gap, dw, dv, dg, windup] = sum.map(|x| x / self.face_weights[node.hat]);
        (gap.is_finite() && dw.is_finite() && dv.is_finite() && dg.is_finite())
            .then(|| Linear::fresh(gap, [dw, dv, dg], windup, from_major))
    }

    /// The gap of a node's tooth section at face station z and its derivatives:
    /// [g, ∂g/∂w, ∂g/∂v, ∂g/∂γ, ∂g/∂θ] (see [`Self::linearise`]).
    pub(super) fn point_linearisation<'a>(
        &self,
        setup: &MeshSetup<'a>,
        field: &Cached<'a>,
        node: ToothNode,
        z: f64,
    ) -> [f64; 5] {
        let (center, from_major) = setup.tooth_angles(node.tooth);
        let r = self.geometry.mid_radius;
        let d = field.at(from_major, z);
        let probe = self
            .section_search(setup, field, (node.tooth, node.flank, z))
            .probe();
        let slope = field.slope(from_major, z);
        let [dw, dv, dg, windup] =
            pose_gradient(center, r, d, slope, GAP_STEPS, &|pose| probe.eval(pose));
        [probe.value(), dw, dv, dg, windup]
    }
}
