//! [`Model`]: the load-independent model of a [`Drive`], and the questions a user asks
//! of it — one force analysis, the efficiencies at a torque.

use crate::analysis::loaded::LoadedModel;
use crate::api::analysis::{Analysis, Branches};
use crate::api::drive::Drive;
use crate::efficiency::{self, mesh, rolling::Rolling, Efficiency, Sampling};
use crate::error::{Error, Result};
use crate::mesh::DisplacementField;

/// Everything of a drive that does not depend on the load or the generator angle:
/// the gear geometry, the sized cam, the flexspline's responses, the bearing. Build it
/// once and ask it for as many torques and angles as needed.
///
/// ```
/// use strainwave::{Drive, Model};
///
/// let drive = Drive::preset("paper-1")?
///     .with("gears.shift_circular", 4.306)?
///     .with("numerics.generator_positions", 2)?;
/// let model = Model::new(&drive)?;
/// let a = model.analyze(800.0, 0.0)?;
/// assert!(a.balls.iter().any(|b| b.load_n > 0.0));
/// assert!((a.tooth_torque_nm + 800.0).abs() < 1.0); // the torque balance
/// # Ok::<(), strainwave::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct Model {
    drive: Drive,
    loaded: LoadedModel,
}

/// Switches of [`Model::efficiency_with`]; `Options::default()` is what
/// [`Model::efficiency`] does.
#[derive(Clone, Copy, Default)]
pub struct Options<'a> {
    /// Called once for each state solved, with the number of states in all (two per
    /// generator position: its state and its friction state), from several threads in
    /// the order they finish.
    pub progress: Option<&'a (dyn Fn(usize) + Sync)>,
    /// A solved state to start the first position from (an analysis at a neighbouring
    /// torque); without one the first position starts from the generator alone.
    pub warm_start: Option<&'a Analysis>,
    /// Generator positions of the period mean (default `numerics.generator_positions`).
    pub generator_positions: Option<usize>,
    /// Warm steps by which each position is approached from either side (default
    /// `numerics.branch_steps`; 0 keeps the warm chain).
    pub branch_steps: Option<usize>,
}

impl std::fmt::Debug for Options<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Options")
            .field("progress", &self.progress.is_some())
            .field("warm_start", &self.warm_start.is_some())
            .field("generator_positions", &self.generator_positions)
            .field("branch_steps", &self.branch_steps)
            .finish()
    }
}

/// The data of the loss formulas that a report names beside the efficiencies
/// (docs/model.md §6).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LossData {
    /// Ball spin rate over the generator's, ω_ball/ω_h.
    pub ball_speed_ratio: f64,
    /// Reduced radii ρ of the inner and outer contacts (eq. 2), m.
    pub reduced_radius_m: (f64, f64),
    /// The rolling-resistance coefficient k (eq. 2), m³.
    pub rolling_resistance_m3: f64,
    /// Mean profile angle of the mesh, rad.
    pub profile_angle_rad: f64,
}

/// The radial displacement of the flexspline's mid-surface in a solved state
/// ([`Model::deflection`]).
pub struct Deflection<'a> {
    field: crate::analysis::loaded::LoadedField<'a>,
}

impl Deflection<'_> {
    /// w(φ, z): the radial displacement at angle φ from the major axis (rad) and z from
    /// the front face (m), m.
    pub fn radial_m(&self, phi_rad: f64, z_m: f64) -> f64 {
        self.field.at(phi_rad, z_m).w
    }
}

impl Model {
    /// Builds the model of a validated drive: the geometry, the cam sized on the
    /// unloaded drive, the flexspline's and the bearing's responses (docs/model.md §3–4).
    pub fn new(drive: &Drive) -> Result<Model> {
        Ok(Model {
            drive: drive.clone(),
            loaded: LoadedModel::new(drive.spec())?,
        })
    }

    /// The drive this model was built from.
    pub fn drive(&self) -> &Drive {
        &self.drive
    }

    /// The loaded drive at generator angle `angle_deg` under output torque `torque_nm`,
    /// solved from the generator alone (docs/model.md §5).
    pub fn analyze(&self, torque_nm: f64, angle_deg: f64) -> Result<Analysis> {
        self.solve(torque_nm, angle_deg, None)
    }

    /// [`Model::analyze`] warm from a neighbouring analysis (another torque or angle):
    /// faster, and on the same branch of a bistable contact.
    pub fn analyze_from(
        &self,
        torque_nm: f64,
        angle_deg: f64,
        start: &Analysis,
    ) -> Result<Analysis> {
        self.solve(torque_nm, angle_deg, Some(start))
    }

    fn solve(&self, torque_nm: f64, angle_deg: f64, start: Option<&Analysis>) -> Result<Analysis> {
        if !angle_deg.is_finite() {
            return Err(Error::invalid(
                "angle_deg",
                angle_deg,
                "must be a finite angle",
            ));
        }
        let st = self.loaded.solve(
            angle_deg.to_radians(),
            torque_nm,
            start.and_then(Analysis::state),
        )?;
        Ok(Analysis::new(&self.loaded, st))
    }

    /// The drive at `angle_deg` solved twice: from the generator alone, and warm from
    /// the state `step_deg` back. Where they differ the contact is bistable there; the
    /// lower total potential is the stable state (docs/loaded.md).
    pub fn branches(&self, torque_nm: f64, angle_deg: f64, step_deg: f64) -> Result<Branches> {
        if !(angle_deg.is_finite() && step_deg.is_finite()) {
            return Err(Error::invalid(
                "angle_deg",
                angle_deg,
                "must be a finite angle",
            ));
        }
        let b = self
            .loaded
            .branches(angle_deg.to_radians(), torque_nm, step_deg.to_radians())?;
        let bistable = b.differ();
        let warm_is_lower = std::ptr::eq(b.lower(), &b.warm);
        Ok(Branches {
            step_rad: b.step,
            cold: Analysis::new(&self.loaded, b.cold),
            warm: Analysis::new(&self.loaded, b.warm),
            bistable,
            warm_is_lower,
        })
    }

    /// η_H (eqs. 1–6), η_mesh (eqs. 7–9) and η at output torque `torque_nm`, averaged
    /// over the generator angle (docs/model.md §6).
    ///
    /// ```no_run
    /// use strainwave::{Drive, Model};
    ///
    /// let model = Model::new(&Drive::preset("paper-1")?.with("gears.shift_circular", 4.306)?)?;
    /// let e = model.efficiency(800.0)?;
    /// println!("η_H = {:.3}, η_mesh = {:.3}, η = {:.3}", e.eta_generator, e.eta_mesh, e.eta_total());
    /// # Ok::<(), strainwave::Error>(())
    /// ```
    pub fn efficiency(&self, torque_nm: f64) -> Result<Efficiency> {
        self.efficiency_with(torque_nm, &Options::default())
    }

    /// [`Model::efficiency`] with progress, a warm start or another sampling of the
    /// generator angle.
    pub fn efficiency_with(&self, torque_nm: f64, options: &Options) -> Result<Efficiency> {
        let own = Sampling::of(self.drive.spec());
        let sampling = Sampling {
            positions: options.generator_positions.unwrap_or(own.positions).max(2),
            branch_steps: options.branch_steps.unwrap_or(own.branch_steps),
        };
        let start = options.warm_start.and_then(Analysis::state);
        let progress = |total: usize| {
            if let Some(p) = options.progress {
                p(total)
            }
        };
        let (e, _) =
            efficiency::evaluate_sampled(&self.loaded, torque_nm, start, sampling, progress)?;
        Ok(e)
    }

    /// The efficiencies at each of `torques_nm`, each curve point warm from the one
    /// before (the way a sweep runs a load curve).
    pub fn efficiency_curve(
        &self,
        torques_nm: &[f64],
        options: &Options,
    ) -> Result<Vec<Efficiency>> {
        let own = Sampling::of(self.drive.spec());
        let sampling = Sampling {
            positions: options.generator_positions.unwrap_or(own.positions).max(2),
            branch_steps: options.branch_steps.unwrap_or(own.branch_steps),
        };
        let progress = |total: usize| {
            if let Some(p) = options.progress {
                p(total)
            }
        };
        let mut start = options.warm_start.and_then(Analysis::state).cloned();
        let mut out = Vec::with_capacity(torques_nm.len());
        for &t in torques_nm {
            let (e, first) =
                efficiency::evaluate_sampled(&self.loaded, t, start.as_ref(), sampling, progress)?;
            start = Some(first);
            out.push(e);
        }
        Ok(out)
    }

    /// The radial displacement field of an analysis' solved state; an analysis that was
    /// read back from JSON has none ([`Error::Invalid`] on `analysis`).
    pub fn deflection<'a>(&'a self, analysis: &Analysis) -> Result<Deflection<'a>> {
        let st = analysis.state().ok_or_else(|| {
            Error::invalid(
                "analysis",
                "deserialised",
                "holds no solved state; solve it with Model::analyze",
            )
        })?;
        Ok(Deflection {
            field: self.loaded.deformation(st)?,
        })
    }

    /// The loss formulas' data of this drive.
    pub fn loss_data(&self) -> LossData {
        let roll = Rolling::new(self.drive.spec(), self.loaded.generator.outer_race_radius);
        LossData {
            ball_speed_ratio: roll.ball_speed_ratio,
            reduced_radius_m: roll.rho,
            rolling_resistance_m3: roll.k,
            profile_angle_rad: mesh::profile_angle(&self.loaded),
        }
    }

    /// Radius of the flexspline's mid-surface, m.
    pub fn mid_radius_m(&self) -> f64 {
        self.loaded.geometry.mid_radius
    }

    /// Axial position of the ball plane from the front face, m.
    pub fn ball_plane_m(&self) -> f64 {
        self.loaded.generator.flexspline.ball_plane
    }

    /// Angular pitch of the flexspline's teeth, rad.
    pub fn tooth_pitch_rad(&self) -> f64 {
        self.loaded.geometry.flexspline.angular_pitch()
    }

    /// The face-hat nodes along the face width, from the front face, m.
    pub fn face_nodes_m(&self) -> &[f64] {
        &self.loaded.face_nodes
    }

    /// `even` when the drive is modelled on its even harmonics (its counts allow the
    /// half turn), `all` otherwise.
    pub fn harmonics_resolved(&self) -> &'static str {
        self.loaded.parity().name()
    }
}
