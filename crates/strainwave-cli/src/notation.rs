//! The paper's notation for drive keys in plot legends, axis labels and result tables:
//! `X_b = 3.99`, not `gears.shift_circular = 3.99`. One table, [`SYMBOLS`] (the symbols
//! are those of docs/drive-file.md and docs/model.md), and the names of a few values
//! ([`VALUES`]); a key or value not in them is shown as it is written.

use strainwave::study::PRESET_KEY;

/// A drive key's symbol, unit (as in the drive file) and words for an axis.
#[derive(Debug, Clone, Copy)]
pub struct Symbol {
    /// Dotted key.
    pub key: &'static str,
    /// The paper's symbol; empty: the value is shown alone (a shape, a drive).
    pub symbol: &'static str,
    /// Unit ("" for dimensionless).
    pub unit: &'static str,
    /// Words for an axis label, before the symbol.
    pub name: &'static str,
}

const fn s(
    key: &'static str,
    symbol: &'static str,
    unit: &'static str,
    name: &'static str,
) -> Symbol {
    Symbol {
        key,
        symbol,
        unit,
        name,
    }
}

/// The keys a study may vary, with their symbols.
pub const SYMBOLS: &[Symbol] = &[
    s("gears.module_mm", "m", "mm", "module"),
    s("gears.teeth_flexspline", "Z_g", "", "flexspline teeth"),
    s("gears.teeth_circular", "Z_b", "", "circular-spline teeth"),
    s("gears.pressure_angle_deg", "α", "deg", "pressure angle"),
    s("gears.shift_flexspline", "X_g", "", "flexspline shift"),
    s("gears.shift_circular", "X_b", "", "circular-spline shift"),
    s("flexspline.rim_thickness_mm", "h_0", "mm", "rim thickness"),
    s("flexspline.face_width_mm", "b", "mm", "face width"),
    s(
        "flexspline.wall_thickness_mm",
        "h_1",
        "mm",
        "wall thickness",
    ),
    s("bearing.ball_diameter_mm", "D_w", "mm", "ball diameter"),
    s("bearing.ball_count", "n", "", "balls"),
    s("cam.shape", "", "", "cam shape"),
    s("cam.beta_deg", "β", "deg", "force angle"),
    s("cam.deformation_ratio", "w_0/m", "", "deformation ratio"),
    s(
        "mesh.friction_coefficient",
        "f_tr",
        "",
        "friction coefficient",
    ),
    s(
        "mesh.tooth_pair_stiffness_n_per_mm_um",
        "c′",
        "N/(mm·µm)",
        "tooth-pair stiffness",
    ),
    s("load.output_torque_nm", "M_c", "N·m", "output torque"),
    s(PRESET_KEY, "", "", "drive"),
];

/// Values shown by another name: (key, value, shown). The built-in drives as the
/// paper names them (drive 1, drive 2, and figure 6's gear ratios U).
pub const VALUES: &[(&str, &str, &str)] = &[
    ("cam.shape", "cos2", "cos 2φ"),
    (PRESET_KEY, "paper-1", "drive 1"),
    (PRESET_KEY, "paper-2", "drive 2"),
    (PRESET_KEY, "ratio-69", "U = 69"),
    (PRESET_KEY, "ratio-99", "U = 99"),
    (PRESET_KEY, "ratio-129", "U = 129"),
];

/// The symbol entry of a key.
pub fn symbol(key: &str) -> Option<&'static Symbol> {
    SYMBOLS.iter().find(|s| s.key == key)
}

/// A value as shown: its name from [`VALUES`], a number in its shortest form
/// (`800.0` → `800`), or the text without quotes.
pub fn value(key: &str, raw: &str) -> String {
    let raw = raw.trim_matches('"');
    if let Some((_, _, shown)) = VALUES.iter().find(|(k, v, _)| *k == key && *v == raw) {
        return shown.to_string();
    }
    match raw.parse::<f64>() {
        Ok(x) if x.is_finite() => format!("{x}"),
        _ => raw.to_string(),
    }
}

/// A value with its unit: `800 N·m`, `35°`, `3.99`.
fn with_unit(v: &str, unit: &str) -> String {
    match unit {
        "" => v.to_string(),
        "deg" => format!("{v}°"),
        u => format!("{v} {u}"),
    }
}

/// One key's part of a legend: `X_b = 3.99`, `M_c = 800 N·m`, `cos 2φ`, or
/// `key = value` for a key without a symbol.
pub fn entry(key: &str, raw: &str) -> String {
    let v = value(key, raw);
    match symbol(key) {
        Some(s) if s.symbol.is_empty() => v,
        Some(s) => format!("{} = {}", s.symbol, with_unit(&v, s.unit)),
        None => format!("{key} = {v}"),
    }
}

/// The legend of a curve from its (key, value) pairs, in order: their entries joined
/// by ", ". The force angle β is left out where the cam shape is not `four-force`
/// (the only shape it applies to).
pub fn legend(pairs: &[(&str, &str)]) -> String {
    let shape = pairs
        .iter()
        .find(|(k, _)| *k == "cam.shape")
        .map(|(_, v)| v.trim_matches('"'));
    pairs
        .iter()
        .filter(|(k, _)| !(*k == "cam.beta_deg" && shape.is_some_and(|s| s != "four-force")))
        .map(|(k, v)| entry(k, v))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The symbol and unit of a key for a table heading: `M_c, N·m`, `X_g`; the key if it
/// has no symbol.
pub fn heading(key: &str) -> String {
    match symbol(key) {
        Some(s) if !s.symbol.is_empty() => match s.unit {
            "" => s.symbol.to_string(),
            u => format!("{}, {u}", s.symbol),
        },
        Some(s) => s.name.to_string(),
        None => key.to_string(),
    }
}

/// An axis label: `output torque M_c, N·m`, `flexspline shift X_g`; the key if it has
/// no symbol.
pub fn axis(key: &str) -> String {
    match symbol(key) {
        Some(s) if !s.symbol.is_empty() => match s.unit {
            "" => format!("{} {}", s.name, s.symbol),
            u => format!("{} {}, {u}", s.name, s.symbol),
        },
        Some(s) => s.name.to_string(),
        None => key.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn legends_are_in_the_papers_notation() {
        assert_eq!(entry("gears.shift_circular", "3.99"), "X_b = 3.99");
        assert_eq!(entry("load.output_torque_nm", "800.0"), "M_c = 800 N·m");
        assert_eq!(entry("cam.beta_deg", "35.0"), "β = 35°");
        assert_eq!(entry("cam.deformation_ratio", "1.025"), "w_0/m = 1.025");
        assert_eq!(entry("preset", "ratio-69"), "U = 69");
        assert_eq!(entry("preset", "\"my-drive\""), "my-drive");
        // An unknown key falls back to the key.
        assert_eq!(
            entry("bearing.radial_clearance_mm", "0.01"),
            "bearing.radial_clearance_mm = 0.01"
        );
        assert_eq!(
            legend(&[("cam.shape", "\"four-force\""), ("cam.beta_deg", "35.0")]),
            "four-force, β = 35°"
        );
        assert_eq!(
            legend(&[("cam.shape", "cos2"), ("cam.beta_deg", "30.0")]),
            "cos 2φ"
        );
        assert_eq!(axis("load.output_torque_nm"), "output torque M_c, N·m");
        assert_eq!(axis("gears.shift_flexspline"), "flexspline shift X_g");
        assert_eq!(axis("numerics.harmonics"), "numerics.harmonics");
        assert_eq!(heading("load.output_torque_nm"), "M_c, N·m");
        assert_eq!(heading("preset"), "drive");
    }

    /// Every key of the table is a drive key whose documented meaning (the drive-file
    /// reference) names the same symbol, with the same unit; every built-in drive has
    /// its paper name.
    #[test]
    fn the_symbols_are_the_drive_files() {
        for s in SYMBOLS.iter().filter(|s| s.key != PRESET_KEY) {
            let doc = strainwave::Drive::key_doc(s.key)
                .unwrap_or_else(|| panic!("{} is no drive key", s.key));
            assert!(
                doc.doc.contains(s.symbol),
                "{}: {} not in `{}`",
                s.key,
                s.symbol,
                doc.doc
            );
            assert_eq!(doc.unit, s.unit, "{}", s.key);
        }
        for (name, _) in strainwave::Drive::preset_names() {
            assert!(
                VALUES
                    .iter()
                    .any(|(k, v, _)| *k == PRESET_KEY && *v == name),
                "{name}"
            );
        }
    }
}
