//! The drive description: every input of MODEL.md section 2, as plain serde structs
//! with unit-suffixed keys (mm, N·m, degrees, MPa at this edge; SI inside the model).
//!
//! A drive is read from TOML ([`DriveSpec::from_toml_str`]), optionally changed by dotted
//! overrides ([`overrides`]), and checked ([`DriveSpec::validate`]). Every key has a
//! documented default ([`schema::KEYS`]); [`LoadedDrive::defaults_used`] names the keys
//! that the input did not give.

pub mod overrides;
pub mod schema;
pub mod spans;
mod validate;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// A complete drive description.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct DriveSpec {
    /// Tooth data of both gears.
    pub gears: Gears,
    /// The flexspline (FS) shell.
    pub flexspline: Flexspline,
    /// The flexible ball bearing of the wave generator.
    pub bearing: Bearing,
    /// The cam of the wave generator.
    pub cam: Cam,
    /// Tooth mesh data.
    pub mesh: Mesh,
    /// Which member is fixed.
    pub kinematics: Kinematics,
    /// The load.
    pub load: Load,
    /// Resolution of the numerics.
    pub numerics: Numerics,
}

/// Gear data (MODEL.md §2 "Gears").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Gears {
    /// Module m, mm.
    pub module_mm: f64,
    /// Teeth of the flexspline, Z_g.
    pub teeth_flexspline: i64,
    /// Teeth of the circular spline, Z_b = Z_g + 2.
    pub teeth_circular: i64,
    /// Pressure angle of the basic rack α, degrees.
    pub pressure_angle_deg: f64,
    /// Profile shift coefficient of the flexspline, X_g.
    pub shift_flexspline: f64,
    /// Profile shift coefficient of the circular spline, X_b.
    pub shift_circular: f64,
    /// Addendum coefficient of the basic rack, h_a*.
    pub addendum_coefficient: f64,
    /// Bottom clearance coefficient of the basic rack, c*.
    pub clearance_coefficient: f64,
    /// Root fillet radius coefficient of the basic rack, ρ_f*.
    pub root_fillet_coefficient: f64,
    /// Smallest tip land accepted, as a fraction of the module.
    pub min_tip_land_coefficient: f64,
    /// Tip diameter of the flexspline, mm; absent: d + 2m(h_a* + X_g).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tip_diameter_flexspline_mm: Option<f64>,
    /// Tip diameter of the circular spline, mm; absent: d − 2m(h_a* − X_b).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tip_diameter_circular_mm: Option<f64>,
}

impl Default for Gears {
    fn default() -> Self {
        Gears {
            module_mm: 0.8,
            teeth_flexspline: 196,
            teeth_circular: 198,
            pressure_angle_deg: 20.0,
            shift_flexspline: 4.07,
            shift_circular: 3.95,
            addendum_coefficient: 1.0,
            clearance_coefficient: 0.25,
            root_fillet_coefficient: 0.38,
            min_tip_land_coefficient: 0.1,
            tip_diameter_flexspline_mm: None,
            tip_diameter_circular_mm: None,
        }
    }
}

/// Whether the flexspline is a cup (closed by a diaphragm) or a pipe.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum FlexsplineKind {
    /// A cup: the diaphragm end keeps the section round.
    #[default]
    Cup,
    /// A pipe: both ends open (ring-like).
    Pipe,
}

/// How the flexspline deforms.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum FlexsplineModel {
    /// Semi-momentless (Vlasov) cylindrical shell (the former default, kept for
    /// comparison; `shell` is its old name).
    #[serde(alias = "shell")]
    SemiMomentless,
    /// General thin shell of revolution (Sanders–Koiter, Fourier harmonics, elements
    /// along the meridian; [`crate::flexspline::revolution`]): the default, the one
    /// CalculiX supports (within 8 % where the semi-momentless shell is 1.4–8× off,
    /// docs/validation-shell.md and docs/elasticity.md).
    #[default]
    Revolution,
    /// Plane ring: no variation along the axis.
    Ring,
}

impl FlexsplineModel {
    /// The name in a drive file.
    pub fn name(self) -> &'static str {
        match self {
            FlexsplineModel::SemiMomentless => "semi-momentless",
            FlexsplineModel::Revolution => "revolution",
            FlexsplineModel::Ring => "ring",
        }
    }
}

/// How a cup's diaphragm end is held.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Diaphragm {
    /// The end section stays round (u_r = v = 0) and may move axially and turn; the
    /// harmonics n = 0, 1 are clamped there.
    #[default]
    RoundSection,
    /// An annular plate from the wall to a rigid hub, clamped at the hub (only for
    /// `flexspline.model = "revolution"`).
    Plate,
}

impl Diaphragm {
    /// The name in a drive file.
    pub fn name(self) -> &'static str {
        match self {
            Diaphragm::RoundSection => "round-section",
            Diaphragm::Plate => "plate",
        }
    }
}

/// How the teeth stiffen the rim.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum TeethRule {
    /// The teeth add E h_t s_m/p_m to the rim's axial membrane stiffness (default).
    #[default]
    AxialMembrane,
    /// A bare rim of thickness h_0 (to compare with a plain-shell FE model).
    None,
}

/// The flexspline (MODEL.md §2 "Flexspline"). The axial coordinate z runs from the
/// open end (z = 0) towards the diaphragm.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Flexspline {
    /// Rim thickness under the teeth h_0, mm.
    pub rim_thickness_mm: f64,
    /// Face width of the teeth b, mm.
    pub face_width_mm: f64,
    /// `cup` or `pipe`.
    pub kind: FlexsplineKind,
    /// `semi-momentless`, `revolution` or `ring`.
    pub model: FlexsplineModel,
    /// How a cup's diaphragm end is held.
    pub diaphragm: Diaphragm,
    /// Thickness of a `plate` diaphragm, mm.
    pub diaphragm_thickness_mm: f64,
    /// Diameter of the rigid hub that clamps a `plate` diaphragm, mm.
    pub hub_diameter_mm: f64,
    /// How the teeth stiffen the rim.
    pub teeth_rule: TeethRule,
    /// Thickness of the smooth wall between rim and diaphragm h_1, mm.
    pub wall_thickness_mm: f64,
    /// Length from the open end to the diaphragm, mm.
    pub length_mm: f64,
    /// Axial position of the ball row centre, measured from the open end, mm.
    pub bearing_position_mm: f64,
    /// Young's modulus, MPa.
    pub young_modulus_mpa: f64,
    /// Poisson's ratio.
    pub poisson_ratio: f64,
}

impl Default for Flexspline {
    fn default() -> Self {
        Flexspline {
            rim_thickness_mm: 3.16,
            face_width_mm: 30.0,
            kind: FlexsplineKind::Cup,
            model: FlexsplineModel::default(),
            diaphragm: Diaphragm::RoundSection,
            diaphragm_thickness_mm: 3.0,
            hub_diameter_mm: 50.0,
            teeth_rule: TeethRule::AxialMembrane,
            wall_thickness_mm: 1.6,
            length_mm: 56.6,
            bearing_position_mm: 15.0,
            young_modulus_mpa: 2.1e5,
            poisson_ratio: 0.3,
        }
    }
}

/// The flexible bearing (MODEL.md §2 "Flexible bearing").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Bearing {
    /// Bore diameter d (on the cam), mm.
    pub bore_diameter_mm: f64,
    /// Outer diameter D, mm; absent: the flexspline bore d_f − 2h_0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub outer_diameter_mm: Option<f64>,
    /// Width B, mm.
    pub width_mm: f64,
    /// Ball diameter D_w, mm.
    pub ball_diameter_mm: f64,
    /// Number of balls n.
    pub ball_count: i64,
    /// Inner groove radius over ball diameter.
    pub groove_ratio_inner: f64,
    /// Outer groove radius over ball diameter.
    pub groove_ratio_outer: f64,
    /// Inner ring thickness under the groove, mm.
    pub inner_ring_thickness_mm: f64,
    /// Outer ring thickness under the groove, mm.
    pub outer_ring_thickness_mm: f64,
    /// Radial clearance, mm.
    pub radial_clearance_mm: f64,
    /// Young's modulus of rings and balls, MPa.
    pub young_modulus_mpa: f64,
    /// Poisson's ratio of rings and balls.
    pub poisson_ratio: f64,
    /// Rolling resistance coefficient k of the paper's eq. (1), m³.
    pub rolling_resistance_k: f64,
    /// Reduced radius ρ of eq. (2): `signed` (concave groove, the default) or `printed`.
    pub reduced_radius: ReducedRadius,
}

/// Which reduced radius of the ball in its groove enters eq. (1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum ReducedRadius {
    /// ρ = r_ж r_ш/(r_ж − r_ш): signed curvatures, the groove concave (default).
    #[default]
    Signed,
    /// ρ = r_ж r_ш/(r_ж + r_ш), as printed in the paper's eq. (2).
    Printed,
}

impl ReducedRadius {
    /// The name in a drive file.
    pub fn name(self) -> &'static str {
        match self {
            ReducedRadius::Signed => "signed",
            ReducedRadius::Printed => "printed",
        }
    }
}

impl Default for Bearing {
    fn default() -> Self {
        Bearing {
            bore_diameter_mm: 115.0,
            outer_diameter_mm: None,
            width_mm: 24.0,
            ball_diameter_mm: 11.112,
            ball_count: 24,
            groove_ratio_inner: 0.515,
            groove_ratio_outer: 0.525,
            inner_ring_thickness_mm: 3.5,
            outer_ring_thickness_mm: 3.0,
            radial_clearance_mm: 0.0,
            young_modulus_mpa: 2.08e5,
            poisson_ratio: 0.3,
            rolling_resistance_k: 8.3e-10,
            reduced_radius: ReducedRadius::Signed,
        }
    }
}

/// The cam shape (MODEL.md §2 "Cam").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum CamShape {
    /// Thin inextensible ring deformed by four equal radial forces at ±β (paper's first form).
    #[default]
    FourForce,
    /// w = w_0 cos 2φ (paper's second form).
    Cos2,
    /// An ellipse with semi-axes r + w_0 and r − w_0.
    Ellipse,
    /// A Fourier series, `cam.fourier`.
    Fourier,
    /// A table of points, `cam.table`.
    Table,
}

/// One Fourier term of a `fourier` cam shape: `cos·cos(nφ) + sin·sin(nφ)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FourierTerm {
    /// Harmonic number n (≥ 2: n = 0 and 1 are not deformations of an inextensible ring).
    pub n: i64,
    /// Cosine coefficient (any scale: the shape is scaled to w_0).
    #[serde(default)]
    pub cos: f64,
    /// Sine coefficient.
    #[serde(default)]
    pub sin: f64,
}

/// One point of a `table` cam shape.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TablePoint {
    /// Angle from the major axis, degrees.
    pub angle_deg: f64,
    /// Radial deviation (any scale: the shape is scaled to w_0).
    pub radial: f64,
}

/// The cam of the wave generator.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Cam {
    /// `four-force`, `cos2`, `ellipse`, `fourier` or `table`.
    pub shape: CamShape,
    /// Half angle β between a force and the major axis for `four-force`, degrees.
    pub beta_deg: f64,
    /// w_0/m: largest radial deformation of the flexspline under the balls over the module.
    pub deformation_ratio: f64,
    /// Terms of a `fourier` shape.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub fourier: Vec<FourierTerm>,
    /// Points of a `table` shape (one period 0–360°, or 0–180° repeated twice).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub table: Vec<TablePoint>,
}

impl Default for Cam {
    fn default() -> Self {
        Cam {
            shape: CamShape::FourForce,
            beta_deg: 30.0,
            deformation_ratio: 0.9,
            fourier: Vec::new(),
            table: Vec::new(),
        }
    }
}

/// The tooth mesh.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Mesh {
    /// Sliding friction coefficient f_tr of the paper's eq. (7).
    pub friction_coefficient: f64,
    /// Tooth-pair stiffness per unit face width c′, N/(mm·µm).
    pub tooth_pair_stiffness_n_per_mm_um: f64,
}

impl Default for Mesh {
    fn default() -> Self {
        Mesh {
            friction_coefficient: 0.07,
            tooth_pair_stiffness_n_per_mm_um: 14.0,
        }
    }
}

/// Which member is fixed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum FixedMember {
    /// Circular spline fixed, flexspline is the output: U = −Z_g/(Z_b − Z_g).
    #[default]
    Circular,
    /// Flexspline fixed, circular spline is the output: U = Z_b/(Z_b − Z_g).
    Flexspline,
}

/// Kinematic arrangement.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct Kinematics {
    /// `circular` (default) or `flexspline`.
    pub fixed: FixedMember,
}

/// The load.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Load {
    /// Resistance moment on the output M_c, N·m.
    pub output_torque_nm: f64,
}

impl Default for Load {
    fn default() -> Self {
        Load {
            output_torque_nm: 800.0,
        }
    }
}

/// Contact solver.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Solver {
    /// Primal–dual active set (default).
    #[default]
    ActiveSet,
    /// The paper's restoring-forces method.
    RestoringForces,
}

/// Resolution of the numerics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Numerics {
    /// Fourier harmonics used for the cam shape and the flexspline displacements.
    pub harmonics: i64,
    /// Sample points along each flank for the gap function.
    pub flank_samples: i64,
    /// Axial stations over the face width for the gap function.
    pub axial_stations: i64,
    /// Hermite elements along each axial segment of the shell.
    pub axial_elements: i64,
    /// Highest harmonic solved as a shell along the axis; above it the bore load is
    /// felt locally (ring response per unit width).
    pub shell_harmonics: i64,
    /// Courant (hat) functions of the outer-ring/bore pressure around the circumference.
    pub bore_hats: i64,
    /// Rows of bore hats across the bearing width (1: the pressure is uniform across
    /// it).
    pub bore_width_hats: i64,
    /// Courant (hat) functions of each tooth's line load along the face width.
    pub face_hats: i64,
    /// Generator positions over one period of the ball pattern for the averages of the
    /// driving torque and the efficiencies.
    pub generator_positions: i64,
    /// Warm steps over half a tooth period by which each generator position is
    /// approached from either side; the period means take the state of the lower total
    /// potential (0: each position warm from the previous one, no choice of branch).
    pub branch_steps: i64,
    /// Contact solver: `active-set` or `restoring-forces`.
    pub solver: Solver,
    /// Relative tolerance of the contact solver.
    pub tolerance: f64,
    /// Largest relative change of a loaded tooth node's force direction from one round
    /// of the loaded solve to the next at which the solve counts as converged.
    pub direction_tolerance: f64,
}

impl Default for Numerics {
    fn default() -> Self {
        Numerics {
            harmonics: 128,
            flank_samples: 24,
            axial_stations: 5,
            axial_elements: 16,
            shell_harmonics: 16,
            bore_hats: 96,
            bore_width_hats: 5,
            face_hats: 8,
            generator_positions: 12,
            branch_steps: 4,
            solver: Solver::ActiveSet,
            tolerance: 1e-10,
            direction_tolerance: 1e-3,
        }
    }
}

/// A drive as read from a source, with the keys the source did not give.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedDrive {
    /// The drive, validated.
    pub drive: DriveSpec,
    /// Dotted keys that took their documented default.
    pub defaults_used: Vec<String>,
}

impl DriveSpec {
    /// Reads a drive from TOML text. Unknown keys and wrong types are
    /// [`Error::Parse`] with the byte span of the offending item and its dotted key.
    pub fn from_toml_str(text: &str) -> Result<Self> {
        toml::from_str(text).map_err(|e| parse_error(text, &e))
    }

    /// Builds a drive from a TOML table (after overrides). A wrong type is an
    /// [`Error::Parse`] with the dotted key and no span (the table has no text).
    pub fn from_table(table: toml::Table) -> Result<Self> {
        // The table is written out and read back so that the parser's error carries a
        // span in that text, which names the key.
        let text = toml::to_string(&table).map_err(|e| Error::Parse {
            message: e.to_string(),
            span: None,
            key: None,
        })?;
        DriveSpec::from_toml_str(&text).map_err(|e| match e {
            Error::Parse { message, key, .. } => Error::Parse {
                message,
                span: None,
                key,
            },
            other => other,
        })
    }

    /// The drive as a TOML table (every key, defaults filled in).
    pub fn to_table(&self) -> toml::Table {
        match toml::Value::try_from(self) {
            Ok(toml::Value::Table(t)) => t,
            // A DriveSpec always serialises to a table: its fields are plain data.
            _ => toml::Table::new(),
        }
    }

    /// Module in metres.
    pub fn module_m(&self) -> f64 {
        self.gears.module_mm * 1e-3
    }

    /// w_0, the largest radial deformation under the balls, metres.
    pub fn w0_m(&self) -> f64 {
        self.cam.deformation_ratio * self.module_m()
    }
}

/// A parser error on `text` as an [`Error::Parse`], with the dotted key its span
/// falls on.
pub(crate) fn parse_error(text: &str, e: &toml::de::Error) -> Error {
    let span = e.span();
    Error::Parse {
        message: e.message().to_string(),
        key: span.as_ref().and_then(|s| spans::key_at(text, s.start)),
        span,
    }
}

/// Reads, overrides and validates a drive: the one entry point the commands use.
///
/// `text` is the TOML source; `assignments` are `dotted.key=value` overrides applied
/// in order. Returns the drive and the list of keys left at their defaults.
pub fn load(text: &str, assignments: &[String]) -> Result<LoadedDrive> {
    // Parse the source alone first, so that its own errors carry a span.
    DriveSpec::from_toml_str(text)?;
    let mut table: toml::Table = toml::from_str(text).map_err(|e| parse_error(text, &e))?;
    for a in assignments {
        overrides::apply(&mut table, a)?;
    }
    let defaults_used = schema::absent_keys(&table);
    let drive = DriveSpec::from_table(table)?;
    drive.validate()?;
    Ok(LoadedDrive {
        drive,
        defaults_used,
    })
}
