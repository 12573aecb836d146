//! A tooth node's linearised gap (MODEL.md §5) and how its force direction is
//! updated from round to round: fresh, or blended into the last one while the
//! gradient flips or creeps (the polishing rounds of [`super::solve`]).

/// Smallest weight of the fresh gradient in the polishing rounds' blend.
const MIN_DAMPING: f64 = 1.0 / 1024.0;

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
    pub(super) fn blend(&self, fresh: &Linear, scales: (f64, f64)) -> Linear {
        let (o, n) = (self.direction(scales), fresh.direction(scales));
        let pull = sub4(n, o);
        let turn = norm4(pull) / norm4(o).max(f64::MIN_POSITIVE);
        let side: f64 = pull.iter().zip(self.pull).map(|(a, b)| a * b).sum();
        let damping = if side < 0.0 {
            (self.damping / 2.0).max(MIN_DAMPING)
        } else if side > 0.0 && turn > 0.9 * self.turn {
            (self.damping * 2.0).min(1.0)
        } else {
            self.damping
        };
        let mut grad = self.grad;
        for (g, f) in grad.iter_mut().zip(fresh.grad) {
            *g += damping * (f - *g);
        }
        Linear {
            grad,
            windup: self.windup + damping * (fresh.windup - self.windup),
            damping,
            turn,
            pull,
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
