//! Parameter studies: a base drive, keys varied over lists or ranges, optionally the
//! circular-spline shift re-chosen at each point for a fixed interference, and the
//! efficiency at every point of the grid (the paper's figures 2–8 are such studies).
//!
//! The library evaluates one point at a time and holds no threads; callers run the
//! points in any order or in parallel — each point depends on its own inputs only, so
//! the results do not depend on the order.

pub mod conclusions;
pub mod figures;

use crate::analysis::loaded::LoadedModel;
use crate::analysis::unloaded::Unloaded;
use crate::drive::{self, Drive};
use crate::efficiency::{self, Efficiency};
use crate::error::{Error, Result};

/// The key that holds the output torque.
pub const TORQUE_KEY: &str = "load.output_torque_nm";

/// A pseudo-key whose values are built-in drive names: the point's base drive.
pub const PRESET_KEY: &str = "preset";

/// Varied keys and their values: one key over a list, or several keys varied together
/// (each value a tuple, one entry per key).
#[derive(Debug, Clone, PartialEq)]
pub struct Vary {
    /// Dotted keys.
    pub keys: Vec<String>,
    /// Values as TOML text: one tuple per step, one entry per key.
    pub values: Vec<Vec<String>>,
}

impl Vary {
    /// One key over values given as TOML text.
    pub fn one(key: &str, values: &[&str]) -> Vary {
        Vary {
            keys: vec![key.to_string()],
            values: values.iter().map(|v| vec![v.to_string()]).collect(),
        }
    }

    /// Several keys varied together.
    pub fn zipped(keys: &[&str], values: &[&[&str]]) -> Vary {
        Vary {
            keys: keys.iter().map(|k| k.to_string()).collect(),
            values: values
                .iter()
                .map(|t| t.iter().map(|v| v.to_string()).collect())
                .collect(),
        }
    }

    /// Parses `key=a:b:step` (inclusive range) or `key=v1,v2,...`.
    pub fn parse(spec: &str) -> Result<Vary> {
        let bad = |why: &str| Error::invalid("--vary", spec, why.to_string());
        let (key, rest) = spec
            .split_once('=')
            .ok_or_else(|| bad("expected KEY=LIST or KEY=START:END:STEP"))?;
        let key = key.trim().to_string();
        if key.is_empty() {
            return Err(bad("the key is empty"));
        }
        let rest = rest.trim();
        let values: Vec<String> = if rest.contains(':') && !rest.contains(',') {
            let parts: Vec<&str> = rest.split(':').collect();
            let nums: Vec<f64> = parts
                .iter()
                .map(|p| p.trim().parse::<f64>())
                .collect::<std::result::Result<_, _>>()
                .map_err(|_| bad("a range is START:END:STEP with three numbers"))?;
            let [a, b, step] = nums[..] else {
                return Err(bad("a range is START:END:STEP with three numbers"));
            };
            if !(a.is_finite() && b.is_finite() && step.is_finite() && step > 0.0 && b >= a) {
                return Err(bad("a range needs finite START ≤ END and STEP > 0"));
            }
            let n = ((b - a) / step + 1e-9).floor() as usize + 1;
            if n > 10_000 {
                return Err(bad("more than 10000 values"));
            }
            // Round to the step's decimals so 0.1 steps print as 0.3, not 0.30000000000000004.
            (0..n)
                .map(|i| {
                    let x = a + step * i as f64;
                    format!("{:?}", (x * 1e9).round() / 1e9)
                })
                .collect()
        } else {
            rest.split(',')
                .map(|v| v.trim().to_string())
                .filter(|v| !v.is_empty())
                .collect()
        };
        if values.is_empty() {
            return Err(bad("no values"));
        }
        Ok(Vary {
            keys: vec![key],
            values: values.into_iter().map(|v| vec![v]).collect(),
        })
    }
}

/// A study: base drive text, varied keys, fixed overrides, held interference.
#[derive(Debug, Clone, PartialEq)]
pub struct Study {
    /// Base drive as TOML text.
    pub base: String,
    /// Overrides applied to every point before the varied keys.
    pub fixed: Vec<String>,
    /// Varied keys; the grid is their Cartesian product, the first varying slowest.
    pub vary: Vec<Vary>,
    /// Re-choose `gears.shift_circular` at each point for this interference, m.
    pub hold_interference: Option<f64>,
}

/// One grid point: the value of each varied key.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// Values, in the order of [`Study::keys`].
    pub values: Vec<String>,
}

/// The result at a point.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The point.
    pub point: Point,
    /// The circular-spline shift used (re-chosen or as given).
    pub shift_circular: f64,
    /// Interference of the unloaded drive, m.
    pub interference: f64,
    /// The efficiencies, or why the point failed.
    pub result: std::result::Result<Efficiency, String>,
}

impl Study {
    /// All varied keys, in column order.
    pub fn keys(&self) -> Vec<&str> {
        self.vary
            .iter()
            .flat_map(|v| v.keys.iter().map(String::as_str))
            .collect()
    }

    /// Every point of the grid.
    pub fn points(&self) -> Vec<Point> {
        let mut out = vec![Point { values: Vec::new() }];
        for v in &self.vary {
            out = out
                .into_iter()
                .flat_map(|p| {
                    v.values.iter().map(move |x| {
                        let mut values = p.values.clone();
                        values.extend(x.iter().cloned());
                        Point { values }
                    })
                })
                .collect();
        }
        out
    }

    /// The validated drive of a point (with the interference held if asked).
    pub fn drive(&self, point: &Point) -> Result<(Drive, f64)> {
        let mut sets = self.fixed.clone();
        let mut base = self.base.as_str();
        for (key, x) in self.keys().into_iter().zip(&point.values) {
            if key == PRESET_KEY {
                base = crate::presets::find(x)?.text;
            } else {
                sets.push(format!("{key}={x}"));
            }
        }
        let mut d = drive::load(base, &sets)?.drive;
        let mut unloaded = Unloaded::solve(&d, 0.0)?;
        if let Some(target) = self.hold_interference {
            let x = d.gears.shift_circular;
            d.gears.shift_circular =
                unloaded.calibrate_circular_shift(&d, target, x - 1.5, x + 1.5)?;
            d.validate()?;
            // The unloaded state keeps the geometry it was solved with.
            unloaded = Unloaded::solve(&d, 0.0)?;
        }
        let inter = unloaded.interference(&d)?.value;
        Ok((d, inter))
    }

    /// Evaluates one point: the drive, its interference and the efficiencies. A point
    /// that cannot be evaluated (bad drive, no convergence) carries the error text.
    pub fn evaluate(&self, point: &Point) -> Row {
        match self.drive(point) {
            Err(e) => Row {
                point: point.clone(),
                shift_circular: f64::NAN,
                interference: f64::NAN,
                result: Err(e.to_string()),
            },
            Ok((d, interference)) => {
                let result = LoadedModel::new(&d)
                    .and_then(|m| {
                        let t = d.load.output_torque_nm;
                        efficiency::evaluate(&m, t, None, |_, _| {})
                    })
                    .map(|(e, _)| e)
                    .map_err(|e| e.to_string());
                Row {
                    point: point.clone(),
                    shift_circular: d.gears.shift_circular,
                    interference,
                    result,
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_and_lists_parse() {
        let flat = |v: Vary| v.values.into_iter().flatten().collect::<Vec<_>>();
        let v = Vary::parse("load.output_torque_nm=0:1600:400").unwrap();
        assert_eq!(v.keys, [TORQUE_KEY]);
        assert_eq!(flat(v), ["0.0", "400.0", "800.0", "1200.0", "1600.0"]);
        let v = Vary::parse("cam.deformation_ratio=0.9:1.2:0.1").unwrap();
        assert_eq!(flat(v), ["0.9", "1.0", "1.1", "1.2"]);
        let v = Vary::parse("gears.shift_circular=3.95, 3.97,3.99").unwrap();
        assert_eq!(flat(v), ["3.95", "3.97", "3.99"]);
        let v = Vary::parse("cam.shape=cos2,four-force").unwrap();
        assert_eq!(flat(v), ["cos2", "four-force"]);
        for bad in [
            "nokey", "=1,2", "k=1:2", "k=2:1:1", "k=0:1:0", "k=a:b:c", "k=",
        ] {
            assert!(Vary::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn grid_is_the_cartesian_product_first_key_slowest() {
        let s = Study {
            base: String::new(),
            fixed: vec![],
            vary: vec![
                Vary::parse("a=1,2").unwrap(),
                Vary::zipped(&["b", "c"], &[&["x", "u"], &["y", "v"]]),
            ],
            hold_interference: None,
        };
        assert_eq!(s.keys(), ["a", "b", "c"]);
        let p: Vec<String> = s.points().iter().map(|p| p.values.join("")).collect();
        assert_eq!(p, ["1xu", "1yv", "2xu", "2yv"]);
    }
}
