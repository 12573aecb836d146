//! The paper's drives, embedded: `paper-1` and `paper-2` (its table) and the three
//! drives of figure 6 (`ratio-69`, `ratio-99`, `ratio-129`). Each file holds only what
//! the paper gives, plus the named preset choices below; everything else takes the
//! documented defaults of [`crate::drive::schema`].

use crate::drive::{self, schema, LoadedDrive};
use crate::error::{Error, Result};

/// One embedded drive.
#[derive(Debug, Clone, Copy)]
pub struct Preset {
    /// Name used on the command line.
    pub name: &'static str,
    /// One-line description.
    pub title: &'static str,
    /// The TOML source.
    pub text: &'static str,
    /// Keys the preset sets that the paper does not give, with the reason.
    pub choices: &'static [(&'static str, &'static str)],
    /// Keys the preset sets to a calibrated value (fitted to the paper's experiment),
    /// with what they reproduce; every output that uses one names it.
    pub calibrations: &'static [(&'static str, &'static str)],
}

/// The unknowns of the paper's drives settled by `strainwave fit` on drive 1's tested
/// curve (issue "The wedge, decided (2 of 2)", item 3; docs/calibration.md), held for
/// every preset: the same bearing make and oil.
pub const FIT_CALIBRATIONS: &[(&str, &str)] = &[
    (
        "bearing.groove_ratio_inner",
        "0.51, the lower bound of 0.51-0.53: the bounded fit of drive 1 at 800 N·m to the measured eta_H 0.825 and eta_mesh 0.98 ended on it (docs/calibration.md)",
    ),
    (
        "bearing.groove_ratio_outer",
        "0.51, the lower bound of 0.51-0.53: the bounded fit of drive 1 at 800 N·m to the measured eta_H 0.825 and eta_mesh 0.98 ended on it (docs/calibration.md)",
    ),
    (
        "mesh.friction_coefficient",
        "0.02, the lower bound of 0.02-0.10 (an oil-lubricated mesh): the bounded fit of drive 1 at 800 N·m to the measured eta_H 0.825 and eta_mesh 0.98 ended on it (docs/calibration.md)",
    ),
];

const TIP_KEY: &str = "gears.tip_diameter_flexspline_mm";
const TIP_WHY: &str = "the paper gives no tip diameters; the largest tip (0.1 mm steps down from the standard) with which, unloaded, no tooth overlaps more than the one on the major axis and no tip comes within 0.05 mm of the circular spline's root (examples/choose_tips.rs)";

/// All presets.
pub const PRESETS: &[Preset] = &[
    Preset {
        name: "paper-1",
        title: "paper drive 1: m 0.8, Z 196/198, X 4.07/3.95, h0 3.16, b 30, w0/m 0.9",
        text: include_str!("../presets/paper-1.toml"),
        choices: &[
            (TIP_KEY, TIP_WHY),
            (
            "gears.tip_diameter_circular_mm",
            "the standard tip circle (163.12 mm) collides with the flexspline tips near the minor axis (h_a* = 1, w0/m = 0.9); truncated to 163.8 mm",
            ),
        ],
        calibrations: FIT_CALIBRATIONS,
    },
    Preset {
        name: "paper-2",
        title: "paper drive 2: m 0.8, Z 203/205, X -0.6/-0.6, h0 2.22, b 30, w0/m 1.0",
        text: include_str!("../presets/paper-2.toml"),
        choices: &[(TIP_KEY, TIP_WHY)],
        calibrations: FIT_CALIBRATIONS,
    },
    Preset {
        name: "ratio-69",
        title: "figure 6, u = 69: m 1.125, Z 136/138, X 4.07/4.51, w0/m 1.1",
        text: include_str!("../presets/ratio-69.toml"),
        choices: &[(TIP_KEY, TIP_WHY)],
        calibrations: FIT_CALIBRATIONS,
    },
    Preset {
        name: "ratio-99",
        title: "figure 6, u = 99: m 0.8, Z 196/198, X 4.07/4.365, w0/m 1.1",
        text: include_str!("../presets/ratio-99.toml"),
        choices: &[(TIP_KEY, TIP_WHY)],
        calibrations: FIT_CALIBRATIONS,
    },
    Preset {
        name: "ratio-129",
        title: "figure 6, u = 129: m 0.6, Z 256/258, X 4.07/4.15, w0/m 1.1",
        text: include_str!("../presets/ratio-129.toml"),
        choices: &[(TIP_KEY, TIP_WHY)],
        calibrations: FIT_CALIBRATIONS,
    },
];

/// The preset called `name`.
pub fn find(name: &str) -> Result<&'static Preset> {
    PRESETS
        .iter()
        .find(|p| p.name == name)
        .ok_or_else(|| Error::UnknownPreset {
            name: name.to_string(),
            known: PRESETS
                .iter()
                .map(|p| p.name)
                .collect::<Vec<_>>()
                .join(", "),
        })
}

impl Preset {
    /// Loads the preset with overrides.
    pub fn load(&self, assignments: &[String]) -> Result<LoadedDrive> {
        drive::load(self.text, assignments)
    }

    /// The preset as a complete drive file: every key, with its unit, meaning and
    /// origin (paper, preset choice, calibration, or default) as comments. Reading it back gives
    /// the same drive.
    pub fn complete_toml(&self) -> Result<String> {
        let loaded = self.load(&[])?;
        let given: toml::Table =
            toml::from_str(self.text).map_err(|e| drive::parse_error(self.text, &e))?;
        let origin = |key: &str| -> String {
            if let Some((_, why)) = self.choices.iter().find(|(k, _)| *k == key) {
                format!("preset choice: {why}")
            } else if let Some((_, what)) = self.calibrations.iter().find(|(k, _)| *k == key) {
                format!("CALIBRATED: {what}")
            } else if schema::lookup(&given, key).is_some() {
                "paper".to_string()
            } else {
                "default".to_string()
            }
        };
        let header = format!(
            "# strainwave drive file: preset `{}`\n# {}\n# Every key is listed with its unit and where its value comes from.\n# Edit and pass back: strainwave geometry this-file.toml\n",
            self.name, self.title
        );
        Ok(schema::commented_toml(
            &header,
            &loaded.drive.to_table(),
            &origin,
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_loads_and_validates() {
        for p in PRESETS {
            p.load(&[]).unwrap_or_else(|e| panic!("{}: {e}", p.name));
        }
    }

    #[test]
    fn complete_file_round_trips() {
        for p in PRESETS {
            let text = p.complete_toml().unwrap();
            let back =
                drive::load(&text, &[]).unwrap_or_else(|e| panic!("{}: {e}\n{text}", p.name));
            assert_eq!(back.drive, p.load(&[]).unwrap().drive, "{}", p.name);
        }
    }

    #[test]
    fn every_calibrated_key_is_set_by_its_preset() {
        // A calibration named in the list is in the file, so outputs that name it are
        // not naming a default.
        for p in PRESETS {
            let given: toml::Table = toml::from_str(p.text).unwrap();
            for (k, what) in p.calibrations {
                assert!(schema::find(k).is_some(), "{}: {k}", p.name);
                let v = schema::lookup(&given, k).unwrap_or_else(|| panic!("{}: {k}", p.name));
                // The text names the value the file holds.
                assert!(
                    what.starts_with(&format!("{v},")),
                    "{}: {k} = {v}: {what}",
                    p.name
                );
            }
        }
    }

    #[test]
    fn misspelt_preset_lists_the_known_ones() {
        let e = find("paper1").unwrap_err().to_string();
        assert!(e.contains("paper1") && e.contains("paper-1"), "{e}");
    }
}
