//! The loaded solve (MODEL.md §5): rounds of linearised tooth contact around the
//! current state — two rounds of fresh gradients, then polishing rounds that blend
//! each node's fresh gradient into its last direction, until the force directions are
//! the gradients of the state they act in.

use super::*;
use crate::analysis::half_turn::HalfTurn;
use rustc_hash::FxHashMap as HashMap;

/// A round's contact problem as solved: in full (the full compliance matrix), or as
/// its half turn's reduction built directly.
enum Solved {
    Full(Problem),
    Half(HalfTurn),
}

impl Solved {
    /// The full problem's strain energy of its solution's forces.
    fn strain_energy(&self, forces: &[f64]) -> f64 {
        match self {
            Solved::Full(p) => p.strain_energy(forces),
            Solved::Half(h) => h.strain_energy(forces),
        }
    }

    /// The compliance's storage, for the next round.
    fn into_compliance(self) -> Mat<f64> {
        match self {
            Solved::Full(p) => p.compliance,
            Solved::Half(h) => h.into_compliance(),
        }
    }
}

impl LoadedModel {
    /// Solves the loaded drive at generator angle `psi` (rad) under output torque
    /// `torque` (N·m), starting from `start` if given (a neighbouring load or angle).
    /// A contact solver's failure is an [`Error::SolveFailed`] that names the angle;
    /// the linearisation's is [`Error::LinearisationNoConvergence`].
    pub fn solve(&self, psi: f64, torque: f64, start: Option<&LoadedState>) -> Result<LoadedState> {
        if !(psi.is_finite() && torque.is_finite() && torque >= 0.0) {
            return Err(Error::invalid(
                "load.output_torque_nm",
                torque,
                "must be finite and not negative",
            ));
        }
        let (ri, ro) = self.races;
        let cage = kinematics::cage_turn(&self.drive, psi, ri, ro);
        self.solve_with_cage(psi, cage, torque, start)
            .map_err(|e| e.at_state("loaded drive", psi, cage, torque))
    }

    /// [`Self::solve`] with the cage angle (ball 0 from the major axis, rad) given
    /// instead of following the generator by rolling; for energy checks. A model of
    /// the even harmonics hands a solve that meets a problem it cannot halve to the
    /// model of every harmonic ([`Self::full`]), from the same start.
    pub fn solve_with_cage(
        &self,
        psi: f64,
        cage: f64,
        torque: f64,
        start: Option<&LoadedState>,
    ) -> Result<LoadedState> {
        match self.solve_if_halved(psi, cage, torque, start)? {
            Some(state) => Ok(state),
            None => self.full()?.solve_with_cage(psi, cage, torque, start),
        }
    }

    /// [`Self::solve_with_cage`] on this model, `None` where a model of the even
    /// harmonics meets a problem that it cannot halve.
    fn solve_if_halved(
        &self,
        psi: f64,
        cage: f64,
        torque: f64,
        start: Option<&LoadedState>,
    ) -> Result<Option<LoadedState>> {
        let g = &self.generator;
        let (ri, ro) = self.races;
        let hat_offset = self.hat_offset(psi);
        let memo = self
            .base_memo
            .get([self.cam_amplitude, cage, hat_offset], || {
                g.problem_with_hats(self.cam_amplitude, cage, hat_offset)
            });
        let base = &memo.problem;
        let (nb, nh) = (g.balls, g.hat_nodes());
        let hat_angles = g.node_angles_from(hat_offset);
        let hat_trig = self.hat_trig_at(hat_offset);

        // Reference state: the previous solution, or the generator alone.
        let mut forces: Vec<f64>;
        let mut nodes: Vec<ToothNode>;
        let mut theta;
        let mut previous: Option<Solution> = None;
        let mut lin_prev: Vec<Option<Linear>>;
        match start {
            Some(s) => {
                nodes = s.nodes.clone();
                forces = s
                    .ball_loads
                    .iter()
                    .chain(&s.hat_forces)
                    .chain(&s.node_forces)
                    .copied()
                    .collect();
                theta = s.windup;
                lin_prev = s.linear.iter().map(|l| Some(*l)).collect();
                let mut sol = s.solution.clone();
                let from = s.hat_offset();
                self.move_hats(&mut forces, from, hat_offset);
                self.move_hats(&mut sol.forces, from, hat_offset);
                self.move_hats(&mut sol.gaps, from, hat_offset);
                previous = Some(sol);
            }
            None => {
                let partners = g.half_turn_partners();
                let Some((sol, _)) = g.solve_problem(base, partners.as_deref(), None)? else {
                    return Ok(None);
                };
                forces = sol.forces.clone();
                nodes = Vec::new();
                lin_prev = Vec::new();
                theta = 0.0;
            }
        }
        let mut last_error = f64::INFINITY;
        let mut last_turn = f64::INFINITY;
        let mut assembled: Option<Mat<f64>> = self.matrices.take();
        let mut pad = CompliancePad::default();
        // The field checked after a solve, when the next round starts from that state.
        let mut carried: Option<(Cached, f64)> = None;
        // A load step at the same generator and cage angles takes the start's flank
        // screen: the mesh is in the same frame, and the teeth have moved by what the
        // drift bounds ([`FlankScreen`]).
        let mut screen = match start {
            Some(s)
                if s.psi.to_bits() == psi.to_bits() && s.cage_angle.to_bits() == cage.to_bits() =>
            {
                s.flank_screen.as_deref().cloned()
            }
            _ => None,
        }
        .unwrap_or_else(|| {
            FlankScreen::new(
                &self.geometry,
                &self.face_nodes,
                self.options.contact_smoothing,
            )
        });
        let mut node_screen = NodeScreen::new(&self.geometry);
        // Per node, the linear gap that stands in for the exact one where the last
        // check skipped it (the next reference being the state it checked).
        let mut predicted: Vec<Option<f64>> = Vec::new();
        let mut screened_checks = 0;
        let mut contact_set_iterations = 0;
        let mut halved_rounds = 0;
        let mut waited = 0;
        for round in 1..=self.options.max_rounds {
            let (field, rim) = match carried.take() {
                Some(c) => c,
                None => {
                    let (f, rim) = self.field(
                        (&forces[nb..nb + nh], hat_offset),
                        &lin_prev,
                        &forces[nb + nh..],
                        &nodes,
                        theta,
                    )?;
                    (Cached::new(f).warm(&self.face_stations), rim)
                }
            };
            let setup = self.setup(psi, rim);
            screen.follow(&field, &setup);
            if round == 1 && start.is_some() {
                // A warm start keeps the start state's loaded nodes and takes the rest
                // as a cold start would (below): an inherited node that carries no
                // force and whose gap at the new reference is not below CANDIDATE_GAP
                // leaves. (Kept, they accumulated along a chain of positions — on
                // paper-2 from 612 nodes to 995, 546 of them clear by more than
                // FAR_GAP — and only cost.)
                let mut searched: HashMap<usize, f64> = HashMap::default();
                let keep: Vec<usize> = (0..nodes.len())
                    .filter(|&i| {
                        if forces[nb + nh + i] > 0.0 {
                            return true;
                        }
                        let node = self.canonical(&field, nodes[i]);
                        let slot = self.slot(node);
                        let gap = *searched.entry(slot).or_insert_with(|| {
                            let pose = setup.pose(node.tooth, self.face_nodes[node.hat], &field).0;
                            let (gap, radial) = self.screened_gap(&setup, &pose, node.flank);
                            screen.record(slot, &pose, gap, radial);
                            gap
                        });
                        gap < CANDIDATE_GAP
                    })
                    .collect();
                if keep.len() < nodes.len() {
                    // The complementarity warm start, cut to the same nodes.
                    cut_reference(&mut forces, &mut previous, nb + nh, nodes.len(), &keep);
                    lin_prev = keep.iter().map(|&i| lin_prev[i]).collect();
                    nodes = keep.iter().map(|&i| nodes[i]).collect();
                }
            }
            // Candidates: current nodes plus every flank whose gap is small.
            if round == 1 || nodes.is_empty() {
                let fresh = self.flanks_below(&setup, &field, &nodes, CANDIDATE_GAP, &mut screen);
                join_unloaded(&mut previous, nb + nh + nodes.len(), fresh.len());
                for node in fresh {
                    nodes.push(node);
                    forces.push(0.0);
                    lin_prev.push(None);
                }
            }
            // Fresh gradients where they matter; unloaded nodes well clear of contact,
            // whose gradients do not enter the forces, keep theirs and take only the
            // exact gap. From round FRESH_ROUNDS + 1 on the fresh gradients are blended.
            // Each node's linearisation is its own (in parallel, in order).
            let polish = round > FRESH_ROUNDS;
            let lin: Vec<Option<Linear>> = nodes
                .par_iter()
                .zip(&lin_prev)
                .enumerate()
                .map(|(i, (&n, old))| match old {
                    Some(o) if forces[nb + nh + i] <= 0.0 && o.gap > FAR_GAP => {
                        let gap = match predicted.get(i).copied().flatten() {
                            Some(g) => g,
                            None => self.node_gap(&setup, &field, n)?,
                        };
                        Some(o.with_gap(gap))
                    }
                    Some(o) if polish => {
                        let fresh = self.linearise(&setup, &field, n)?;
                        Some(o.blend(&fresh, self.scales()))
                    }
                    _ => self.linearise(&setup, &field, n),
                })
                .collect();
            let turned = direction_change(&lin_prev, &lin, &forces[nb + nh..], self.scales());
            last_turn = turned;
            // Drop nodes that left the mesh entirely (no gap at their peak), with their
            // reference forces and warm start.
            let keep: Vec<usize> = (0..nodes.len()).filter(|&i| lin[i].is_some()).collect();
            if keep.len() < nodes.len() {
                cut_reference(&mut forces, &mut previous, nb + nh, nodes.len(), &keep);
            }
            let nodes_k: Vec<ToothNode> = keep.iter().map(|&i| nodes[i]).collect();
            let lin: Vec<Linear> = keep.iter().filter_map(|&i| lin[i]).collect();
            nodes = nodes_k;
            let nt = nodes.len();
            // Once teeth carry the torque, the problem takes the loaded nodes and the
            // unloaded ones within WAIT_GAP. A node farther off waits outside, and
            // mostly stays open; if the new pose closes it, the exact check below sees
            // it, and it joins in the next round. (At the wedge 40 % of the nodes wait;
            // the compliance and the complementarity solve grow with the square of the
            // nodes inside.) From a reference without tooth forces (a cold
            // start) every candidate is inside: the windup is free there, and some
            // tooth must take the torque.
            let waiting = self.options.far_nodes_wait && forces[nb + nh..].iter().any(|&f| f > 0.0);
            let inside: Vec<usize> = (0..nt)
                .filter(|&i| !waiting || forces[nb + nh + i] > 0.0 || lin[i].gap <= WAIT_GAP)
                .collect();
            waited += nt - inside.len();
            let nodes_in: Vec<ToothNode> = inside.iter().map(|&i| nodes[i]).collect();
            let lin_in: Vec<Linear> = inside.iter().map(|&i| lin[i]).collect();
            let n = nb + nh + inside.len();

            // The ring's free unknowns (translation, tilt), then the windup.
            let ring = base.coupling.ncols();
            let mut coupling = Mat::<f64>::zeros(n, ring + 1);
            for i in 0..nb + nh {
                for k in 0..ring {
                    coupling[(i, k)] = base.coupling[(i, k)];
                }
            }
            for (a, l) in lin_in.iter().enumerate() {
                coupling[(nb + nh + a, ring)] = l.windup;
            }
            let mut gap0 = base.gap0.clone();
            let mut laws = base.laws.clone();
            for (l, node) in lin_in.iter().zip(&nodes_in) {
                // g = g_ref + ∇g·(u − u_ref) + b (θ_rim − θ_rim,ref), with u_ref the
                // reference field itself (its forces acted along the old directions).
                let u = self.node_displacement(l.angle, node.hat, &field);
                let du = l.grad[0] * u[0] + l.grad[1] * u[1] + l.grad[2] * u[2];
                gap0.push(l.gap - du - l.windup * rim);
                laws.push(Law::Linear {
                    stiffness: self.layer * self.face_weights[node.hat],
                });
            }
            // Hat gaps already include the teeth through c; the reference forces of the
            // teeth enter the hat rows through c as well.
            let mut problem = Problem {
                gap0,
                compliance: Mat::zeros(0, 0),
                coupling,
                load: {
                    let mut load = vec![0.0; ring];
                    load.push(-torque);
                    load
                },
                laws,
            };
            // The complementarity warm start (kept for all nodes), cut to those inside.
            let warm = previous
                .as_ref()
                .filter(|p| p.forces.len() == nb + nh + nt)
                .map(|p| pick_solution(p, nb + nh, &inside));
            let partners = self.problem_partners(&nodes_in);
            // The compliance of the contact nodes (written over the last round's
            // storage): for a model of the even harmonics with paired nodes the half
            // turn's reduced one directly, else the full matrix.
            let reduced = match partners.as_deref() {
                Some(p)
                    if self.parity() == Parity::Even && self.paired_linearisations(p, &lin_in) =>
                {
                    let canonical: Vec<usize> = (0..nodes_in.len())
                        .filter(|&a| nb + nh + a < p[nb + nh + a])
                        .collect();
                    let canonical_base = memo
                        .canonical
                        .get_or_init(|| self.canonical_base(&base.compliance));
                    let c = self.reduced_compliance(
                        canonical_base,
                        &canonical.iter().map(|&a| nodes_in[a]).collect::<Vec<_>>(),
                        &canonical.iter().map(|&a| lin_in[a]).collect::<Vec<_>>(),
                        &hat_trig,
                        assembled.take(),
                        &mut pad,
                    );
                    HalfTurn::with_reduced_compliance(&problem, p, c)
                }
                _ => None,
            };
            let (sol, halved, solved) = match reduced {
                Some(h) => (
                    h.solve_from(&g.options, warm.as_ref())?,
                    true,
                    Solved::Half(h),
                ),
                None => {
                    problem.compliance = self.contact_compliance(
                        &base.compliance,
                        &nodes_in,
                        &lin_in,
                        &hat_trig,
                        assembled.take(),
                        &mut pad,
                    );
                    let Some((sol, halved)) =
                        g.solve_problem(&problem, partners.as_deref(), warm.as_ref())?
                    else {
                        return Ok(None);
                    };
                    (sol, halved, Solved::Full(problem))
                }
            };
            halved_rounds += usize::from(halved);
            contact_set_iterations += sol.iterations;
            // The solution for all nodes: those outside carry nothing and keep their
            // reference gap (the linear one of a node inside).
            let sol_all = {
                let mut all = sol.clone();
                all.forces.truncate(nb + nh);
                all.gaps.truncate(nb + nh);
                all.forces.resize(nb + nh + nt, 0.0);
                all.gaps.extend(lin.iter().map(|l| l.gap));
                for (j, &i) in inside.iter().enumerate() {
                    all.forces[nb + nh + i] = sol.forces[nb + nh + j];
                    all.gaps[nb + nh + i] = sol.gaps[nb + nh + j];
                }
                all
            };
            forces.clone_from(&sol_all.forces);
            theta = sol.free[ring];
            // Exact gaps in the new pose against the linear ones.
            lin_prev = lin.iter().map(|l| Some(*l)).collect();
            let (field, rim) = self.field(
                (&forces[nb..nb + nh], hat_offset),
                &lin_prev,
                &forces[nb + nh..],
                &nodes,
                theta,
            )?;
            let field = Cached::new(field).warm(&self.face_stations);
            let setup = self.setup(psi, rim);
            screen.follow(&field, &setup);
            let ExactCheck {
                error: err,
                skipped,
                screened,
            } = self.check_exact(
                &setup,
                &field,
                &nodes,
                (&forces[nb + nh..], &sol_all.gaps[nb + nh..]),
                &mut node_screen,
            );
            screened_checks += screened;
            // Flanks that the new pose brings into overlap join.
            let fresh = self.flanks_below(&setup, &field, &nodes, 0.0, &mut screen);
            let joined = fresh.len();
            let settled = err < LINEAR_TOL && joined == 0;
            // The directions must be the gradients of the state they act in, or the
            // forces do not derive from the strain energy: the solve ends only when
            // the last round moved no loaded node's direction by more than the
            // tolerance (with a stale direction at one node, 91 % off, a state of
            // paper-1 at X_b = 4.34 had M_d 4 % low, and its neighbours, solved from it,
            // a different state).
            let converged = settled && turned < self.drive.numerics.direction_tolerance;
            for node in fresh {
                nodes.push(node);
                forces.push(0.0);
                lin_prev.push(None);
            }
            predicted = skipped;
            last_error = err;
            if converged {
                let ball_angles = g.ball_angles(cage);
                let ball_loads = forces[..nb].to_vec();
                let normal = -self.cam_amplitude
                    * ball_angles
                        .iter()
                        .zip(&ball_loads)
                        .map(|(t, p)| p * g.cam.derivative(*t))
                        .sum::<f64>();
                let slope = g.cage_slope(
                    self.cam_amplitude,
                    cage,
                    hat_offset,
                    (&ball_loads, &forces[nb..nb + nh]),
                    [sol.free[0], sol.free[1]],
                );
                let traction_torque = -slope * ri / (ri + ro);
                let node_angles = nodes
                    .iter()
                    .map(|nd| setup.tooth_angles(nd.tooth).1)
                    .collect();
                let energy = solved.strain_energy(&sol.forces);
                self.matrices.put(solved.into_compliance());
                return Ok(Some(LoadedState {
                    energy,
                    psi,
                    torque,
                    cage_angle: cage,
                    ball_angles,
                    ball_loads,
                    hat_angles: hat_angles.clone(),
                    hat_forces: forces[nb..nb + nh].to_vec(),
                    nodes,
                    node_forces: forces[nb + nh..].to_vec(),
                    node_angles,
                    windup: theta,
                    rim_windup: rim,
                    driving_torque: normal + traction_torque,
                    traction_torque,
                    linear: lin,
                    solution: sol_all,
                    flank_screen: Some(std::sync::Arc::new(screen)),
                    rounds: round,
                    contact_set_iterations,
                    halved_rounds,
                    screened_checks,
                    waited,
                    linearisation_error: err,
                }));
            }
            // The problem's compliance, whose storage the next round reuses, the state
            // just checked, which is the next round's reference, and its solution, the
            // next contact solve's start (with the joining flanks unloaded).
            assembled = Some(solved.into_compliance());
            carried = Some((field, rim));
            previous = Some(sol_all);
            join_unloaded(&mut previous, nb + nh + nt, joined);
        }
        Err(Error::LinearisationNoConvergence {
            rounds: self.options.max_rounds,
            psi_deg: psi.to_degrees(),
            torque_nm: torque,
            gap_error_um: last_error * 1e6,
            direction_change: last_turn,
            direction_tolerance: self.drive.numerics.direction_tolerance,
        })
    }
}

/// The first `head` entries of `v` (balls and bore hats), then the entries of the tooth
/// nodes `nodes` (indices into the nodes after them).
fn pick_nodes(v: &[f64], head: usize, nodes: &[usize]) -> Vec<f64> {
    let teeth = nodes.iter().map(|&i| v[head + i]);
    v[..head].iter().copied().chain(teeth).collect()
}

/// A contact solution cut to the tooth nodes `nodes` ([`pick_nodes`]).
fn pick_solution(p: &Solution, head: usize, nodes: &[usize]) -> Solution {
    Solution {
        forces: pick_nodes(&p.forces, head, nodes),
        gaps: pick_nodes(&p.gaps, head, nodes),
        ..p.clone()
    }
}

/// The complementarity warm start for `len` entries, extended by `joined` nodes that
/// join unloaded (a warm start that does not fit is dropped). The next solve starts
/// from the active set of the loaded nodes; a joining node enters it there if it
/// overlaps (its gap entry, which the solve does not read, is zero).
fn join_unloaded(previous: &mut Option<Solution>, len: usize, joined: usize) {
    *previous = previous
        .take()
        .filter(|p| p.forces.len() == len)
        .map(|mut p| {
            p.forces.resize(len + joined, 0.0);
            p.gaps.resize(len + joined, 0.0);
            p
        });
}

/// The reference forces and the complementarity warm start, both for `head` entries and
/// `len` tooth nodes, cut to the tooth nodes `keep` (a warm start that does not fit is
/// dropped).
fn cut_reference(
    forces: &mut Vec<f64>,
    previous: &mut Option<Solution>,
    head: usize,
    len: usize,
    keep: &[usize],
) {
    *previous = previous
        .take()
        .filter(|p| p.forces.len() == head + len)
        .map(|p| pick_solution(&p, head, keep));
    *forces = pick_nodes(forces, head, keep);
}
