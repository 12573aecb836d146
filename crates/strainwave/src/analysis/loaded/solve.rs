//! The loaded solve (docs/model.md §5): rounds of linearised tooth contact around the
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
    /// harmonics meets a problem that it cannot halve: the linearisation rounds of
    /// docs/model.md §5, "The loaded drive: linearisation rounds", each a step below
    /// (the reference, the flank screen, the linearisation, the nodes that wait, the
    /// assembly, the contact solve, the exact check) until the check finds the state
    /// settled ([`Self::finish`]).
    fn solve_if_halved(
        &self,
        psi: f64,
        cage: f64,
        torque: f64,
        start: Option<&LoadedState>,
    ) -> Result<Option<LoadedState>> {
        let at = self.solve_point(psi, cage, torque);
        let Some(mut r) = self.reference(&at, start)? else {
            return Ok(None);
        };
        for round in 1..=self.options.max_rounds {
            r.stats.rounds = round;
            let (field, rim) = self.reference_field(&at, &mut r)?;
            let setup = self.setup(psi, rim);
            r.screen.follow(&field, &setup);
            if round == 1 && start.is_some() {
                self.leave_inherited(&at, &mut r, &setup, &field);
            }
            if round == 1 || r.nodes.is_empty() {
                self.screen_candidates(&at, &mut r, &setup, &field);
            }
            let lin = self.linearise_round(&at, &mut r, &setup, &field, round > FRESH_ROUNDS)?;
            let inside = self.inside(&at, &mut r, &lin);
            let problem = self.linear_problem(&at, &inside, &field, rim, torque);
            let (solved, partners) = self.assemble(&at, &mut r, problem, &inside);
            let Some(sol) =
                self.solve_contact(&at, &mut r, &solved, partners.as_deref(), &inside)?
            else {
                return Ok(None);
            };
            let sol_all = spread(&sol, at.head, &lin, &inside.index);
            let nt = r.nodes.len();
            let checked = self.check(&at, &mut r, &sol, &sol_all, &lin)?;
            if checked.converged {
                return Ok(Some(
                    self.finish(&at, r, &sol, sol_all, lin, solved, &checked),
                ));
            }
            // The problem's compliance, whose storage the next round reuses, the state
            // just checked, which is the next round's reference, and its solution, the
            // next contact solve's start (with the joining flanks unloaded).
            r.assembled = Some(solved.into_compliance());
            r.carried = Some((checked.field, checked.rim));
            r.previous = Some(sol_all);
            join_unloaded(&mut r.previous, at.head + nt, checked.joined);
        }
        Err(Error::LinearisationNoConvergence {
            rounds: self.options.max_rounds,
            psi_deg: psi.to_degrees(),
            torque_nm: torque,
            gap_error_um: r.stats.linearisation_error * 1e6,
            direction_change: r.turned,
            direction_tolerance: self.drive.numerics.direction_tolerance,
        })
    }

    /// The angles and the load of a solve with the base problem of the balls and bore
    /// hats there (from the memo of the last solve's, or built), which no round
    /// changes (docs/model.md §5, "Unknowns and the Galerkin system").
    fn solve_point(&self, psi: f64, cage: f64, torque: f64) -> SolvePoint<'_> {
        let g = &self.generator;
        let hat_offset = self.hat_offset(psi);
        let base = self
            .base_memo
            .get([self.cam_amplitude, cage, hat_offset], || {
                g.problem_with_hats(self.cam_amplitude, cage, hat_offset)
            });
        let (nb, nh) = (g.balls, g.hat_nodes());
        let hat_trig = self.hat_trig_at(hat_offset);
        SolvePoint {
            psi,
            cage,
            torque,
            hat_offset,
            base,
            hat_trig,
            nb,
            head: nb + nh,
        }
    }

    /// The first round's reference state: the start's forces, nodes, windup, force
    /// directions and contact solution (its hat entries moved onto this angle's hats),
    /// or without a start the generator's solution alone (no tooth nodes, θ = 0);
    /// with the flank screen of a start at the same generator and cage angles, else a
    /// new one. `None` where the generator's problem cannot be halved.
    fn reference(
        &self,
        at: &SolvePoint,
        start: Option<&LoadedState>,
    ) -> Result<Option<Rounds<'_>>> {
        let g = &self.generator;
        let forces: Vec<f64>;
        let nodes: Vec<ToothNode>;
        let theta;
        let mut previous: Option<Solution> = None;
        let lin_prev: Vec<Option<Linear>>;
        match start {
            Some(s) => {
                nodes = s.nodes.clone();
                let mut f: Vec<f64> = s
                    .ball_loads
                    .iter()
                    .chain(&s.hat_forces)
                    .chain(&s.node_forces)
                    .copied()
                    .collect();
                theta = s.windup;
                lin_prev = s.warm.linear.iter().map(|l| Some(*l)).collect();
                let mut sol = s.warm.solution.clone();
                let from = s.hat_offset();
                self.move_hats(&mut f, from, at.hat_offset);
                self.move_hats(&mut sol.forces, from, at.hat_offset);
                self.move_hats(&mut sol.gaps, from, at.hat_offset);
                forces = f;
                previous = Some(sol);
            }
            None => {
                let partners = g.half_turn_partners();
                let Some((sol, _)) = g.solve_problem(at.base(), partners.as_deref(), None)? else {
                    return Ok(None);
                };
                forces = sol.forces.clone();
                nodes = Vec::new();
                lin_prev = Vec::new();
                theta = 0.0;
            }
        }
        // A load step at the same generator and cage angles takes the start's flank
        // screen: the mesh is in the same frame, and the teeth have moved by what the
        // drift bounds ([`FlankScreen`]).
        let screen = match start {
            Some(s)
                if s.psi.to_bits() == at.psi.to_bits()
                    && s.cage_angle.to_bits() == at.cage.to_bits() =>
            {
                s.warm.flank_screen.as_deref().cloned()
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
        Ok(Some(Rounds {
            forces,
            nodes,
            theta,
            previous,
            lin_prev,
            predicted: Vec::new(),
            carried: None,
            assembled: self.matrices.take(),
            pad: CompliancePad::default(),
            screen,
            node_screen: NodeScreen::new(&self.geometry),
            stats: SolveStats {
                linearisation_error: f64::INFINITY,
                ..SolveStats::default()
            },
            turned: f64::INFINITY,
        }))
    }

    /// The round's reference field and rim windup: the field that the last round's
    /// check computed, or that of the reference forces along their directions
    /// ([`Self::field`]).
    fn reference_field<'m>(
        &'m self,
        at: &SolvePoint,
        r: &mut Rounds<'m>,
    ) -> Result<(Cached<'m>, f64)> {
        Ok(match r.carried.take() {
            Some(c) => c,
            None => {
                let (f, rim) = self.field(
                    (&r.forces[at.nb..at.head], at.hat_offset),
                    &r.lin_prev,
                    &r.forces[at.head..],
                    &r.nodes,
                    r.theta,
                )?;
                (Cached::new(f).warm(&self.face_stations), rim)
            }
        })
    }

    /// A warm start keeps the start state's loaded nodes and takes the rest as a cold
    /// start would ([`Self::screen_candidates`]): an inherited node that carries no
    /// force and whose gap at the new reference is not below [`CANDIDATE_GAP`] leaves,
    /// with its reference force, direction and warm start. (Kept, they accumulated
    /// along a chain of positions — on paper-2 from 612 nodes to 995, 546 of them clear
    /// by more than FAR_GAP — and only cost.)
    fn leave_inherited(&self, at: &SolvePoint, r: &mut Rounds, setup: &MeshSetup, field: &Cached) {
        let mut searched: HashMap<usize, f64> = HashMap::default();
        let keep: Vec<usize> = (0..r.nodes.len())
            .filter(|&i| {
                if r.forces[at.head + i] > 0.0 {
                    return true;
                }
                let node = self.canonical(field, r.nodes[i]);
                let slot = self.slot(node);
                let gap = *searched.entry(slot).or_insert_with(|| {
                    let pose = setup.pose(node.tooth, self.face_nodes[node.hat], field).0;
                    let (gap, radial) = self.screened_gap(setup, &pose, node.flank);
                    r.screen.record(slot, &pose, gap, radial);
                    gap
                });
                gap < CANDIDATE_GAP
            })
            .collect();
        if keep.len() < r.nodes.len() {
            // The complementarity warm start, cut to the same nodes.
            cut_reference(
                &mut r.forces,
                &mut r.previous,
                at.head,
                r.nodes.len(),
                &keep,
            );
            r.lin_prev = keep.iter().map(|&i| r.lin_prev[i]).collect();
            r.nodes = keep.iter().map(|&i| r.nodes[i]).collect();
        }
    }

    /// The candidates: every flank whose gap at the reference is below
    /// [`CANDIDATE_GAP`] joins the current nodes unloaded, the flank screen sparing
    /// the search of those that cannot have closed ([`FlankScreen`]).
    fn screen_candidates(
        &self,
        at: &SolvePoint,
        r: &mut Rounds,
        setup: &MeshSetup,
        field: &Cached,
    ) {
        let fresh = self.flanks_below(setup, field, &r.nodes, CANDIDATE_GAP, &mut r.screen);
        join_unloaded(&mut r.previous, at.head + r.nodes.len(), fresh.len());
        r.join(fresh);
    }

    /// Each node's linearisation about the reference (docs/model.md §5, "The loaded
    /// drive: linearisation rounds"): fresh gradients where they matter; unloaded
    /// nodes well clear of contact ([`FAR_GAP`]), whose gradients do not enter the
    /// forces, keep theirs and take only the exact gap (or the linear one that the
    /// last check's node screen left). With `polish` (from round [`FRESH_ROUNDS`] + 1
    /// on) the fresh gradients are blended into the last directions
    /// ([`Linear::blend`]). Each node's linearisation is its own (in parallel, in
    /// order). Records the loaded directions' change in [`Rounds::turned`] and drops
    /// the nodes that left the mesh entirely (no gap at their peak), with their
    /// reference forces and warm start.
    fn linearise_round<'a>(
        &self,
        at: &SolvePoint,
        r: &mut Rounds,
        setup: &MeshSetup<'a>,
        field: &Cached<'a>,
        polish: bool,
    ) -> Result<Vec<Linear>> {
        let forces = &r.forces;
        let predicted = &r.predicted;
        let lin: Vec<Option<Linear>> = r
            .nodes
            .par_iter()
            .zip(&r.lin_prev)
            .enumerate()
            .map(|(i, (&n, old))| match old {
                Some(o) if forces[at.head + i] <= 0.0 && o.gap > FAR_GAP => {
                    let gap = match predicted.get(i).copied().flatten() {
                        Some(g) => g,
                        None => self.node_gap(setup, field, n)?,
                    };
                    Some(o.with_gap(gap))
                }
                Some(o) if polish => {
                    let fresh = self.linearise(setup, field, n)?;
                    Some(o.blend(&fresh, self.scales()))
                }
                _ => self.linearise(setup, field, n),
            })
            .collect();
        r.turned = direction_change(&r.lin_prev, &lin, &r.forces[at.head..], self.scales());
        let keep: Vec<usize> = (0..r.nodes.len()).filter(|&i| lin[i].is_some()).collect();
        if keep.len() < r.nodes.len() {
            cut_reference(
                &mut r.forces,
                &mut r.previous,
                at.head,
                r.nodes.len(),
                &keep,
            );
        }
        r.nodes = keep.iter().map(|&i| r.nodes[i]).collect();
        Ok(keep.iter().filter_map(|&i| lin[i]).collect())
    }

    /// The nodes inside the round's contact problem. Once teeth carry the torque, the
    /// problem takes the loaded nodes and the unloaded ones within [`WAIT_GAP`]; a node
    /// farther off waits outside
    /// ([`SolveOptions::far_nodes_wait`](super::SolveOptions::far_nodes_wait)), and
    /// mostly stays open; if the new pose closes it, the exact check sees it, and it
    /// joins in the next round. (At the wedge 40 % of the nodes wait; the compliance
    /// and the complementarity solve grow with the square of the nodes inside.) From a
    /// reference without tooth forces (a cold start) every candidate is inside: the
    /// windup is free there, and some tooth must take the torque.
    fn inside(&self, at: &SolvePoint, r: &mut Rounds, lin: &[Linear]) -> Inside {
        let nt = r.nodes.len();
        let teeth = &r.forces[at.head..];
        let waiting = self.options.far_nodes_wait && teeth.iter().any(|&f| f > 0.0);
        let index: Vec<usize> = (0..nt)
            .filter(|&i| !waiting || r.forces[at.head + i] > 0.0 || lin[i].gap <= WAIT_GAP)
            .collect();
        r.stats.waited += nt - index.len();
        Inside {
            nodes: index.iter().map(|&i| r.nodes[i]).collect(),
            lin: index.iter().map(|&i| lin[i]).collect(),
            index,
        }
    }

    /// The round's contact problem but its compliance (docs/model.md §5, "Unknowns and
    /// the Galerkin system" and "The loaded drive: linearisation rounds"): the base
    /// problem's balls and bore hats, then the nodes inside with the linearised gaps
    /// g = g_ref + ∇g·(u − u_ref) + b (θ_rim − θ_rim,ref), u_ref the reference field
    /// itself (its forces acted along the old directions), the tooth layer's law
    /// k_m = c′ ∫N_m, and the free unknowns: the ring's (translation, tilt), then the
    /// windup, loaded by −M_c.
    fn linear_problem(
        &self,
        at: &SolvePoint,
        inside: &Inside,
        field: &Cached,
        rim: f64,
        torque: f64,
    ) -> Problem {
        let base = at.base();
        let n = at.head + inside.index.len();
        let ring = base.coupling.ncols();
        let mut coupling = Mat::<f64>::zeros(n, ring + 1);
        for i in 0..at.head {
            for k in 0..ring {
                coupling[(i, k)] = base.coupling[(i, k)];
            }
        }
        for (a, l) in inside.lin.iter().enumerate() {
            coupling[(at.head + a, ring)] = l.windup;
        }
        let mut gap0 = base.gap0.clone();
        let mut laws = base.laws.clone();
        for (l, node) in inside.lin.iter().zip(&inside.nodes) {
            let u = self.node_displacement(l.angle, node.hat, field);
            let du = l.grad[0] * u[0] + l.grad[1] * u[1] + l.grad[2] * u[2];
            gap0.push(l.gap - du - l.windup * rim);
            laws.push(Law::Linear {
                stiffness: self.layer * self.face_weights[node.hat],
            });
        }
        // Hat gaps already include the teeth through c; the reference forces of the
        // teeth enter the hat rows through c as well.
        Problem {
            gap0,
            compliance: Mat::zeros(0, 0),
            coupling,
            load: {
                let mut load = vec![0.0; ring];
                load.push(-torque);
                load
            },
            laws,
        }
    }

    /// The compliance of the contact nodes (written over the last round's storage),
    /// with the nodes' half-turn partners: for a model of the even harmonics with
    /// paired nodes the half turn's reduced one directly, else the full matrix
    /// (docs/model.md §4, and §5 on the half-turn symmetry).
    fn assemble(
        &self,
        at: &SolvePoint,
        r: &mut Rounds,
        mut problem: Problem,
        inside: &Inside,
    ) -> (Solved, Option<Vec<usize>>) {
        let (nodes_in, lin_in) = (&inside.nodes, &inside.lin);
        let partners = self.problem_partners(nodes_in);
        let reduced = match partners.as_deref() {
            Some(p) if self.parity() == Parity::Even && self.paired_linearisations(p, lin_in) => {
                let canonical: Vec<usize> = (0..nodes_in.len())
                    .filter(|&a| at.head + a < p[at.head + a])
                    .collect();
                let canonical_base = at
                    .base
                    .canonical
                    .get_or_init(|| self.canonical_base(&at.base().compliance));
                let c = self.reduced_compliance(
                    canonical_base,
                    &canonical.iter().map(|&a| nodes_in[a]).collect::<Vec<_>>(),
                    &canonical.iter().map(|&a| lin_in[a]).collect::<Vec<_>>(),
                    &at.hat_trig,
                    r.assembled.take(),
                    &mut r.pad,
                );
                HalfTurn::with_reduced_compliance(&problem, p, c)
            }
            _ => None,
        };
        let solved = match reduced {
            Some(h) => Solved::Half(h),
            None => {
                problem.compliance = self.contact_compliance(
                    &at.base().compliance,
                    nodes_in,
                    lin_in,
                    &at.hat_trig,
                    r.assembled.take(),
                    &mut r.pad,
                );
                Solved::Full(problem)
            }
        };
        (solved, partners)
    }

    /// The round's complementarity solve (docs/model.md §5, "Unilateral conditions and
    /// the two solvers"), from the last round's solution cut to the nodes inside: a
    /// reduced problem on its half, a full one on its half where the half turn maps it
    /// onto itself ([`GeneratorModel::solve_problem`]). Counts the halved rounds and the
    /// contact-set iterations; `None` where a full problem cannot be halved.
    fn solve_contact(
        &self,
        at: &SolvePoint,
        r: &mut Rounds,
        solved: &Solved,
        partners: Option<&[usize]>,
        inside: &Inside,
    ) -> Result<Option<Solution>> {
        let g = &self.generator;
        let nt = r.nodes.len();
        let warm = r
            .previous
            .as_ref()
            .filter(|p| p.forces.len() == at.head + nt)
            .map(|p| pick_solution(p, at.head, &inside.index));
        let (sol, halved) = match solved {
            Solved::Half(h) => (h.solve_from(&g.options, warm.as_ref())?, true),
            Solved::Full(problem) => {
                let Some(s) = g.solve_problem(problem, partners, warm.as_ref())? else {
                    return Ok(None);
                };
                s
            }
        };
        r.stats.halved_rounds += usize::from(halved);
        r.stats.contact_set_iterations += sol.iterations;
        Ok(Some(sol))
    }

    /// The exact check of a round's solution (docs/model.md §5, "The loaded drive:
    /// linearisation rounds"): the solved forces and windup become the reference, the
    /// field is evaluated in the new pose, and the exact gaps are compared with the
    /// linear ones (the node screen sparing far, unloaded nodes, whose linear gaps it
    /// keeps for the next linearisation); flanks that the new pose brings into overlap
    /// join unloaded. The state has converged when the loaded nodes' gaps agree to
    /// [`LINEAR_TOL`], no flank joined, and the round moved no loaded node's direction
    /// by more than `numerics.direction_tolerance`.
    fn check<'m>(
        &'m self,
        at: &SolvePoint,
        r: &mut Rounds<'m>,
        sol: &Solution,
        sol_all: &Solution,
        lin: &[Linear],
    ) -> Result<Checked<'m>> {
        let ring = at.base().coupling.ncols();
        r.forces.clone_from(&sol_all.forces);
        r.theta = sol.free[ring];
        r.lin_prev = lin.iter().map(|l| Some(*l)).collect();
        let (field, rim) = self.field(
            (&r.forces[at.nb..at.head], at.hat_offset),
            &r.lin_prev,
            &r.forces[at.head..],
            &r.nodes,
            r.theta,
        )?;
        let field = Cached::new(field).warm(&self.face_stations);
        let setup = self.setup(at.psi, rim);
        r.screen.follow(&field, &setup);
        let ExactCheck {
            error,
            skipped,
            screened,
        } = self.check_exact(
            &setup,
            &field,
            &r.nodes,
            (&r.forces[at.head..], &sol_all.gaps[at.head..]),
            &mut r.node_screen,
        );
        r.stats.screened_checks += screened;
        let fresh = self.flanks_below(&setup, &field, &r.nodes, 0.0, &mut r.screen);
        let joined = fresh.len();
        let settled = error < LINEAR_TOL && joined == 0;
        // The directions must be the gradients of the state they act in, or the
        // forces do not derive from the strain energy: the solve ends only when
        // the last round moved no loaded node's direction by more than the
        // tolerance (with a stale direction at one node, 91 % off, a state of
        // paper-1 at X_b = 4.34 had M_d 4 % low, and its neighbours, solved from it,
        // a different state).
        let converged = settled && r.turned < self.drive.numerics.direction_tolerance;
        r.join(fresh);
        r.predicted = skipped;
        r.stats.linearisation_error = error;
        Ok(Checked {
            field,
            rim,
            setup,
            joined,
            converged,
        })
    }

    /// The converged state: the loads, the windups, the node angles, the cam torque
    /// M_d0 = −A Σ_j P_j f′(θ_j) + M_tr with the traction share M_tr = −Y R_i/(R_i + R_o)
    /// (docs/model.md §5, "Driving torque") and the strain energy; the solve's counters;
    /// and the warm start for a solve from it. Gives the compliance's storage back to
    /// the model.
    #[allow(clippy::too_many_arguments)]
    fn finish(
        &self,
        at: &SolvePoint,
        r: Rounds,
        sol: &Solution,
        sol_all: Solution,
        lin: Vec<Linear>,
        solved: Solved,
        checked: &Checked,
    ) -> LoadedState {
        let g = &self.generator;
        let (ri, ro) = self.races;
        let (nb, head) = (at.nb, at.head);
        let forces = &r.forces;
        let ball_angles = g.ball_angles(at.cage);
        let ball_loads = forces[..nb].to_vec();
        let normal = -self.cam_amplitude
            * ball_angles
                .iter()
                .zip(&ball_loads)
                .map(|(t, p)| p * g.cam.derivative(*t))
                .sum::<f64>();
        let slope = g.cage_slope(
            self.cam_amplitude,
            at.cage,
            at.hat_offset,
            (&ball_loads, &forces[nb..head]),
            [sol.free[0], sol.free[1]],
        );
        let traction_torque = -slope * ri / (ri + ro);
        let node_angles = r
            .nodes
            .iter()
            .map(|nd| checked.setup.tooth_angles(nd.tooth).1)
            .collect();
        let energy = solved.strain_energy(&sol.forces);
        self.matrices.put(solved.into_compliance());
        LoadedState {
            energy,
            psi: at.psi,
            torque: at.torque,
            cage_angle: at.cage,
            ball_angles,
            ball_loads,
            hat_angles: g.node_angles_from(at.hat_offset),
            hat_forces: forces[nb..head].to_vec(),
            node_forces: forces[head..].to_vec(),
            nodes: r.nodes,
            node_angles,
            windup: r.theta,
            rim_windup: checked.rim,
            driving_torque: normal + traction_torque,
            traction_torque,
            ring_translation: [sol.free[0], sol.free[1]],
            stats: SolveStats {
                last_contact: ContactStats::of(sol),
                ..r.stats
            },
            warm: WarmStart {
                solution: sol_all,
                linear: lin,
                flank_screen: Some(std::sync::Arc::new(r.screen)),
            },
        }
    }
}

/// The angles and the load of a solve and what follows from them alone.
struct SolvePoint<'m> {
    psi: f64,
    cage: f64,
    torque: f64,
    /// Angle of bore hat 0 from the major axis, rad ([`LoadedModel::hat_offset`]).
    hat_offset: f64,
    /// The base problem of the balls and bore hats.
    base: std::sync::Arc<reuse::Base>,
    /// [`hat_trig`] of the hats at `hat_offset`.
    hat_trig: Cow<'m, [Vec<(f64, f64)>]>,
    /// Balls.
    nb: usize,
    /// Entries before the tooth nodes: balls and bore-hat nodes.
    head: usize,
}

impl SolvePoint<'_> {
    /// The base problem.
    fn base(&self) -> &Problem {
        &self.base.problem
    }
}

/// What the rounds of a solve carry from one to the next.
struct Rounds<'m> {
    /// Reference forces: balls, bore hats, then the tooth nodes, N.
    forces: Vec<f64>,
    /// The tooth nodes.
    nodes: Vec<ToothNode>,
    /// The reference windup θ, rad.
    theta: f64,
    /// The complementarity warm start, for all nodes.
    previous: Option<Solution>,
    /// Each node's last linearisation (`None` for a node that joined since).
    lin_prev: Vec<Option<Linear>>,
    /// Per node, the linear gap that stands in for the exact one where the last
    /// check skipped it (the next reference being the state it checked).
    predicted: Vec<Option<f64>>,
    /// The field checked after a solve, when the next round starts from that state.
    carried: Option<(Cached<'m>, f64)>,
    /// A compliance matrix whose storage the next assembly writes over.
    assembled: Option<Mat<f64>>,
    /// The compliance assembly's scratch.
    pad: CompliancePad,
    /// The flank screen.
    screen: FlankScreen,
    /// The node screen of the exact checks.
    node_screen: NodeScreen,
    /// The counters; `linearisation_error` the last check's gap error.
    stats: SolveStats,
    /// The last linearisation's largest change of a loaded node's direction.
    turned: f64,
}

impl Rounds<'_> {
    /// Nodes that join unloaded, without a linearisation yet.
    fn join(&mut self, fresh: Vec<ToothNode>) {
        for node in fresh {
            self.nodes.push(node);
            self.forces.push(0.0);
            self.lin_prev.push(None);
        }
    }
}

/// The tooth nodes inside a round's contact problem ([`LoadedModel::inside`]).
struct Inside {
    /// Their indices among the round's nodes.
    index: Vec<usize>,
    /// The nodes.
    nodes: Vec<ToothNode>,
    /// Their linearisations.
    lin: Vec<Linear>,
}

/// What the exact check of a round leaves ([`LoadedModel::check`]).
struct Checked<'m> {
    /// The field in the checked pose.
    field: Cached<'m>,
    /// The rim windup there, rad.
    rim: f64,
    /// The mesh in the checked pose.
    setup: MeshSetup<'m>,
    /// Flanks that joined.
    joined: usize,
    /// Whether the state has converged.
    converged: bool,
}

/// The solution `sol` of a round's problem for all `lin.len()` tooth nodes: those
/// outside (not in `inside`) carry nothing and keep their reference gap (the linear one
/// of a node inside).
fn spread(sol: &Solution, head: usize, lin: &[Linear], inside: &[usize]) -> Solution {
    let nt = lin.len();
    let mut all = sol.clone();
    all.forces.truncate(head);
    all.gaps.truncate(head);
    all.forces.resize(head + nt, 0.0);
    all.gaps.extend(lin.iter().map(|l| l.gap));
    for (j, &i) in inside.iter().enumerate() {
        all.forces[head + i] = sol.forces[head + j];
        all.gaps[head + i] = sol.gaps[head + j];
    }
    all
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
