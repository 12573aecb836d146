//! The screens of the loaded solve: which flanks cannot have come into contact since
//! their last search, and which far, unloaded nodes are still clear without a new
//! search (docs/model.md §3, the gap as a normal distance).

use super::field::{Cached, StationSums};
use crate::geometry::DriveGeometry;
use crate::mesh::gap::MeshSetup;
use crate::mesh::pose::ToothPose;

/// A tooth pose as the screens remember it: root point and γ + c.
type Mark = ([f64; 2], f64);

/// ρ, the largest distance of a tooth point from its mid-surface root point (m).
pub(super) fn reach(geometry: &DriveGeometry) -> f64 {
    let fs = &geometry.flexspline;
    (fs.tip_radius - geometry.mid_radius).abs() + fs.tip_radius * fs.angular_pitch() / 2.0
}

pub(super) fn mark(pose: &ToothPose) -> Mark {
    (pose.root, pose.rotation() + pose.center_angle)
}

/// How far a point of the (rigid) tooth can have moved from `from` to `pose`:
/// δ = |Δroot| + |Δ(γ + c)| ρ.
pub(super) fn moved(pose: &ToothPose, (root, turn): &Mark, reach: f64) -> f64 {
    (pose.root[0] - root[0]).hypot(pose.root[1] - root[1])
        + (pose.rotation() + pose.center_angle - turn).abs() * reach
}

/// What the flank search of one solve last found at each (tooth, flank, face hat):
/// the gap g₀ and the tooth's pose. A tooth is rigid, so between two poses no point of
/// it moves by more than δ ([`moved`]); the gap is a normal distance to the other
/// flank, which moves by at most as much (docs/model.md §3).
/// A flank with g₀ − 2δ ≥ limit cannot be below the limit and is not searched again
/// (the factor 2 covers the rounding of the switch between flank points and tip
/// corner) — for limits up to ten rounding widths: a tooth corner radially clear by
/// more takes that clearance as its gap (the out-of-mesh shortcut of
/// [`MeshSetup::contact_gap_search`]), which can be below g₀ − 2δ but not below ten
/// widths. Above ten widths a record clears a limit if it is that shortcut itself,
/// by g₀ − δ (the corner is then still radially clear by more than the limit, and the
/// gap is its clearance), or if its corner's clearance g_r was so far below ten widths
/// that it cannot have reached them, g_r + δ < 10 widths, by g₀ − 2δ. Within one
/// solve the rounds change the poses by micrometres at most, and all but the flanks
/// near contact are skipped.
///
/// Most of them are skipped before their pose is even evaluated (a Fourier series of
/// the field each): [`FlankScreen::surely_clear`] bounds δ by the field's drift at the
/// flank's face station since the record ([`Drift`]) and the change of the tooth's
/// centre line, and skips where that bound already clears the flank. The bound is
/// above δ, so it skips only flanks that [`FlankScreen::clear_of`] would skip: the
/// same flanks are searched, bit for bit.
///
/// A solve's screen goes with its state ([`super::LoadedState`]), and a warm solve at
/// the same generator and cage angles (a load step) starts from it: across load steps
/// the teeth move by no more than the drift bounds either (tested at 400, 800 and
/// 1200 N·m), so the first round's candidate scan (20 µm) need not search the teeth
/// far out of mesh again.
#[derive(Debug, Clone)]
pub(super) struct FlankScreen {
    /// Per slot (tooth · 2 + flank) · face hats + hat: g₀, the pose, and the drift of
    /// the hat's station and the tooth's centre-line angle then.
    last: Vec<Option<Record>>,
    reach: f64,
    /// Mid radius R, m.
    radius: f64,
    /// The face stations (the face nodes' z), m.
    stations: Vec<f64>,
    /// The field's drift at each station since the solve's first field.
    drift: Option<Drift>,
    /// Ten rounding widths: the radial clearance from which the contact gap is the
    /// out-of-mesh shortcut (0 for the exact gap, which has none), m.
    floor: f64,
}

/// A flank's record in [`FlankScreen`].
#[derive(Debug, Clone, Copy)]
struct Record {
    gap: f64,
    /// The tip corner's radial clearance g_r then, m.
    radial: f64,
    mark: Mark,
    center_angle: f64,
    drift: [f64; 3],
}

/// How far the flexspline's mid-surface displacement (w, v, γ) at a tooth of each face
/// station can have moved since the solve's first field, from one field to the next:
/// at a fixed material angle φ the change of a Fourier series is at most the sum of
/// its harmonics' amplitude changes, |Δw| ≤ Σₙ |Δcₙ| + |Δsₙ|, and the tooth moves
/// along φ with its centre line by Δc, which changes the old field by at most its
/// Lipschitz bound Σₙ n (|cₙ| + |sₙ|) times |Δc| (docs/model.md §3, the field as harmonic
/// sums: w = Σ W cos nφ + W′ sin nφ, v = Σ V sin nφ − V′ cos nφ, γ = (v − ∂w/∂φ)/R).
/// The drifts add up from field to field (the triangle inequality).
#[derive(Debug, Clone)]
struct Drift {
    /// Tooth 0's centre-line angle in the last field, rad.
    center_angle: f64,
    /// Per station, the last field's harmonic sums, dense in the harmonic n.
    sums: Vec<Vec<[f64; 6]>>,
    /// Per station, the drift bounds of (w, v, γ) since the first field, m, m, rad.
    total: Vec<[f64; 3]>,
    /// Per station, the bounds of |w| and |v| in the last field, m.
    sup: Vec<[f64; 2]>,
}

/// The harmonic sums of one station, dense in n (zeros where a harmonic has no load).
fn dense(sums: &StationSums) -> Vec<[f64; 6]> {
    let len = sums.iter().map(|&(n, _)| n + 1).max().unwrap_or(0);
    let mut out = vec![[0.0; 6]; len];
    for &(n, s) in sums.iter() {
        out[n] = s;
    }
    out
}

/// Bounds of a field's harmonic sums `a` (or of a change of them) over φ: of
/// (|w|, |v|, |γ|) and of (|∂w/∂φ|, |∂v/∂φ|, |∂γ/∂φ|), for mid radius `r`.
fn bounds(a: &[[f64; 6]], r: f64) -> ([f64; 3], [f64; 3]) {
    let (mut sup, mut lip) = ([0.0; 3], [0.0; 3]);
    for (n, &[cw, sw, cv, sv, _, _]) in a.iter().enumerate() {
        if n == 0 {
            // w = W₀ alone (v and γ have no n = 0 term).
            sup[0] += cw.abs();
            continue;
        }
        let nf = n as f64;
        // |a cos nφ + b sin nφ| ≤ |a| + |b|.
        let w = cw.abs() + sw.abs();
        let v = cv.abs() + sv.abs();
        let g = ((cv + nf * cw).abs() + (sv + nf * sw).abs()) / r;
        for (k, x) in [w, v, g].into_iter().enumerate() {
            sup[k] += x;
            lip[k] += nf * x;
        }
    }
    (sup, lip)
}

/// The change b − a of two stations' dense harmonic sums.
fn change(a: &[[f64; 6]], b: &[[f64; 6]]) -> Vec<[f64; 6]> {
    (0..a.len().max(b.len()))
        .map(|n| {
            let x = a.get(n).copied().unwrap_or([0.0; 6]);
            let y = b.get(n).copied().unwrap_or([0.0; 6]);
            std::array::from_fn(|k| y[k] - x[k])
        })
        .collect()
}

impl FlankScreen {
    /// An empty screen for the face stations `stations` and the contact gap's rounding
    /// width `width` (m).
    pub(super) fn new(geometry: &DriveGeometry, stations: &[f64], width: f64) -> Self {
        FlankScreen {
            last: Vec::new(),
            reach: reach(geometry),
            radius: geometry.mid_radius,
            stations: stations.to_vec(),
            drift: None,
            floor: 10.0 * width,
        }
    }

    /// Whether `rec` surely clears `limit` after its tooth moved by at most `moved`
    /// (see [`FlankScreen`]): g₀ − 2δ ≥ limit up to ten rounding widths (and always for
    /// the exact gap, which has no shortcut); above them g₀ − δ ≥ limit for the
    /// out-of-mesh shortcut, g₀ − 2δ ≥ limit for a corner that stayed below ten widths
    /// of clearance, and g₀ ≥ limit at the same pose.
    fn clears(&self, rec: &Record, moved: f64, limit: f64) -> bool {
        if !rec.gap.is_finite() {
            false
        } else if limit <= self.floor || self.floor == 0.0 {
            rec.gap - 2.0 * moved >= limit
        } else if moved == 0.0 {
            rec.gap >= limit
        } else if rec.radial >= self.floor {
            rec.gap - moved >= limit
        } else {
            rec.radial + moved < self.floor && rec.gap - 2.0 * moved >= limit
        }
    }

    /// Takes `field` (with its `setup`) as the field the flanks are next checked in:
    /// adds its change from the last one to the drifts. A field taken twice adds
    /// nothing.
    pub(super) fn follow(&mut self, field: &Cached, setup: &MeshSetup) {
        let center_angle = setup.tooth_angles(0).0;
        let sums: Vec<Vec<[f64; 6]>> = self
            .stations
            .iter()
            .map(|&z| dense(&field.station_sums(z)))
            .collect();
        let total = match self.drift.take() {
            None => vec![[0.0; 3]; self.stations.len()],
            Some(last) => {
                let turn = (center_angle - last.center_angle).abs();
                last.total
                    .iter()
                    .zip(last.sums.iter().zip(&sums))
                    .map(|(total, (old, new))| {
                        let (moved, _) = bounds(&change(old, new), self.radius);
                        let (_, lip) = bounds(old, self.radius);
                        std::array::from_fn(|k| total[k] + moved[k] + lip[k] * turn)
                    })
                    .collect()
            }
        };
        let sup = sums
            .iter()
            .map(|a| {
                let (sup, _) = bounds(a, self.radius);
                [sup[0], sup[1]]
            })
            .collect();
        self.drift = Some(Drift {
            center_angle,
            sums,
            total,
            sup,
        });
    }

    /// Whether the flank in `slot`, of a tooth whose centre line is now at
    /// `center_angle`, is surely not below `limit` by the drift bound alone, without
    /// its pose: where this holds, so does [`Self::clear_of`] at the pose (see
    /// [`FlankScreen`]). The field must have been [`Self::follow`]ed.
    pub(super) fn surely_clear(&self, slot: usize, center_angle: f64, limit: f64) -> bool {
        let (Some(Some(rec)), Some((_, bound))) =
            (self.last.get(slot), self.movement_bound(slot, center_angle))
        else {
            return false;
        };
        self.clears(rec, bound, limit)
    }

    /// The recorded gap of the flank in `slot` and a bound, above [`moved`], of how far
    /// its tooth can have moved since (centre line now at `center_angle`), if it was
    /// recorded.
    pub(super) fn movement_bound(&self, slot: usize, center_angle: f64) -> Option<(f64, f64)> {
        let (Some(Some(rec)), Some(drift)) = (self.last.get(slot), &self.drift) else {
            return None;
        };
        let station = slot % self.stations.len().max(1);
        let (now, sup) = (*drift.total.get(station)?, *drift.sup.get(station)?);
        let turn = (center_angle - rec.center_angle).abs();
        let [dw, dv, dg] = std::array::from_fn(|k| now[k] - rec.drift[k]);
        // The root point (R + w) e_r + v e_t moves by at most |Δw| + |Δv| plus
        // (R + |w| + |v|) |Δc| as its axis turns; the tooth by |Δγ| + |Δc| on top.
        let root = dw + dv + (self.radius + sup[0] + sup[1]) * turn;
        let bound = root + (dg + turn) * self.reach;
        // A margin for the rounding of the bound against `moved`'s.
        Some((rec.gap, bound * (1.0 + 1e-9) + 1e-15))
    }

    /// Whether the flank in `slot`, now at `pose`, is surely not below `limit` (never
    /// for a flank not searched yet, or whose gap was not finite).
    pub(super) fn clear_of(&self, slot: usize, pose: &ToothPose, limit: f64) -> bool {
        let Some(Some(rec)) = self.last.get(slot) else {
            return false;
        };
        self.clears(rec, moved(pose, &rec.mark, self.reach), limit)
    }

    /// Records the flank in `slot` searched at `pose` (in the field last
    /// [`Self::follow`]ed, if any: a record without one is never cleared by the drift),
    /// with its tip corner's radial clearance `radial`
    /// ([`crate::mesh::gap::GapSearch::radial_clearance`]).
    pub(super) fn record(&mut self, slot: usize, pose: &ToothPose, gap: f64, radial: f64) {
        if self.last.len() <= slot {
            self.last.resize(slot + 1, None);
        }
        let station = slot % self.stations.len().max(1);
        let drift = match &self.drift {
            Some(d) => d.total[station],
            None => [f64::NEG_INFINITY; 3],
        };
        self.last[slot] = Some(Record {
            gap,
            radial,
            mark: mark(pose),
            center_angle: pose.center_angle,
            drift,
        });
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
