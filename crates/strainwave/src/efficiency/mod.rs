//! Efficiency of the wave generator and of the mesh (MODEL.md §6; the paper's
//! equations (1)–(9)), averaged over the generator angle.
//!
//! **Averaging.** Balls and teeth are discrete, so everything ripples with two periods
//! of the generator angle ψ: the ball pattern relative to the cam repeats after
//! P_b = (2π/n)/|dc/dψ| (c the cage angle relative to the cam), the mesh pattern after
//! P_t = 2π/Z_b (one circular-spline pitch passes the wave). P_t ≪ P_b, and a plain
//! grid over P_b aliases the tooth ripple; the N positions are therefore a rank-1
//! lattice on the torus of the two phases: position i has ball phase i/N and tooth
//! phase (i·a mod N)/N, a the integer nearest N·0.618 that is coprime to N. The
//! mean of a smooth periodic function over such a lattice converges much faster
//! than over a line of samples.
//!
//! **Which equilibrium.** With interference the contact can have two equilibria at
//! one ψ (hysteresis over part of each tooth period; docs/loaded.md, "Virtual work over
//! the period"). The drive turning forward follows one until it ends and then snaps,
//! releasing energy that no loss term books, so a warm chain's mean M_d misses
//! M_c/|U| by the snaps it happens to take. With `numerics.branch_steps` = k > 0 each
//! position is approached from both sides, from ψ ∓ P_t/2 in k warm steps, and the
//! state of the lower total potential Π = E − M_c θ is taken: along the path of least Π
//! the potential is continuous, so its mean M_d meets virtual work. k = 0 keeps the
//! plain chain (each position warm from the previous one).
//!
//! At each position the mesh friction (eq. 7) needs a second state a small turn
//! Δψ = P_t/8 later; it is solved warm from the first.

pub mod mesh;
pub mod rolling;

use std::f64::consts::TAU;

use crate::analysis::loaded::{LoadedModel, LoadedState};
use crate::drive::DriveSpec;
use crate::error::Result;
use crate::kinematics;

/// Efficiency at one generator position.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Position {
    /// Generator angle ψ, rad.
    pub psi: f64,
    /// Lossless cam torque from the ball forces M_d0, N·m.
    pub driving_torque: f64,
    /// Rolling-loss moment on the cam L (eq. 3), N·m.
    pub bearing_loss: f64,
    /// Mesh friction work per unit generator turn, ΔA/Δψ, N·m.
    pub mesh_loss: f64,
    /// η_H (eq. 5).
    pub eta_generator: f64,
    /// η_mesh.
    pub eta_mesh: f64,
}

/// Efficiencies averaged over the generator angle.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Efficiency {
    /// Output torque M_c, N·m.
    pub torque: f64,
    /// The positions, in lattice order.
    pub positions: Vec<Position>,
    /// Mean lossless cam torque, N·m.
    pub driving_torque: f64,
    /// M_c/|U|, N·m.
    pub virtual_work_torque: f64,
    /// Mean rolling-loss moment, N·m.
    pub bearing_loss: f64,
    /// Mean mesh friction torque on the cam, N·m.
    pub mesh_loss: f64,
    /// η_H of the means: M_d0/(M_d0 + L).
    pub eta_generator: f64,
    /// η_mesh of the sums: useful/(useful + ΔA).
    pub eta_mesh: f64,
    /// Ball period P_b and tooth period P_t of ψ, rad.
    pub periods: (f64, f64),
}

impl Efficiency {
    /// η = η_H · η_mesh (the paper's total).
    pub fn eta_total(&self) -> f64 {
        self.eta_generator * self.eta_mesh
    }

    /// Input torque on the cam: lossless part plus both losses, N·m.
    pub fn input_torque(&self) -> f64 {
        self.driving_torque + self.bearing_loss + self.mesh_loss
    }

    /// (min, max) over the positions of a quantity.
    pub fn ripple(&self, f: impl Fn(&Position) -> f64) -> (f64, f64) {
        self.positions
            .iter()
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                (lo.min(x), hi.max(x))
            })
    }
}

/// How the period means sample the generator angle: the positions of the lattice and
/// the warm steps by which each is approached from either side (the drive's
/// `numerics.generator_positions` and `numerics.branch_steps` by default).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Sampling {
    /// Generator positions of the lattice (at least 2).
    pub positions: usize,
    /// Warm steps over half a tooth period from either side (0: the warm chain).
    pub branch_steps: usize,
}

impl Sampling {
    /// The drive's own sampling.
    pub fn of(drive: &crate::drive::DriveSpec) -> Sampling {
        Sampling {
            positions: drive.numerics.generator_positions.max(2) as usize,
            branch_steps: drive.numerics.branch_steps.max(0) as usize,
        }
    }
}

/// The two ripple periods of ψ: (ball pattern, mesh pattern), rad.
pub fn periods(model: &LoadedModel) -> (f64, f64) {
    let d = &model.drive;
    let g = &model.generator;
    let ro = g.outer_race_radius;
    let ri = ro - g.ball_diameter;
    let cage_rate = kinematics::cage_turn(d, 1.0, ri, ro).abs();
    let balls = g.balls as f64;
    (TAU / balls / cage_rate, TAU / d.gears.teeth_circular as f64)
}

/// The lattice of `n` generator positions over the two periods, rad.
pub fn lattice(n: usize, (ball, tooth): (f64, f64)) -> Vec<f64> {
    let gcd = |mut a: usize, mut b: usize| {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    let golden = (n as f64 * 0.618_033_988_749_895).round() as usize;
    let a = (0..n)
        .flat_map(|d| [golden + d, golden.saturating_sub(d)])
        .find(|&a| a > 0 && gcd(a, n) == 1)
        .unwrap_or(1);
    (0..n)
        .map(|i| {
            let base = ball * i as f64 / n as f64;
            // Shift by less than one tooth period to the wanted tooth phase.
            let want = ((i * a) % n) as f64 / n as f64;
            let have = (base / tooth).rem_euclid(1.0);
            base + (want - have).rem_euclid(1.0) * tooth
        })
        .collect()
}

/// Solves the drive at the lattice positions and evaluates the efficiencies.
/// `progress(total)` is called once for each state solved, of `total` = 2 × the
/// positions (each position's state and its friction state; from several threads, in
/// the order they finish). Returns the efficiency and the first
/// position's state (a warm start for the next torque of a sweep).
///
/// The first position is solved from `start`, each next one warm from the one
/// before ([`first_position`], [`evaluate_from`]); the friction states, which
/// nothing else starts from, are solved in parallel with that chain (rayon), so the
/// result is the same whatever the number of threads.
pub fn evaluate(
    model: &LoadedModel,
    torque: f64,
    start: Option<&LoadedState>,
    progress: impl Fn(usize) + Sync,
) -> Result<(Efficiency, LoadedState)> {
    evaluate_sampled(model, torque, start, Sampling::of(&model.drive), progress)
}

/// [`evaluate`] with the generator angle sampled by `sampling` instead of the drive's
/// own numerics.
pub fn evaluate_sampled(
    model: &LoadedModel,
    torque: f64,
    start: Option<&LoadedState>,
    sampling: Sampling,
    progress: impl Fn(usize) + Sync,
) -> Result<(Efficiency, LoadedState)> {
    let first = first_sampled(model, torque, start, sampling)?;
    let eff = evaluate_from_sampled(model, torque, &first, sampling, progress)?;
    Ok((eff, first))
}

/// The state at the first lattice position under `torque`, solved from `start`: what
/// [`evaluate_from`] continues from, and the warm start of the next torque.
pub fn first_position(
    model: &LoadedModel,
    torque: f64,
    start: Option<&LoadedState>,
) -> Result<LoadedState> {
    first_sampled(model, torque, start, Sampling::of(&model.drive))
}

/// [`first_position`] on the lattice of `sampling`.
fn first_sampled(
    model: &LoadedModel,
    torque: f64,
    start: Option<&LoadedState>,
    sampling: Sampling,
) -> Result<LoadedState> {
    let per = periods(model);
    let psi = lattice(sampling.positions, per)[0];
    position_state(model, psi, torque, start, per.1, sampling.branch_steps)
}

/// [`evaluate`] from the first position's state (from [`first_position`] under the
/// same torque): the other positions in a chain, each warm from the one before, and
/// at each the friction state a turn Δψ on, solved in parallel with the chain.
pub fn evaluate_from(
    model: &LoadedModel,
    torque: f64,
    first: &LoadedState,
    progress: impl Fn(usize) + Sync,
) -> Result<Efficiency> {
    evaluate_from_sampled(model, torque, first, Sampling::of(&model.drive), progress)
}

/// [`evaluate_from`] on the lattice of `sampling`.
fn evaluate_from_sampled(
    model: &LoadedModel,
    torque: f64,
    first: &LoadedState,
    sampling: Sampling,
    progress: impl Fn(usize) + Sync,
) -> Result<Efficiency> {
    let forces = period_forces(model, torque, first, sampling, progress)?;
    Ok(losses(
        &model.drive,
        model.generator.outer_race_radius,
        &forces,
    ))
}

/// What the loss formulas read of one generator position's force analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct PositionForces {
    /// Generator angle ψ, rad.
    pub psi: f64,
    /// Lossless cam torque M_d0, N·m.
    pub driving_torque: f64,
    /// Ball loads, N (eq. 1 reads them).
    pub ball_loads: Vec<f64>,
    /// Σ_k ∫ q̄_k ΔS_k dz over the turn Δψ to the friction state (eqs. 7–9 without
    /// f_tr), J.
    pub sliding_work: f64,
}

/// The force analysis of one period at one torque: everything of the solved states
/// that the losses (eqs. 1–9) read, so that a change of a key the force analysis
/// does not read (the friction coefficient, the rolling-resistance coefficient)
/// needs no new solve ([`losses`]).
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodForces {
    /// Output torque M_c, N·m.
    pub torque: f64,
    /// Ball period P_b and tooth period P_t of ψ, rad.
    pub periods: (f64, f64),
    /// The turn Δψ from each position to its friction state, rad.
    pub dpsi: f64,
    /// The positions, in lattice order.
    pub positions: Vec<PositionForces>,
}

/// The force analysis of the period from the first position's state: the other
/// positions in a chain, each warm from the one before, and at each the friction
/// state a turn Δψ = P_t/8 on, solved in parallel with the chain (docs/model.md §6).
pub fn period_forces(
    model: &LoadedModel,
    torque: f64,
    first: &LoadedState,
    sampling: Sampling,
    progress: impl Fn(usize) + Sync,
) -> Result<PeriodForces> {
    let n = sampling.positions;
    let per = periods(model);
    let psis = lattice(n, per);
    let dpsi = per.1 / 8.0;
    // Each position's sliding work once its two states are solved.
    let sliding_at = |s0: &LoadedState| -> Result<f64> {
        let s1 = solve_warm_or_cold(model, s0.psi + dpsi, torque, Some(s0))?;
        mesh::sliding_work_between(model, s0, &s1)
    };
    let mut states: Vec<LoadedState> = Vec::with_capacity(n);
    let mut slides: Vec<Option<Result<f64>>> = (0..n).map(|_| None).collect();
    // The chain runs on a thread of the pool (`scope`, not `in_place_scope`): a
    // solve's own parallel loops, started from a thread outside it, would wait in the
    // pool's queue behind the friction states (the period mean 30 % slower).
    let chain = rayon::scope(|scope| -> Result<()> {
        let mut s0 = first.clone();
        for (i, (&psi, slot)) in psis.iter().zip(slides.iter_mut()).enumerate() {
            if i > 0 {
                s0 = position_state(model, psi, torque, Some(&s0), per.1, sampling.branch_steps)?;
            }
            let own = s0.clone();
            let (sliding_at, progress) = (&sliding_at, &progress);
            scope.spawn(move |_| {
                *slot = Some(sliding_at(&own));
                progress(2 * n);
            });
            states.push(s0.clone());
            progress(2 * n);
        }
        Ok(())
    });
    chain?;
    let mut positions = Vec::with_capacity(n);
    for (s0, sliding) in states.into_iter().zip(slides) {
        positions.push(PositionForces {
            psi: s0.psi,
            driving_torque: s0.driving_torque,
            sliding_work: sliding.expect("every spawned friction state has run")?,
            ball_loads: s0.ball_loads,
        });
    }
    Ok(PeriodForces {
        torque,
        periods: per,
        dpsi,
        positions,
    })
}

/// The efficiencies of a period's force analysis under the loss data of `drive`
/// (a drive whose force analysis is `forces`' own): the rolling loss of eqs. (1)–(3)
/// from the ball loads, η_H by eq. (5), the friction work f_tr · Σ∫ q̄ ΔS dz of
/// eq. (7) and η_mesh, each position's and the period means'.
pub fn losses(drive: &DriveSpec, outer_race_radius: f64, forces: &PeriodForces) -> Efficiency {
    let torque = forces.torque;
    let n = forces.positions.len();
    let dpsi = forces.dpsi;
    let u = kinematics::gear_ratio(drive).abs();
    let out_rate = 1.0 / u;
    let rolling = rolling::Rolling::new(drive, outer_race_radius);
    let f = drive.mesh.friction_coefficient;
    let mut positions = Vec::with_capacity(n);
    for p in &forces.positions {
        let friction = f * p.sliding_work;
        let useful = torque * out_rate * dpsi;
        let bearing_loss = rolling.loss_moment(&p.ball_loads);
        positions.push(Position {
            psi: p.psi,
            driving_torque: p.driving_torque,
            bearing_loss,
            mesh_loss: friction / dpsi,
            eta_generator: rolling::generator_efficiency(p.driving_torque, bearing_loss),
            eta_mesh: mesh::mesh_efficiency(useful, friction),
        });
    }
    let mean = |f: &dyn Fn(&Position) -> f64| positions.iter().map(f).sum::<f64>() / n as f64;
    let driving_torque = mean(&|p| p.driving_torque);
    let bearing_loss = mean(&|p| p.bearing_loss);
    let mesh_loss = mean(&|p| p.mesh_loss);
    let useful = torque * out_rate;
    Efficiency {
        torque,
        driving_torque,
        virtual_work_torque: torque * out_rate,
        bearing_loss,
        mesh_loss,
        eta_generator: rolling::generator_efficiency(driving_torque, bearing_loss),
        eta_mesh: mesh::mesh_efficiency(useful, mesh_loss),
        positions,
        periods: forces.periods,
    }
}

/// The state taken at generator position ψ: with k = `branch_steps` > 0, the
/// lower-Π of the two states reached from ψ − P_t/2 and from ψ + P_t/2 in k warm steps
/// each (the first step from `start`; a side that does not converge is dropped); with
/// k = 0, the solve warm from `start`.
fn position_state(
    model: &LoadedModel,
    psi: f64,
    torque: f64,
    start: Option<&LoadedState>,
    tooth_period: f64,
    k: usize,
) -> Result<LoadedState> {
    if k == 0 {
        return solve_warm_or_cold(model, psi, torque, start);
    }
    // ψ − P_t/2 and ψ + P_t/2 are one tooth period apart: the same mesh phase, the
    // ball pattern 2–7 % of its period on; the second start is solved warm from the
    // first.
    let arrive = |side: f64, from: Option<&LoadedState>| -> Result<(LoadedState, LoadedState)> {
        let at = |j: usize| psi + side * 0.5 * tooth_period * (1.0 - j as f64 / k as f64);
        let first = solve_warm_or_cold(model, at(0), torque, from)?;
        let mut s = solve_warm_or_cold(model, at(1), torque, Some(&first))?;
        for j in 2..=k {
            s = solve_warm_or_cold(model, at(j), torque, Some(&s))?;
        }
        Ok((first, s))
    };
    // A side whose path does not converge is dropped; the position fails only if both
    // do (the first side's error is reported).
    let forward = arrive(-1.0, start);
    let from = forward.as_ref().ok().map(|(first, _)| first).or(start);
    let backward = arrive(1.0, from);
    match (forward, backward) {
        (Ok((_, f)), Ok((_, b))) => Ok(if b.potential() < f.potential() { b } else { f }),
        (Ok((_, one)), Err(_)) | (Err(_), Ok((_, one))) => Ok(one),
        (Err(e), Err(_)) => Err(e),
    }
}

/// A solve warm-started from `start`, and, if that does not converge, cold: a warm start
/// from a distant position or torque can leave the linearisation creeping between two
/// contact sets (drive 2 at 1200 N·m, ψ = 0.22°: 100 rounds warm, 22 cold). Where the
/// warm solve converges its result is kept, so a fallback never changes a solved point.
fn solve_warm_or_cold(
    model: &LoadedModel,
    psi: f64,
    torque: f64,
    start: Option<&LoadedState>,
) -> Result<LoadedState> {
    match model.solve(psi, torque, start) {
        Err(e) if start.is_some() && e.is_non_convergence() => model.solve(psi, torque, None),
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lattice_covers_both_phases_once() {
        let (ball, tooth) = (0.48, 0.0317);
        for n in [6usize, 12, 13, 24] {
            let p = lattice(n, (ball, tooth));
            let mut tooth_phase: Vec<usize> = p
                .iter()
                .map(|&x| ((x / tooth).rem_euclid(1.0) * n as f64).round() as usize % n)
                .collect();
            tooth_phase.sort_unstable();
            assert_eq!(tooth_phase, (0..n).collect::<Vec<_>>(), "n = {n}");
            for (i, &x) in p.iter().enumerate() {
                let base = ball * i as f64 / n as f64;
                assert!(x >= base - 1e-15 && x < base + tooth, "n = {n}, i = {i}");
            }
        }
    }
}
