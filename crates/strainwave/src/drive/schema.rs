//! The documented keys of a drive file: dotted name, unit, meaning and default rule.
//! This table is the single source of the reference page (`docs/drive-file.md`), of
//! the comments in `strainwave preset NAME`, and of the "defaults used" list.

/// One documented key.
#[derive(Debug, Clone, Copy)]
pub struct KeyDoc {
    /// Dotted key, e.g. `gears.module_mm`.
    pub key: &'static str,
    /// Unit as written in the file ("" for dimensionless).
    pub unit: &'static str,
    /// What it means, and where its default comes from.
    pub doc: &'static str,
    /// True if the key may be absent with a value derived from other keys.
    pub derived: bool,
}

const fn k(key: &'static str, unit: &'static str, doc: &'static str) -> KeyDoc {
    KeyDoc {
        key,
        unit,
        doc,
        derived: false,
    }
}

const fn d(key: &'static str, unit: &'static str, doc: &'static str) -> KeyDoc {
    KeyDoc {
        key,
        unit,
        doc,
        derived: true,
    }
}

/// Every key of a drive file, in file order.
pub const KEYS: &[KeyDoc] = &[
    k("gears.module_mm", "mm", "module m"),
    k("gears.teeth_flexspline", "", "teeth of the flexspline Z_g"),
    k("gears.teeth_circular", "", "teeth of the circular spline Z_b; must be Z_g + 2 (two waves)"),
    k("gears.pressure_angle_deg", "deg", "pressure angle of the basic rack α"),
    k("gears.shift_flexspline", "", "profile shift coefficient of the flexspline X_g"),
    k("gears.shift_circular", "", "profile shift coefficient of the circular spline X_b"),
    k("gears.addendum_coefficient", "", "basic rack addendum h_a* (default 1)"),
    k("gears.clearance_coefficient", "", "basic rack bottom clearance c* (default 0.25)"),
    k("gears.root_fillet_coefficient", "", "basic rack root fillet radius ρ_f* (default 0.38, ISO 53 profile A); sets where the involute ends above the root"),
    k("gears.min_tip_land_coefficient", "", "smallest accepted tip land over m; thinner tips are refused as pointed (default 0.1)"),
    d("gears.tip_diameter_flexspline_mm", "mm", "flexspline tip diameter; absent: d + 2m(h_a* + X_g)"),
    d("gears.tip_diameter_circular_mm", "mm", "circular spline tip diameter; absent: d − 2m(h_a* − X_b)"),
    k("flexspline.rim_thickness_mm", "mm", "rim thickness under the teeth h_0; the bore is d_f − 2h_0"),
    k("flexspline.face_width_mm", "mm", "face width of the teeth b, starting at the open end"),
    k("flexspline.kind", "", "`cup` (diaphragm end stays round) or `pipe` (default cup)"),
    k("flexspline.model", "", "`revolution` (general thin shell of revolution, Sanders–Koiter, docs/elasticity.md; default: within 8 % of CalculiX where the semi-momentless shell is 2× off, docs/validation-shell.md), `semi-momentless` (Vlasov shell along the axis, the former default; `shell` is accepted) or `ring` (plane ring, no axial variation)"),
    k("flexspline.diaphragm", "", "a cup's end: `round-section` (the section stays round, free to move axially and turn; default) or `plate` (an annular plate clamped at a rigid hub; `revolution` only)"),
    k("flexspline.diaphragm_thickness_mm", "mm", "thickness of a `plate` diaphragm (default 3.0; not in the paper)"),
    k("flexspline.hub_diameter_mm", "mm", "diameter of the rigid hub that clamps a `plate` diaphragm (default 50; not in the paper)"),
    k("flexspline.teeth_rule", "", "how the teeth stiffen the rim: `axial-membrane` (they add E h_t s_m/p_m to its axial membrane stiffness; default) or `none` (a bare rim h_0)"),
    k("flexspline.wall_thickness_mm", "mm", "smooth wall thickness between rim and diaphragm h_1 (default 1.6)"),
    k("flexspline.length_mm", "mm", "length from the open end to the diaphragm (default 56.6: CALIBRATED, the least-squares fit to the paper's five interferences with the ball plane at mid face; docs/calibration.md)"),
    k("flexspline.bearing_position_mm", "mm", "axial position of the ball row centre from the open end (default 15, mid face)"),
    k("flexspline.young_modulus_mpa", "MPa", "Young's modulus of the flexspline (default 2.1e5, steel)"),
    k("flexspline.poisson_ratio", "", "Poisson's ratio of the flexspline (default 0.3)"),
    k("bearing.bore_diameter_mm", "mm", "bore of the flexible bearing d, on the cam (default 115, between GOST 23179 sizes 822 and 824)"),
    d("bearing.outer_diameter_mm", "mm", "outer diameter D; absent: the flexspline bore d_f − 2h_0"),
    k("bearing.width_mm", "mm", "bearing width B, at least the ball diameter (default 24)"),
    k("bearing.ball_diameter_mm", "mm", "ball diameter D_w (default 11.112)"),
    k("bearing.ball_count", "", "number of balls n (default 24)"),
    k("bearing.groove_ratio_inner", "", "inner groove radius over ball diameter (default 0.515)"),
    k("bearing.groove_ratio_outer", "", "outer groove radius over ball diameter (default 0.525)"),
    k("bearing.inner_ring_thickness_mm", "mm", "inner ring thickness under the groove, at least 0.05 D_w (default 3.5)"),
    k("bearing.outer_ring_thickness_mm", "mm", "outer ring thickness under the groove, at least 0.05 D_w (default 3.0)"),
    k("bearing.radial_clearance_mm", "mm", "radial clearance of the bearing (default 0)"),
    k("bearing.young_modulus_mpa", "MPa", "Young's modulus of rings and balls (default 2.08e5, bearing steel)"),
    k("bearing.poisson_ratio", "", "Poisson's ratio of rings and balls (default 0.3)"),
    k("bearing.rolling_resistance_k", "m^3", "rolling resistance coefficient k of eq. (1) (paper: 8.3e-10)"),
    k("bearing.reduced_radius", "", "reduced radius ρ of eq. (2): `signed` r_ж r_ш/(r_ж − r_ш), the groove concave (default), or `printed` r_ж r_ш/(r_ж + r_ш) as the paper prints it (see docs/efficiency.md)"),
    k("cam.shape", "", "`four-force`, `cos2`, `ellipse`, `fourier` or `table` (default four-force)"),
    k("cam.beta_deg", "deg", "angle β of the forces from the major axis for `four-force` (default 30)"),
    k("cam.deformation_ratio", "", "w_0/m: largest radial deformation of the flexspline under the balls over the module"),
    d("cam.fourier", "", "terms `{ n, cos, sin }` of a `fourier` shape, n ≥ 2; scaled to w_0"),
    d("cam.table", "", "points `{ angle_deg, radial }` of a `table` shape over 0–360° or 0–180°; scaled to w_0"),
    k("mesh.friction_coefficient", "", "sliding friction coefficient f_tr of eq. (7) (default 0.07, middle of the usual 0.05–0.1)"),
    k("mesh.tooth_pair_stiffness_n_per_mm_um", "N/(mm·µm)", "tooth-pair stiffness per unit face width c′ (default 14, the single-pair stiffness of ISO 6336-1 for solid steel spur gears; refused outside 0.1 to 100, the range gears have)"),
    k("kinematics.fixed", "", "`circular` (CS fixed, FS output; default) or `flexspline` (FS fixed, CS output)"),
    k("load.output_torque_nm", "N·m", "resistance moment on the output M_c (default 800, nominal for drive 1)"),
    k("numerics.harmonics", "", "Fourier harmonics of the cam shape and the FS displacements (default 128)"),
    k("numerics.flank_samples", "", "sample points along a flank for the gap function (default 24; the minimum is then refined)"),
    k("numerics.axial_stations", "", "axial stations for the gap function, equally spaced from the front to the back face (default 5)"),
    k("numerics.axial_elements", "", "Hermite elements along each axial segment of the shell (default 16)"),
    k("numerics.shell_harmonics", "", "highest harmonic solved as a shell along the axis; above it the semi-momentless theory is out of range and the load is felt locally (default 16)"),
    k("numerics.bore_hats", "", "hat functions of the outer-ring/bore pressure around the circumference (default 96)"),
    k("numerics.bore_width_hats", "", "rows of bore hats across the bearing width, edge to edge (default 5: the ball loads converge to 1 % there, docs/elasticity.md; 1 makes the bore pressure uniform across the width, the outer ring then cannot twist)"),
    k("numerics.face_hats", "", "hat functions of each tooth's line load along the face width, nodes from the front to the back face (default 8: M_d within 1.5 % of 21 hats at X_b = 4.34, where 6 were 12 % off; docs/loaded.md)"),
    k("numerics.generator_positions", "", "generator positions over one period of the ball pattern for the averages of M_d and the efficiencies (default 12)"),
    k("numerics.branch_steps", "", "warm steps over half a tooth period by which each generator position is approached from either side, the period means taking the state of the lower total potential E − M_c θ where the two differ (default 4: the period mean of M_d then meets virtual work to 0.3–0.7 % on paper-1 at X_b = 4.306, docs/loaded.md; 0: each position warm from the previous one, whichever equilibrium that reaches)"),
    k("numerics.solver", "", "contact solver: `active-set` (default) or `restoring-forces` (the paper's)"),
    k("numerics.tolerance", "", "relative tolerance of the contact solver (default 1e-10)"),
    k("numerics.direction_tolerance", "", "largest relative change of a loaded tooth node's force direction between two rounds of the loaded solve at which it counts as converged (default 1e-3; the study resolution takes 3e-3, which moves the period means by at most 5e-5 relative against 3e-4, docs/performance.md)"),
];

/// Defaults that were calibrated to a value the paper gives: (key, what it reproduces).
/// Every output that uses one of these defaults reports it as a calibration.
pub const CALIBRATIONS: &[(&str, &str)] = &[(
    "flexspline.length_mm",
    "56.6 mm, the least-squares fit (bearing at mid face, shell of revolution) to the paper's interferences: 0.213 and 0.191 mm for paper-1 at X_b = 3.95 and 3.99, and 0.191 mm (\"about the same\") for the three ratio drives; residuals +0.0017, +0.0018, -0.0079, -0.0062, +0.0219 mm (examples/calibrate_cup.rs)",
)];

/// Looks up a key's documentation.
pub fn find(key: &str) -> Option<&'static KeyDoc> {
    KEYS.iter().find(|d| d.key == key)
}

/// What to say about an unknown dotted key: the keys of its section, or the sections.
pub(crate) fn unknown_key_hint(key: &str) -> String {
    let section = key.split('.').next().unwrap_or("");
    let known = section_keys(section);
    if known.is_empty() {
        format!("the sections are {}", sections().join(", "))
    } else {
        format!("the keys of [{section}] are {}", known.join(", "))
    }
}

/// The keys of one section, for "did you mean" help.
pub(crate) fn section_keys(section: &str) -> Vec<&'static str> {
    KEYS.iter()
        .filter_map(|d| {
            d.key
                .strip_prefix(section)
                .and_then(|rest| rest.strip_prefix('.'))
                .map(|_| d.key)
        })
        .collect()
}

/// The sections, in file order.
pub fn sections() -> Vec<&'static str> {
    let mut out: Vec<&'static str> = Vec::new();
    for d in KEYS {
        let s = d.key.split('.').next().unwrap_or(d.key);
        if !out.contains(&s) {
            out.push(s);
        }
    }
    out
}

/// Dotted keys of [`KEYS`] that `table` does not give, i.e. that take their default.
/// `cam.fourier` and `cam.table` count only when the cam shape needs them.
pub fn absent_keys(table: &toml::Table) -> Vec<String> {
    KEYS.iter()
        .filter(|d| !matches!(d.key, "cam.fourier" | "cam.table"))
        .filter(|d| lookup(table, d.key).is_none())
        .map(|d| d.key.to_string())
        .collect()
}

/// The value at a dotted key of a table.
pub fn lookup<'a>(table: &'a toml::Table, key: &str) -> Option<&'a toml::Value> {
    let mut parts = key.split('.');
    let first = parts.next()?;
    let mut v = table.get(first)?;
    for p in parts {
        v = v.as_table()?.get(p)?;
    }
    Some(v)
}

/// Renders a drive table as a complete, commented drive file: a comment with unit,
/// meaning and `origin(key)` above every key. Keys absent from the table (derived
/// defaults) are written commented out.
pub fn commented_toml(
    header: &str,
    table: &toml::Table,
    origin: &dyn Fn(&str) -> String,
) -> String {
    let mut out = String::from(header);
    for section in sections() {
        out.push_str(&format!("\n[{section}]\n"));
        for d in KEYS
            .iter()
            .filter(|d| d.key.split('.').next() == Some(section))
        {
            let leaf = &d.key[section.len() + 1..];
            let unit = if d.unit.is_empty() {
                String::new()
            } else {
                format!(" [{}]", d.unit)
            };
            out.push_str(&format!("# {}{} ({})\n", d.doc, unit, origin(d.key)));
            match lookup(table, d.key) {
                Some(toml::Value::Array(items)) if items.iter().all(toml::Value::is_table) => {
                    let inline: Vec<String> = items.iter().map(inline_table).collect();
                    out.push_str(&format!("{leaf} = [{}]\n", inline.join(", ")));
                }
                Some(v) => out.push_str(&format!("{leaf} = {v}\n")),
                None => out.push_str(&format!("# {leaf} =\n")),
            }
        }
    }
    out
}

fn inline_table(v: &toml::Value) -> String {
    match v.as_table() {
        Some(t) => {
            let parts: Vec<String> = t.iter().map(|(k, v)| format!("{k} = {v}")).collect();
            format!("{{ {} }}", parts.join(", "))
        }
        None => v.to_string(),
    }
}

/// The reference page of the drive file (`docs/drive-file.md`), rendered from [`KEYS`].
pub fn reference_markdown() -> String {
    let defaults = crate::drive::DriveSpec::default().to_table();
    let mut out = String::from(
        "# Drive file reference\n\n\
         <!-- Generated from crates/strainwave/src/drive/schema.rs by the test \
         `drive_file_reference_is_current`; run it with UPDATE_DOCS=1 to rewrite. -->\n\n\
         A drive is a TOML file with the sections below. Every key is optional: an absent \
         key takes the default shown (a *derived* default is computed from other keys), and \
         every command lists the keys that took their default. Unknown keys are errors. \
         Lengths are in mm, angles in degrees, moduli in MPa, torques in N·m, as the key \
         names say. `strainwave preset paper-1` prints a complete example; `--set \
         dotted.key=value` overrides any key from the command line.\n",
    );
    for section in sections() {
        out.push_str(&format!(
            "\n## [{section}]\n\n| key | unit | default | meaning |\n|---|---|---|---|\n"
        ));
        for d in KEYS
            .iter()
            .filter(|d| d.key.split('.').next() == Some(section))
        {
            let leaf = &d.key[section.len() + 1..];
            let default = match lookup(&defaults, d.key) {
                Some(v) => format!("`{v}`"),
                None => "derived".to_string(),
            };
            out.push_str(&format!(
                "| `{leaf}` | {} | {default} | {} |\n",
                d.unit,
                d.doc.replace('|', "\\|")
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schema_lists_exactly_the_drive_keys() {
        // Every leaf of a fully populated drive is documented, and nothing else.
        let mut drive = crate::drive::DriveSpec::default();
        drive.gears.tip_diameter_flexspline_mm = Some(1.0);
        drive.gears.tip_diameter_circular_mm = Some(1.0);
        drive.bearing.outer_diameter_mm = Some(1.0);
        drive.cam.fourier = vec![crate::drive::FourierTerm {
            n: 2,
            cos: 1.0,
            sin: 0.0,
        }];
        drive.cam.table = vec![crate::drive::TablePoint {
            angle_deg: 0.0,
            radial: 1.0,
        }];
        let table = drive.to_table();
        let mut leaves = Vec::new();
        for (s, v) in &table {
            for k in v.as_table().expect("section").keys() {
                leaves.push(format!("{s}.{k}"));
            }
        }
        let documented: Vec<String> = KEYS.iter().map(|d| d.key.to_string()).collect();
        leaves.sort();
        let mut sorted = documented.clone();
        sorted.sort();
        assert_eq!(leaves, sorted);
    }
}
