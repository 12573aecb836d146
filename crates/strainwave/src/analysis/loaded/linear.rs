//! A tooth node's linearised gap (docs/model.md §5) and how its force direction is
//! updated from round to round: fresh, or blended into the last one while the
//! gradient flips or creeps (the polishing rounds of [`super::solve`]).

/// Smallest weight of the fresh gradient in the polishing rounds' blend.
const MIN_DAMPING: f64 = 1.0 / 1024.0;

/// How far a fresh gradient may move between two blends, relative to its pull, and
/// still add to the damped step ([`Linear::blend`]'s jump).
const STILL: f64 = 0.1;

/// Linearisation data of a node.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Linear {
    /// Hat-weighted mean gap, m.
    pub(crate) gap: f64,
    /// ∂ḡ/∂(w, v, γ): the direction of the node's generalised force on the shell.
    pub(crate) grad: [f64; 3],
    /// ∂ḡ/∂θ: the node force's torque arm about the axis, m.
    pub(crate) windup: f64,
    /// Angle of the node's tooth from the major axis, rad.
    pub(crate) angle: f64,
    /// Weight of the fresh gradient in the next polishing blend ([`Linear::blend`]).
    damping: f64,
    /// Relative change from the last direction to the fresh gradient at the last
    /// blend (∞ before the first).
    turn: f64,
    /// The fresh direction minus the blended one at the last blend (zero before the
    /// first): the side of the blend the fresh gradient was on.
    pull: [f64; 4],
    /// Weight the last blend gave the fresh gradient: the damping, raised by a jump.
    weight: f64,
    /// Whether the last blend jumped (took more than half the way the damping left).
    jumped: bool,
    /// Whether a jump was followed by a flip: the node has a kink between its blend and
    /// the gradient it jumped to, and jumps no more.
    refuted: bool,
}

impl Linear {
    /// A fresh linearisation: the gradient taken as it is, with the polishing blend's
    /// weight at 1 and no blend before it.
    pub(crate) fn fresh(gap: f64, grad: [f64; 3], windup: f64, angle: f64) -> Self {
        Linear {
            gap,
            grad,
            windup,
            angle,
            damping: 1.0,
            turn: f64::INFINITY,
            pull: [0.0; 4],
            weight: 1.0,
            jumped: false,
            refuted: false,
        }
    }

    /// The same linearisation with the gap `gap` (a node whose gradient is kept).
    pub(super) fn with_gap(&self, gap: f64) -> Self {
        Linear { gap, ..*self }
    }

    /// The direction (∂g/∂w, ∂g/∂v, ∂g/∂γ / h, ∂g/∂θ / R) with its components made
    /// comparable by `scales` = (h, R), m.
    fn direction(&self, (h, r): (f64, f64)) -> [f64; 4] {
        [
            self.grad[0],
            self.grad[1],
            self.grad[2] / h,
            self.windup / r,
        ]
    }

    /// `self` moved towards `fresh` by its damping w: direction and torque arm
    /// blended, gap and angle `fresh`'s. The damping (from 1) is halved whenever
    /// the fresh gradient has crossed to the other side of the blend (the pull
    /// `fresh − self` turned by more than 90°), down to [`MIN_DAMPING`]: a node whose
    /// gradient flips between two branches (a contact point that jumps, where the gap
    /// has a kink) settles on a blend of the two, a direction in the gap's
    /// subdifferential, instead of cycling. It is doubled, up to 1, when the pull
    /// keeps its side but is not at least 10 % smaller than the last time: the blend
    /// creeps towards one branch, and a small weight would take thousands of rounds
    /// (paper-1 at X_b = 4.34, ψ = 1.51° on the shell of revolution crept at 1/1024).
    ///
    /// A node whose pull keeps its side while its fresh gradient has come to rest
    /// *jumps*: a fresh gradient f that stays put is the limit the damped blend would
    /// approach by a factor 1 − w a round, and the blend goes there at once. The weight
    /// is w + (1 − w) s, with the share s = 1 − m / [`STILL`] (clamped to [0, 1]) and m
    /// the distance f moved since the last blend against the pull: 1 for a gradient at
    /// rest, nothing where it moved by a tenth of the pull. (The share is continuous, so
    /// that states which differ by rounding are blended alike; a threshold on m split
    /// the half turn's solve from the full one by 1.3·10⁻⁶ of M_d.) After one flip in a
    /// settling state, paper-1 at X_b = 4.34, ψ = 0, 800 N·m polished at w = ½ for seven
    /// rounds, the direction change halving from 0.126 to 9·10⁻⁴; with the jump it ends
    /// two rounds after the flip. The jump leaves the damping as it was. A blend that
    /// took more than half the way the damping left counts as a jump, and if the next
    /// fresh gradient flips, a kink lies between the blend and the gradient it jumped
    /// to: the jump is *refuted*, the damping halves as on any flip, and the node jumps
    /// no more, so that its bisection is not undone round after round.
    pub(super) fn blend(&self, fresh: &Linear, scales: (f64, f64)) -> Linear {
        let (o, n) = (self.direction(scales), fresh.direction(scales));
        let pull = sub4(n, o);
        let turn = norm4(pull) / norm4(o).max(f64::MIN_POSITIVE);
        let side: f64 = pull.iter().zip(self.pull).map(|(a, b)| a * b).sum();
        // The last fresh direction, o + (1 − weight)·pull_last, and how far the fresh
        // one moved from it, against the pull.
        let last_fresh: [f64; 4] =
            std::array::from_fn(|i| o[i] + (1.0 - self.weight) * self.pull[i]);
        let moved = if self.turn.is_finite() {
            norm4(sub4(n, last_fresh)) / norm4(pull).max(f64::MIN_POSITIVE)
        } else {
            f64::INFINITY
        };
        let flipped = side < 0.0;
        let refuted = self.refuted || (flipped && self.jumped);
        let damping = if flipped {
            (self.damping / 2.0).max(MIN_DAMPING)
        } else if side > 0.0 && turn > 0.9 * self.turn {
            (self.damping * 2.0).min(1.0)
        } else {
            self.damping
        };
        // The share of the way the damping leaves that the jump adds.
        let share = if side > 0.0 && !refuted {
            (1.0 - moved / STILL).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let jumped = share > 0.5 && damping < 1.0;
        let weight = damping + (1.0 - damping) * share;
        let mut grad = self.grad;
        for (g, f) in grad.iter_mut().zip(fresh.grad) {
            *g += weight * (f - *g);
        }
        Linear {
            grad,
            windup: self.windup + weight * (fresh.windup - self.windup),
            damping,
            turn,
            pull,
            weight,
            jumped,
            refuted,
            ..*fresh
        }
    }
}

fn sub4(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]]
}

fn norm4(v: [f64; 4]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// Largest relative change, over the loaded nodes, of the generalised force direction
/// (∂g/∂w, ∂g/∂v, ∂g/∂γ / h, ∂g/∂θ / R) from `old` to `new` (nodes without an old
/// linearisation are skipped); `scales` = (h, R) make the components comparable.
pub(super) fn direction_change(
    old: &[Option<Linear>],
    new: &[Option<Linear>],
    forces: &[f64],
    scales: (f64, f64),
) -> f64 {
    old.iter()
        .zip(new)
        .zip(forces)
        .filter(|(_, &f)| f > 0.0)
        .filter_map(|((o, n), _)| {
            let (o, n) = (o.as_ref()?.direction(scales), n.as_ref()?.direction(scales));
            Some(norm4(sub4(n, o)) / norm4(o).max(f64::MIN_POSITIVE))
        })
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A node on the segment from branch A (t = 0) to branch B (t = 1): direction
    /// (1, t, 0), torque arm 0.
    fn at(t: f64) -> Linear {
        Linear::fresh(0.0, [1.0, t, 0.0], 0.0, 0.0)
    }

    fn t_of(l: &Linear) -> f64 {
        l.grad[1]
    }

    /// The blend's rounds from the fresh gradient `start`, with `fresh(k, t)` the
    /// fresh gradient in round k at the blend t, until the direction change is below
    /// 10⁻³: the blends.
    fn polish(start: f64, fresh: impl Fn(usize, f64) -> f64) -> Vec<Linear> {
        let mut l = at(start);
        let mut out = vec![l];
        for k in 0..200 {
            let next = l.blend(&at(fresh(k, t_of(&l))), (1.0, 1.0));
            let change = direction_change(&[Some(l)], &[Some(next)], &[1.0], (1.0, 1.0));
            out.push(next);
            l = next;
            if change < 1e-3 {
                break;
            }
        }
        out
    }

    /// A node that overshoots once (its fresh gradient goes from t = 1 to t = 0.4, and
    /// stays there, as in a state that settles) takes the settled gradient in the
    /// round after the flip (to rounding) and is at rest one round later; the blend at
    /// w = ½ without the jump takes eleven blends.
    #[test]
    fn a_settled_gradient_is_taken_after_a_flip() {
        let blends = polish(0.0, |k, _| if k == 0 { 1.0 } else { 0.4 });
        let ts: Vec<f64> = blends.iter().map(t_of).collect();
        // Fresh 1 (weight 1), flip to 0.4 (w = ½: 0.7), the jump to 0.4, at rest.
        assert_eq!(ts.len(), 5, "blends {ts:?}");
        assert!((ts[2] - 0.7).abs() < 1e-15, "{ts:?}");
        assert!(
            (ts[3] - 0.4).abs() < 1e-12 && (ts[4] - 0.4).abs() < 1e-12,
            "{ts:?}"
        );
        assert!(blends[3].jumped && !blends[3].refuted);
        assert_eq!(blends[3].damping, 0.5, "the jump keeps the damping");
    }

    /// A node whose gradient flips at a kink (t* = 0.3: B below, A above) may jump to
    /// a branch once; the flip that follows refutes the jump, and the node bisects to
    /// the kink like the blend without jumps, and jumps no more.
    #[test]
    fn a_jump_across_a_kink_is_refuted_and_the_blend_settles_on_the_kink() {
        let kink = 0.3;
        let blends = polish(0.0, |_, t| if t < kink { 1.0 } else { 0.0 });
        let jumps = blends.iter().filter(|l| l.jumped).count();
        assert_eq!(jumps, 1, "one jump");
        let first = blends.iter().position(|l| l.jumped).unwrap();
        assert!(
            blends[first + 1].refuted,
            "the flip after the jump refutes it"
        );
        assert!(blends[first + 1..].iter().all(|l| l.refuted && !l.jumped));
        let last = t_of(blends.last().unwrap());
        assert!(blends.len() < 60, "{} blends", blends.len());
        assert!(
            (last - kink).abs() < 0.01,
            "settled at t = {last}, kink at {kink}"
        );
    }
}
