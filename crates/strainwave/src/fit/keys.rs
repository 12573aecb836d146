//! The free keys of a fit, `KEY=LO:HI`, and the drive at given values of them.
//!
//! A free key is a dotted key of [`crate::drive::schema::KEYS`] whose value in the
//! drive is a real number (not an integer, a name or a table), other than the output
//! torque (each measured point sets it) and the `numerics.*` resolution. Its bounds
//! must satisfy LO < HI, and the drive must be valid with the key at LO and at HI
//! (the other keys at the drive's values): the bounds go through the same override
//! and validation path as `--set`, and a refusal carries the validation message.

use crate::drive::{overrides, schema, DriveSpec};
use crate::error::{Error, Result};

/// One fitted key and its bounds.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FreeKey {
    /// Dotted key, e.g. `mesh.friction_coefficient`.
    pub key: String,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
}

impl FreeKey {
    /// Parses `KEY=LO:HI` (no check against a drive: see [`FreeKey::check`]).
    pub fn parse(spec: &str) -> Result<FreeKey> {
        let fail = |key: &str, reason: String| Error::FreeKey {
            key: key.to_string(),
            reason,
        };
        let Some((key, range)) = spec.split_once('=') else {
            return Err(fail(
                spec,
                "expected `KEY=LO:HI`, e.g. `mesh.friction_coefficient=0.02:0.2`".into(),
            ));
        };
        let key = key.trim();
        let Some((lo, hi)) = range.split_once(':') else {
            return Err(fail(key, format!("the range `{range}` is not `LO:HI`")));
        };
        let bound = |s: &str, which: &str| -> Result<f64> {
            s.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    fail(
                        key,
                        format!("the {which} bound `{}` is not a finite number", s.trim()),
                    )
                })
        };
        let (lo, hi) = (bound(lo, "lower")?, bound(hi, "upper")?);
        if lo >= hi {
            return Err(fail(
                key,
                format!("the range [{lo}, {hi}] is empty: LO must be below HI"),
            ));
        }
        Ok(FreeKey {
            key: key.to_string(),
            lo,
            hi,
        })
    }

    /// Checks the key against `drive`: it exists, is a real number there, may be
    /// fitted, and the drive is valid at both bounds. Returns the drive's value.
    pub fn check(&self, drive: &DriveSpec) -> Result<f64> {
        let fail = |reason: String| Error::FreeKey {
            key: self.key.clone(),
            reason,
        };
        let key = self.key.as_str();
        if schema::find(key).is_none() {
            let hint = schema::unknown_key_hint(key);
            return Err(fail(format!("unknown key; {hint}")));
        }
        if key == crate::study::TORQUE_KEY {
            return Err(fail(
                "the output torque is given by each measured point, it cannot be fitted".into(),
            ));
        }
        if key.starts_with("numerics.") {
            return Err(fail(
                "a resolution key is not a drive property: set it with --set, not --free".into(),
            ));
        }
        let start = match schema::lookup(&drive.to_table(), key) {
            Some(toml::Value::Float(x)) => *x,
            Some(v) => {
                return Err(fail(format!(
                    "its value `{v}` is not a real number: only real-valued keys can be fitted"
                )))
            }
            None => {
                return Err(fail(
                    "the drive derives it from other keys: give it a value first (e.g. --set KEY=VALUE)".into(),
                ))
            }
        };
        for (which, v) in [("lower", self.lo), ("upper", self.hi)] {
            if let Err(e) = drive_at(drive, std::slice::from_ref(self), &[v]) {
                return Err(fail(format!(
                    "the {which} bound {v} is outside the key's valid range: {e}"
                )));
            }
        }
        Ok(start)
    }
}

/// The drive with the free keys set to `values`, through the override path of
/// `--set`, validated.
pub fn drive_at(base: &DriveSpec, keys: &[FreeKey], values: &[f64]) -> Result<DriveSpec> {
    let mut table = base.to_table();
    for (k, v) in keys.iter().zip(values) {
        // `{:?}` writes a float TOML reads back exactly (`0.07`, `8.3e-10`, `1.0`).
        overrides::apply(&mut table, &format!("{}={v:?}", k.key))?;
    }
    let d = DriveSpec::from_table(table)?;
    d.validate()?;
    Ok(d)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper1() -> DriveSpec {
        crate::presets::find("paper-1")
            .unwrap()
            .load(&[])
            .unwrap()
            .drive
    }

    #[test]
    fn specifications_parse_and_bad_ones_say_why() {
        let k = FreeKey::parse(" mesh.friction_coefficient = 0.02 : 0.2").unwrap();
        assert_eq!(
            (k.key.as_str(), k.lo, k.hi),
            ("mesh.friction_coefficient", 0.02, 0.2)
        );
        for (spec, want) in [
            ("mesh.friction_coefficient", "expected `KEY=LO:HI`"),
            ("mesh.friction_coefficient=0.1", "is not `LO:HI`"),
            (
                "mesh.friction_coefficient=0.2:0.1",
                "is empty: LO must be below HI",
            ),
            ("mesh.friction_coefficient=0.1:0.1", "is empty"),
            (
                "mesh.friction_coefficient=a:0.1",
                "lower bound `a` is not a finite number",
            ),
            ("mesh.friction_coefficient=0:inf", "upper bound `inf`"),
        ] {
            let e = FreeKey::parse(spec).unwrap_err().to_string();
            assert!(e.contains(want), "{spec}: {e}");
        }
    }

    #[test]
    fn keys_are_checked_against_the_drive() {
        let d = paper1();
        let ok = FreeKey::parse("bearing.groove_ratio_inner=0.51:0.53").unwrap();
        assert_eq!(ok.check(&d).unwrap(), 0.51); // the preset's calibrated value
        for (spec, want) in [
            ("mesh.friction=0:1", "free key `mesh.friction`: unknown key; the keys of [mesh] are mesh.friction_coefficient"),
            ("bearing.ball_count=10:20", "is not a real number"),
            ("cam.shape=0:1", "is not a real number"),
            ("load.output_torque_nm=0:1000", "given by each measured point"),
            ("numerics.tolerance=1e-12:1e-8", "a resolution key"),
            // Out of the valid range: (0.5, 1) for a groove ratio, [0, 1) for f_tr.
            ("bearing.groove_ratio_inner=0.4:0.53", "free key `bearing.groove_ratio_inner`: the lower bound 0.4 is outside the key's valid range: `bearing.groove_ratio_inner` = 0.4: must lie in (0.5, 1)"),
            ("mesh.friction_coefficient=0.01:1.5", "free key `mesh.friction_coefficient`: the upper bound 1.5 is outside"),
        ] {
            let e = FreeKey::parse(spec).unwrap().check(&d).unwrap_err();
            assert!(e.to_string().contains(want), "{spec}: {e}");
            assert_eq!(e.key(), Some(spec.split('=').next().unwrap()));
        }
    }

    #[test]
    fn drive_at_sets_the_values_exactly() {
        let d = paper1();
        let keys = [
            FreeKey::parse("mesh.friction_coefficient=0:0.5").unwrap(),
            FreeKey::parse("bearing.rolling_resistance_k=1e-10:1e-9").unwrap(),
        ];
        let x = [0.123_456_789_012_345_6, 3.210_987_654_321e-10];
        let got = drive_at(&d, &keys, &x).unwrap();
        assert_eq!(got.mesh.friction_coefficient, x[0]);
        assert_eq!(got.bearing.rolling_resistance_k, x[1]);
        let mut want = d.clone();
        want.mesh.friction_coefficient = x[0];
        want.bearing.rolling_resistance_k = x[1];
        assert_eq!(got, want);
    }
}
